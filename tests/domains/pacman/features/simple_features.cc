// The original node-by-node feature code, kept verbatim as the oracle (see the header).
#include "simple_features.h"

#include <algorithm>

namespace ltt::testing {

SimpleDepthFeatures::SimpleDepthFeatures(std::shared_ptr<const Maze> maze)
    : maze_(std::move(maze)),
      stamp_(static_cast<std::size_t>(maze_->num_nodes()), 0),
      depth_of_(static_cast<std::size_t>(maze_->num_nodes()), 0) {}

void SimpleDepthFeatures::Extract(const GameState& state, Move move, std::span<double> out) {
  state_ = &state;
  for (std::size_t g = 0; g < kNumGhosts; ++g) {
    const int node = state.ghosts[g].node;
    ghost_node_[g] = node == maze_->lair() ? maze_->ghost_start() : node;
  }
  for (auto& row : counts_) std::fill(std::begin(row), std::end(row), 0);
  if (++stamp_now_ == 0) {  // wrapped: forget every old stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  Count(state.pacman_node, move, 0);
  for (int k = 0; k < kDepth; ++k) {
    out[static_cast<std::size_t>(k)] = static_cast<double>(counts_[k][kPill]) / 220.0;
    out[static_cast<std::size_t>(4 + k)] = static_cast<double>(counts_[k][kPower]) / 2.0;
    out[static_cast<std::size_t>(8 + k)] = static_cast<double>(counts_[k][kGhost]) / 4.0;
    out[static_cast<std::size_t>(12 + k)] = static_cast<double>(counts_[k][kEdible]) / 4.0;
  }
}

// One straight segment from `node` in direction `move`, then every non-reversing branch
// one depth deeper. A segment ends at a junction or at a corner.
void SimpleDepthFeatures::Count(int node, Move move, int depth) {
  if (depth >= kDepth) return;
  const Maze& maze = *maze_;
  do {
    node = maze.neighbour(node, move);
    Record(node, depth);
  } while (!maze.is_junction(node) && maze.neighbour(node, move) != kNoNode);
  for (Move next : maze.legal(node, move)) Count(node, next, depth + 1);
}

// Each node counts its objects once, at the smallest depth the walks reach it.
void SimpleDepthFeatures::Record(int node, int depth) {
  const auto i = static_cast<std::size_t>(node);
  int old_depth = -1;
  if (stamp_[i] == stamp_now_) {
    if (depth_of_[i] <= depth) return;
    old_depth = depth_of_[i];
  }
  stamp_[i] = stamp_now_;
  depth_of_[i] = static_cast<std::int8_t>(depth);
  auto add = [&](int kind) {
    ++counts_[depth][kind];
    if (old_depth >= 0) --counts_[old_depth][kind];
  };
  const Maze& maze = *maze_;
  const int pill = maze.pill_index(node);
  if (pill >= 0 && state_->pills.test(pill)) add(kPill);
  const int power = maze.power_pill_index(node);
  if (power >= 0 && state_->power_pill_present(power)) add(kPower);
  for (std::size_t g = 0; g < kNumGhosts; ++g)
    if (ghost_node_[g] == node) add(state_->ghosts[g].edible() ? kEdible : kGhost);
}

SimpleCustomFeatures::SimpleCustomFeatures(std::shared_ptr<const Maze> maze)
    : maze_(std::move(maze)) {}

void SimpleCustomFeatures::BeginState(const GameState& state) {
  state_ = &state;
  for (std::size_t g = 0; g < kNumGhosts; ++g)
    pacman_to_ghost_[g] = maze_->distance(state.pacman_node, state.ghosts[g].node);
}

void SimpleCustomFeatures::Extract(const GameState& state, Move move, std::span<double> out) {
  BeginState(state);
  ExtractMove(move, out);
  out[6] = FutureFeast() / 2500.0 / static_cast<double>(power_depth_ + 1);
}

void SimpleCustomFeatures::ExtractAll(const GameState& state, const MoveList& moves,
                                      std::span<double> out) {
  BeginState(state);
  // future feast does not depend on the move; only its divisor does
  const double future = FutureFeast() / 2500.0;
  for (int i = 0; i < moves.size(); ++i) {
    const auto row = out.subspan(static_cast<std::size_t>(i * kSize), kSize);
    ExtractMove(moves[i], row);
    row[6] = future / static_cast<double>(power_depth_ + 1);
  }
}

void SimpleCustomFeatures::ExtractMove(Move move, std::span<double> out) {
  const int pacman = state_->pacman_node;
  depth_best_.fill(-1);
  power_depth_ = kDepth;
  pill_depth_ = kDepth;
  ExploreJunctions(pacman, move, 0, 0);

  // safety at depth 0, and no deeper safety may exceed it
  const int safety0 = std::max(0, depth_best_[0]);
  out[0] = safety0 / 200.0;
  for (std::size_t k = 1; k < kDepth; ++k)
    out[k] = std::min(safety0, std::max(0, depth_best_[k])) / 200.0;
  out[4] = (kDepth - pill_depth_) / 4.0;
  const Distances start = {kMaxD, kMaxD, kMaxD, kMaxD};
  out[5] = Score(ExploreFeast(pacman, move, 0, 0, start)) / 2500.0;
}

double SimpleCustomFeatures::FutureFeast() {
  const int pacman = state_->pacman_node;
  const Distances start = {kMaxD, kMaxD, kMaxD, kMaxD};
  double best = 0.0;
  for (Move q : maze_->legal(pacman))
    best = std::max(best, Score(ExploreEnemies(pacman, q, 0, 0, start)));
  return best;
}

// E_G(x): how far ghost G is from x, by the ghost distance; MAXD when it cannot threaten x
// (edible, in the lair, or not farther from Pac-Man than x is).
int SimpleCustomFeatures::EnemyDistance(std::size_t g, int node) const {
  const GhostState& ghost = state_->ghosts[g];
  if (ghost.edible() || ghost.node == maze_->lair()) return kMaxD;
  if (maze_->distance(state_->pacman_node, node) >= pacman_to_ghost_[g]) return kMaxD;
  return maze_->ghost_distance(ghost.node, node, ghost.last_move);
}

int SimpleCustomFeatures::Safety(int node, int walked) const {
  int nearest = EnemyDistance(0, node);
  for (std::size_t g = 1; g < kNumGhosts; ++g) nearest = std::min(nearest, EnemyDistance(g, node));
  return nearest - walked - kEat;
}

bool SimpleCustomFeatures::ApproachingGhostOn(int node, Move heading) const {
  for (const GhostState& ghost : state_->ghosts)
    if (ghost.node == node && !ghost.edible() && ghost.last_move != heading) return true;
  return false;
}

double SimpleCustomFeatures::Score(const Distances& p) {
  double sum = 0.0;
  for (int d : p) {
    const double closeness = (kMaxD - d) / 4.0;
    sum += closeness * closeness;
  }
  return sum / 4.0;
}

// The junction exploration: walk corridor by corridor, recording the best safety of each junction
// reached, and the depth of the first segment that has a pill and no power pill.
void SimpleCustomFeatures::ExploreJunctions(int node, Move move, int depth, int walked) {
  if (depth >= kDepth) return;
  const Maze& maze = *maze_;
  bool pill_seen = false, power_seen = false;
  while (true) {
    node = maze.neighbour(node, move);
    ++walked;
    if (ApproachingGhostOn(node, move)) return;
    const int power = maze.power_pill_index(node);
    if (power >= 0 && state_->power_pill_present(power)) {
      if (Safety(node, walked) <= 0) return;
      power_seen = true;
      power_depth_ = std::min(power_depth_, depth);
    }
    const int pill = maze.pill_index(node);
    if (pill >= 0 && state_->pills.test(pill)) pill_seen = true;
    if (maze.is_junction(node)) {
      const int safety = Safety(node, walked);
      if (safety <= 0) return;
      // the reference keeps a junction -> best safety map per depth and later takes its
      // maximum; that maximum is simply the largest safety recorded at the depth
      auto& best = depth_best_[static_cast<std::size_t>(depth)];
      best = std::max(best, safety);
      if (!power_seen && pill_seen && depth < pill_depth_) pill_depth_ = depth;
      for (Move next : maze.legal(node, move)) ExploreJunctions(node, next, depth + 1, walked);
      return;
    }
    if (maze.neighbour(node, move) == kNoNode) move = maze.legal(node, move)[0];
  }
}

// The feast exploration: the closest way to each edible ghost along safe corridors; at a junction
// the branch with the best score wins (the first one on ties).
SimpleCustomFeatures::Distances SimpleCustomFeatures::ExploreFeast(int node, Move move, int depth,
                                                                   int walked, Distances p) const {
  if (depth >= kDepth + 1) return p;
  const Maze& maze = *maze_;
  while (true) {
    node = maze.neighbour(node, move);
    ++walked;
    const int power = maze.power_pill_index(node);
    if (power >= 0 && state_->power_pill_present(power)) return p;
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      const GhostState& ghost = state_->ghosts[g];
      if (ghost.node != node) continue;
      if (!ghost.edible()) {
        if (ghost.last_move != move) return p;
        continue;
      }
      if (Safety(node, walked) <= 0) return p;
      if (walked < p[g]) p[g] = walked;
    }
    if (maze.is_junction(node)) {
      Distances best = p;
      double best_score = Score(p);
      for (Move next : maze.legal(node, move)) {
        const Distances r = ExploreFeast(node, next, depth + 1, walked, p);
        const double s = Score(r);
        if (s > best_score) {
          best = r;
          best_score = s;
        }
      }
      return best;
    }
    if (maze.neighbour(node, move) == kNoNode) move = maze.legal(node, move)[0];
  }
}

// The enemy exploration: the closest approaching (non-edible) ghost of each kind, three segments
// deep.
SimpleCustomFeatures::Distances SimpleCustomFeatures::ExploreEnemies(int node, Move move, int depth,
                                                                     int walked,
                                                                     Distances p) const {
  if (depth >= 3) return p;
  const Maze& maze = *maze_;
  while (true) {
    node = maze.neighbour(node, move);
    ++walked;
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      const GhostState& ghost = state_->ghosts[g];
      if (ghost.node == node && !ghost.edible() && ghost.last_move != move && walked < p[g])
        p[g] = walked;
    }
    if (maze.is_junction(node)) {
      Distances best = p;
      double best_score = Score(p);
      for (Move next : maze.legal(node, move)) {
        const Distances r = ExploreEnemies(node, next, depth + 1, walked, p);
        const double s = Score(r);
        if (s > best_score) {
          best = r;
          best_score = s;
        }
      }
      return best;
    }
    if (maze.neighbour(node, move) == kNoNode) move = maze.legal(node, move)[0];
  }
}

}  // namespace ltt::testing
