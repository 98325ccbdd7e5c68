#include "ltt/features/depth_features.h"

#include <algorithm>

namespace ltt {

DepthFeatures::DepthFeatures(std::shared_ptr<const Maze> maze)
    : maze_(std::move(maze)),
      stamp_(static_cast<std::size_t>(maze_->num_nodes()), 0),
      depth_of_(static_cast<std::size_t>(maze_->num_nodes()), 0) {}

void DepthFeatures::Extract(const GameState& state, Move move, std::span<double> out) {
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
void DepthFeatures::Count(int node, Move move, int depth) {
  if (depth >= kDepth) return;
  const Maze& maze = *maze_;
  do {
    node = maze.neighbour(node, move);
    Record(node, depth);
  } while (!maze.is_junction(node) && maze.neighbour(node, move) != kNoNode);
  for (Move next : maze.legal(node, move)) Count(node, next, depth + 1);
}

// Each node counts its objects once, at the smallest depth the walks reach it.
void DepthFeatures::Record(int node, int depth) {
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

}  // namespace ltt
