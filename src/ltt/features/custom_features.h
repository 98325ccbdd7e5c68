// The 7 "custom" features (the paper's high-asymptote student; spec/features.md §2):
// safety of the junctions ahead at depths 0..3, how soon a pill is reached, the value of
// chasing edible ghosts (feast) and of ghosts that may be eaten after the next power pill
// (future feast).
#pragma once

#include <array>

#include "ltt/features/feature_set.h"

namespace ltt {

class CustomFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 7;

  explicit CustomFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "custom"; }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;
  void ExtractAll(const GameState& state, const MoveList& moves, std::span<double> out) override;

 private:
  static constexpr int kDepth = 4;
  static constexpr int kMaxD = 200;
  static constexpr int kEat = 2;
  using Distances = std::array<int, kNumGhosts>;  // one per ghost

  void BeginState(const GameState& state);
  void ExtractMove(Move move, std::span<double> out);
  double FutureFeast();
  int EnemyDistance(std::size_t ghost, int node) const;
  int Safety(int node, int walked) const;
  bool ApproachingGhostOn(int node, Move heading) const;
  static double Score(const Distances& p);
  void ExploreJunctions(int node, Move move, int depth, int walked);
  Distances ExploreFeast(int node, Move move, int depth, int walked, Distances p) const;
  Distances ExploreEnemies(int node, Move move, int depth, int walked, Distances p) const;

  std::shared_ptr<const Maze> maze_;
  const GameState* state_ = nullptr;
  std::array<int, kNumGhosts> pacman_to_ghost_{};  // d(Pac-Man, ghost), -1 for the lair
  std::array<int, kDepth> depth_best_{};  // best junction safety per depth, -1 when none
  int power_depth_ = kDepth;
  int pill_depth_ = kDepth;
};

}  // namespace ltt
