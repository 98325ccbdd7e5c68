#include "ltt/domains/pacman/features/depth_reach.h"

#include <algorithm>

#include "ltt/core/check.h"

namespace ltt {
namespace {

bool Straight(const Maze& maze, int n) {
  if (n == kNoNode) return false;
  const MoveList& legal = maze.legal(n);
  return !maze.is_junction(n) && legal.size() == 2 && legal[1] == Opposite(legal[0]);
}

// The depth features' count(n, m, k) walk (depth_features.h), keeping only each node's smallest
// depth.
void Walk(const Maze& maze, int node, Move move, int depth, std::vector<int>& best,
          std::vector<int>& reached) {
  if (depth >= DepthReach::kDepth) return;
  int steps = 0;
  do {
    LTT_CHECK_LT(steps++, maze.num_nodes());  // a straight loop
    node = maze.neighbour(node, move);
    int& b = best[static_cast<std::size_t>(node)];
    if (b < 0) reached.push_back(node);
    if (b < 0 || depth < b) b = depth;
  } while (!maze.is_junction(node) && maze.neighbour(node, move) != kNoNode);
  for (Move next : maze.legal(node, move)) Walk(maze, node, next, depth + 1, best, reached);
}

}  // namespace

DepthReach::DepthReach(const Maze& maze) {
  BuildUnits(maze);
  rows_.assign(static_cast<std::size_t>(maze.num_nodes()) * 4, Row{});
  Scratch scratch;
  scratch.depth.assign(static_cast<std::size_t>(maze.num_nodes()), -1);
  scratch.unit_depth.assign(static_cast<std::size_t>(num_units_), -1);
  scratch.unit_count.assign(static_cast<std::size_t>(num_units_), 0);
  for (int n = 0; n < maze.num_nodes(); ++n)
    for (Move m : maze.legal(n)) BuildRow(maze, n, m, scratch);
}

void DepthReach::BuildUnits(const Maze& maze) {
  const auto n_nodes = static_cast<std::size_t>(maze.num_nodes());
  unit_.assign(n_nodes, -1);
  position_.assign(n_nodes, 0);
  for (int n = 0; n < maze.num_nodes(); ++n) {
    if (unit_[static_cast<std::size_t>(n)] >= 0) continue;
    const int unit = num_units_++;
    if (!Straight(maze, n)) {
      unit_[static_cast<std::size_t>(n)] = unit;
      unit_size_.push_back(1);
      continue;
    }
    // go to one end of the run, then number it from there
    const Move out = maze.legal(n)[0];
    int end = n;
    for (int next = maze.neighbour(end, out); Straight(maze, next) && next != n;
         next = maze.neighbour(end, out))
      end = next;
    int position = 0;
    for (int at = end; Straight(maze, at) && unit_[static_cast<std::size_t>(at)] < 0;
         at = maze.neighbour(at, Opposite(out))) {
      unit_[static_cast<std::size_t>(at)] = unit;
      position_[static_cast<std::size_t>(at)] = position++;
    }
    unit_size_.push_back(position);
  }
}

void DepthReach::BuildRow(const Maze& maze, int node, Move m, Scratch& scratch) {
  std::vector<int>& depth = scratch.depth;
  scratch.reached.clear();
  Walk(maze, node, m, 0, depth, scratch.reached);
  Row& r = rows_[static_cast<std::size_t>(node) * 4 + static_cast<std::size_t>(Index(m))];

  // objects by depth
  std::array<PillSet, kDepth> pills{};
  for (int x : scratch.reached) {
    const auto k = static_cast<std::size_t>(depth[static_cast<std::size_t>(x)]);
    if (maze.pill_index(x) >= 0) pills[k].set(maze.pill_index(x));
    if (const int p = maze.power_pill_index(x); p >= 0) {
      LTT_CHECK_LT(p, 8);  // a bit of GameState::power_pills
      r.powers[k] = static_cast<std::uint8_t>(r.powers[k] | (1u << p));
    }
  }
  for (std::size_t k = 0; k < kDepth; ++k) {
    r.pills[k] = static_cast<int>(pill_words_.size());
    for (int w = 0; w < PillSet::kWords; ++w)
      if (pills[k].word(w) != 0) pill_words_.push_back({pills[k].word(w), w});
  }
  r.pills[kDepth] = static_cast<int>(pill_words_.size());

  // the part of Pac-Man's own run walked first
  if (Straight(maze, node)) {
    r.own_unit = unit_[static_cast<std::size_t>(node)];
    for (int at = maze.neighbour(node, m);
         unit_[static_cast<std::size_t>(at)] == r.own_unit && at != node;
         at = maze.neighbour(at, m)) {
      const int p = position_[static_cast<std::size_t>(at)];
      if (r.ahead_lo > r.ahead_hi) {
        r.ahead_lo = r.ahead_hi = p;
      } else {
        r.ahead_lo = std::min(r.ahead_lo, p);
        r.ahead_hi = std::max(r.ahead_hi, p);
      }
    }
  }

  // one depth per unit: every node reached agrees with its unit (or is ahead, at depth 0),
  // and a unit is reached whole (but for the part ahead)
  int ahead_reached = 0;
  std::vector<int> touched;
  for (int x : scratch.reached) {
    const int d = depth[static_cast<std::size_t>(x)];
    const int unit = unit_[static_cast<std::size_t>(x)];
    const int p = position_[static_cast<std::size_t>(x)];
    if (unit == r.own_unit && p >= r.ahead_lo && p <= r.ahead_hi) {
      LTT_CHECK_EQ(d, 0);
      ++ahead_reached;
      continue;
    }
    int& u = scratch.unit_depth[static_cast<std::size_t>(unit)];
    if (u < 0) {
      u = d;
      touched.push_back(unit);
    }
    LTT_CHECK_EQ(u, d);
    ++scratch.unit_count[static_cast<std::size_t>(unit)];
  }
  const int ahead = std::max(0, r.ahead_hi - r.ahead_lo + 1);
  LTT_CHECK_EQ(ahead_reached, ahead);
  r.units = static_cast<int>(unit_depths_.size());
  unit_depths_.resize(unit_depths_.size() + static_cast<std::size_t>(num_units_ + 1) / 2, 0xff);
  for (int unit : touched) {
    const auto u = static_cast<std::size_t>(unit);
    const int expected = unit_size_[u] - (unit == r.own_unit ? ahead : 0);
    LTT_CHECK_EQ(scratch.unit_count[u], expected);
    const int d = scratch.unit_depth[u];
    std::uint8_t& pair = unit_depths_[static_cast<std::size_t>(r.units) + u / 2];
    pair = static_cast<std::uint8_t>(unit & 1 ? (pair & 0x0f) | (d << 4) : (pair & 0xf0) | d);
    scratch.unit_depth[u] = -1;
    scratch.unit_count[u] = 0;
  }
  for (int x : scratch.reached) depth[static_cast<std::size_t>(x)] = -1;
}

}  // namespace ltt
