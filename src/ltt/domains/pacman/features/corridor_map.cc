#include "ltt/domains/pacman/features/corridor_map.h"

#include "ltt/core/check.h"

namespace ltt {

CorridorMap::CorridorMap(const Maze& maze) {
  const auto n_nodes = static_cast<std::size_t>(maze.num_nodes());
  starts_.assign(n_nodes * 4, Start{});
  for (int j : maze.junctions())
    for (Move m : maze.legal(j))
      starts_[static_cast<std::size_t>(j) * 4 + static_cast<std::size_t>(Index(m))] = {
          AddCorridor(maze, j, m), 0};
  const int junction_corridors = num_corridors();
  for (int c = 0; c < junction_corridors; ++c) Cover(c);
  // walks that are no suffix of a junction's corridor get their own (none on maze A)
  for (int n = 0; n < maze.num_nodes(); ++n) {
    for (Move m : maze.legal(n)) {
      Start& s = starts_[static_cast<std::size_t>(n) * 4 + static_cast<std::size_t>(Index(m))];
      if (s.corridor >= 0) continue;
      const int c = AddCorridor(maze, n, m);
      s = {c, 0};
      Cover(c);
    }
  }
  std::vector<int> junction_id(n_nodes, -1);
  for (std::size_t j = 0; j < maze.junctions().size(); ++j)
    junction_id[static_cast<std::size_t>(maze.junctions()[j])] = static_cast<int>(j);
  for (Corridor& c : corridors_) {
    c.end_id = junction_id[static_cast<std::size_t>(c.end)];
    const Move arrived = heading(c, c.length - 1);
    for (Move q : maze.legal(c.end, arrived)) {
      LTT_CHECK_LT(c.num_next, static_cast<int>(c.next.size()));
      c.next[static_cast<std::size_t>(c.num_next++)] = start(c.end, q).corridor;
    }
  }
  // places, grouped by node; a corridor passes a node at most once (the explorations keep
  // one position per ghost and corridor)
  std::vector<std::vector<Place>> by_node(n_nodes);
  for (int c = 0; c < num_corridors(); ++c) {
    for (int i = 0; i < corridor(c).length; ++i) {
      std::vector<Place>& places = by_node[static_cast<std::size_t>(node(corridor(c), i))];
      LTT_CHECK(places.empty() || places.back().corridor != c);
      places.push_back({c, i});
    }
  }
  place_begin_.assign(n_nodes + 1, 0);
  for (std::size_t n = 0; n < n_nodes; ++n) {
    place_begin_[n] = static_cast<int>(places_.size());
    places_.insert(places_.end(), by_node[n].begin(), by_node[n].end());
  }
  place_begin_[n_nodes] = static_cast<int>(places_.size());
  BuildReach();
  branch_begin_.assign(static_cast<std::size_t>(num_corridors()) + 1, 0);
  for (int c = 0; c < num_corridors(); ++c) {
    branch_begin_[static_cast<std::size_t>(c)] = static_cast<int>(branches_.size());
    AddBranches(c, 1, 0, static_cast<int>(branches_.size()));
  }
  branch_begin_.back() = static_cast<int>(branches_.size());
}

// The corridors after c, `before` nodes past the end of the corridor whose list starts at
// `begin`, depth first.
void CorridorMap::AddBranches(int c, int depth, int before, int begin) {
  if (depth > kBranchLevels) return;
  const Corridor& cor = corridor(c);
  for (int k = 0; k < cor.num_next; ++k) {
    const int next = cor.next[static_cast<std::size_t>(k)];
    const Corridor& n = corridor(next);
    const auto at = branches_.size();
    LTT_CHECK_LT(before + n.length, 1 << 15);  // fits the 16-bit fields
    LTT_CHECK_LT(num_corridors(), 1 << 15);
    branches_.push_back({static_cast<std::int16_t>(next), static_cast<std::int16_t>(n.end_id),
                         static_cast<std::int16_t>(before),
                         static_cast<std::int16_t>(before + n.length),
                         static_cast<std::uint8_t>(depth), 0});
    AddBranches(next, depth + 1, before + n.length, begin);
    const int skip = static_cast<int>(branches_.size()) - begin;
    LTT_CHECK_LT(skip, 1 << 15);
    branches_[at].skip = static_cast<std::int16_t>(skip);
  }
}

// reach(c, 1) = {c}; reach(c, l) = {c} and reach(next, l - 1) of each corridor after c.
void CorridorMap::BuildReach() {
  words_ = (num_corridors() + 63) / 64;
  const auto w = static_cast<std::size_t>(words_);
  reach_.assign(static_cast<std::size_t>(num_corridors()) * kMaxLevels * w, 0);
  auto set = [&](int c, int levels) {
    return reach_.data() +
           (static_cast<std::size_t>(c) * kMaxLevels + static_cast<std::size_t>(levels - 1)) * w;
  };
  for (int levels = 1; levels <= kMaxLevels; ++levels) {
    for (int c = 0; c < num_corridors(); ++c) {
      std::uint64_t* out = set(c, levels);
      out[static_cast<std::size_t>(c) / 64] |= std::uint64_t{1} << (static_cast<unsigned>(c) % 64);
      if (levels == 1) continue;
      const Corridor& cor = corridor(c);
      for (int k = 0; k < cor.num_next; ++k) {
        const std::uint64_t* in = set(cor.next[static_cast<std::size_t>(k)], levels - 1);
        for (std::size_t i = 0; i < w; ++i) out[i] |= in[i];
      }
    }
  }
}

// The corridor walk step of the custom features (corridor_map.h), from `from` with first move m.
int CorridorMap::AddCorridor(const Maze& maze, int from, Move m) {
  Corridor c;
  c.begin = static_cast<int>(nodes_.size());
  c.pills_begin = static_cast<int>(pills_.size());
  c.powers_begin = static_cast<int>(powers_.size());
  int at = from;
  Move move = m;
  for (int i = 0;; ++i) {
    LTT_CHECK_LT(i, maze.num_nodes());  // a loop without junctions
    at = maze.neighbour(at, move);
    LTT_CHECK_NE(at, kNoNode);
    nodes_.push_back(at);
    headings_.push_back(move);
    if (maze.pill_index(at) >= 0) pills_.push_back({i, maze.pill_index(at)});
    if (maze.power_pill_index(at) >= 0) powers_.push_back({i, maze.power_pill_index(at)});
    if (maze.is_junction(at)) {
      c.length = i + 1;
      break;
    }
    if (maze.neighbour(at, move) == kNoNode) {
      const MoveList& onward = maze.legal(at, move);
      LTT_CHECK(!onward.empty());  // a dead end
      move = onward[0];
    }
  }
  c.end = at;
  c.pills_end = static_cast<int>(pills_.size());
  c.powers_end = static_cast<int>(powers_.size());
  corridors_.push_back(c);
  return num_corridors() - 1;
}

// A walk is fixed by its node and heading: the walk from node i of corridor c heading the
// way c goes on from there is the rest of c.
void CorridorMap::Cover(int c) {
  const Corridor& cor = corridor(c);
  for (int i = 0; i + 1 < cor.length; ++i) {
    Start& s = starts_[static_cast<std::size_t>(node(cor, i)) * 4 +
                       static_cast<std::size_t>(Index(heading(cor, i + 1)))];
    if (s.corridor < 0) s = {c, i + 1};
  }
}

}  // namespace ltt
