// The gridworld as learners and teachers see it. Two feature views:
//   "table"   binary sparse, one feature per (cell, action): 100 x 4 = 400 features, one
//             active per row (index cell * 4 + action, cell = row * 10 + col), so a linear
//             Q-function over it is a Q-table.
//   "coords"  dense, 5 features per action in the action's own block of 4 x 5 = 20: row / 9,
//             col / 9, Manhattan distance to the goal / 18, to the damaging cell / 18, and 1,
//             zero in the other actions' blocks; a coarse view for linear learners.
// All four actions are legal in every cell. With probability `slip` the move executed is a
// uniformly random one of the four instead of the chosen one; every draw comes from the
// episode's Rng, seeded by Reset, so an episode is a function of its seed and its actions.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/core/rng.h"
#include "ltt/domains/gridworld/gridworld.h"
#include "ltt/learn/environment.h"

namespace ltt {

class GridworldEnvironment final : public Environment {
 public:
  static constexpr int kTableView = 0;
  static constexpr int kCoordsView = 1;
  static constexpr int kTableFeatures = GridworldLayout::kCells * GridworldLayout::kNumActions;
  static constexpr int kCoordsPerAction = 5;
  static constexpr int kCoordsFeatures = kCoordsPerAction * GridworldLayout::kNumActions;

  // Throws ltt::Error unless 0 <= slip <= 1.
  explicit GridworldEnvironment(double slip = GridworldLayout::kDefaultSlip);

  int ViewIndex(const std::string& name) const override;
  int ViewSize(int view) const override;
  void Reset(std::uint64_t episode_seed) override;
  bool terminal() const override;
  void Observe(int view, Observation& out) override;
  double Step(int action_id) override;
  double episode_return() const override { return return_; }
  int episode_steps() const override { return steps_; }
  std::string DescribeState() const override {  // "row,col"
    return std::to_string(cell_.row) + "," + std::to_string(cell_.col);
  }
  bool truncated() const override;
  // "r3c7.up" (table: the cell and the action) and "up.goal" (coords: the action's block).
  std::string FeatureName(int view, int i) const override;
  // "row=9 col=0 steps=0 return=0": the cell, the steps taken and the return so far; the slip
  // draws after a load come from the seed given.
  std::string SaveState() const override;
  void LoadState(std::string_view text, std::uint64_t episode_seed) override;

  double slip() const { return slip_; }
  GridCell cell() const { return cell_; }
  // The direction the last step actually moved in, and whether it was a slip.
  int last_direction() const { return last_direction_; }
  bool last_slipped() const { return last_slipped_; }

  // The table view's feature of (cell, action).
  static int TableIndex(GridCell c, int action) {
    return CellIndex(c) * GridworldLayout::kNumActions + action;
  }

 private:
  double slip_;
  Rng rng_;
  GridCell cell_ = GridworldLayout::kStart;
  int steps_ = 0;
  double return_ = 0.0;
  int last_direction_ = -1;
  bool last_slipped_ = false;
};

}  // namespace ltt
