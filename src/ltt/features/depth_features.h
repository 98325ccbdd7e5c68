// The 16 "depth" features (the paper's low-asymptote student; spec/features.md §1): counts
// of pills, power pills, ghosts and edible ghosts reachable from Pac-Man's move, by the
// number of straight segments (turns, not junctions) needed to reach them, depth 0..3.
#pragma once

#include <cstdint>
#include <vector>

#include "ltt/features/feature_set.h"

namespace ltt {

class DepthFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 16;
  static constexpr int kDepth = 4;

  explicit DepthFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "depth"; }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;

 private:
  enum Kind { kPill = 0, kPower = 1, kGhost = 2, kEdible = 3 };
  void Count(int node, Move move, int depth);
  void Record(int node, int depth);

  std::shared_ptr<const Maze> maze_;
  const GameState* state_ = nullptr;
  std::array<int, kNumGhosts> ghost_node_{};  // effective nodes: the lair counts as the ghost start
  int counts_[kDepth][4] = {};
  // node -> smallest depth reached in this extraction; valid where stamp_ == stamp
  std::vector<std::uint32_t> stamp_;
  std::vector<std::int8_t> depth_of_;
  std::uint32_t stamp_now_ = 0;
};

}  // namespace ltt
