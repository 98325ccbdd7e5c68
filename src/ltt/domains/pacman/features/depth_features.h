// The 16 "depth" features (the paper's low-asymptote student): counts
// of pills, power pills, ghosts and edible ghosts reachable from Pac-Man's move, by the
// number of straight segments (turns, not junctions) needed to reach them, depth 0..3.
// The walks depend on the maze alone and are looked up (DepthReach); extraction only counts
// the objects a state still has along them.
#pragma once

#include <array>
#include <memory>

#include "ltt/domains/pacman/features/depth_reach.h"
#include "ltt/domains/pacman/features/feature_set.h"

namespace ltt {

class DepthFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 16;
  static constexpr int kDepth = 4;

  explicit DepthFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "depth"; }
  // pills_d0..d3, power_pills_d0..d3, ghosts_d0..d3, edible_ghosts_d0..d3 (d: the depth)
  std::string FeatureName(int i) const override {
    static constexpr const char* kKinds[] = {"pills", "power_pills", "ghosts", "edible_ghosts"};
    return std::string(kKinds[i / 4]) + "_d" + std::to_string(i % 4);
  }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;

  // The pills and power pills a state still has at each depth of a row. Extract counts their
  // bits with the processor's POPCNT instruction where it has one (checked once, at
  // construction) and with the portable count of core/bits.h otherwise: the same integers
  // either way. Tests call UsePortableBitCount() to compare the two.
  struct DepthCounts {
    std::array<int, kDepth> pills{}, powers{};
  };
  using CountFn = void (*)(const GameState&, const DepthReach&, const DepthReach::Row&,
                           DepthCounts&);
  void UsePortableBitCount();
  bool counts_with_instruction() const;

 private:
  std::shared_ptr<const Maze> maze_;
  std::shared_ptr<const DepthReach> reach_;  // where the walks go; shared per maze
  CountFn count_;
};

}  // namespace ltt
