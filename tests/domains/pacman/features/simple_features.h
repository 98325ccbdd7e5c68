// The feature sets as first written: a node-by-node transcription of the reference code with
// no precomputation. Test-only: the equivalence test holds the fast sets in
// src/ltt/domains/pacman/features to these, bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ltt/domains/pacman/features/feature_set.h"

namespace ltt::testing {

class SimpleDepthFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 16;
  static constexpr int kDepth = 4;

  explicit SimpleDepthFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "simple-depth"; }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;

 private:
  enum Kind { kPill = 0, kPower = 1, kGhost = 2, kEdible = 3 };
  void Count(int node, Move move, int depth);
  void Record(int node, int depth);

  std::shared_ptr<const Maze> maze_;
  const GameState* state_ = nullptr;
  std::array<int, kNumGhosts> ghost_node_{};  // the lair counts as the ghost start
  int counts_[kDepth][4] = {};
  std::vector<std::uint32_t> stamp_;  // node -> smallest depth, valid where stamp_ == now
  std::vector<std::int8_t> depth_of_;
  std::uint32_t stamp_now_ = 0;
};

class SimpleCustomFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 7;

  explicit SimpleCustomFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "simple-custom"; }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;
  void ExtractAll(const GameState& state, const MoveList& moves, std::span<double> out) override;

 private:
  static constexpr int kDepth = 4;
  static constexpr int kMaxD = 200;
  static constexpr int kEat = 2;
  using Distances = std::array<int, kNumGhosts>;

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
  std::array<int, kNumGhosts> pacman_to_ghost_{};
  std::array<int, kDepth> depth_best_{};
  int power_depth_ = kDepth;
  int pill_depth_ = kDepth;
};

}  // namespace ltt::testing
