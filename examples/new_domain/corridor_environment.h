// A corridor of `length` cells walked left or right: a trap at cell 0, the goal at the last
// cell, the walk starting a third of the way along. Each move costs -1; arriving at the goal
// gives +10 and at the trap -10 instead, and either ends the episode, as do 4 * length
// moves. With probability `slip` a move goes the other way; the draw comes from the
// episode's Rng, seeded by Reset, so an episode is a function of its seed and its actions.
//
// Two feature views, both offered always (CorridorDomain selects and orders them):
//   "table"     binary sparse, one feature per (cell, action), index cell * 2 + action: a
//               linear learner over it is a Q-table.
//   "position"  dense, 3 features per action in the action's own block of 2 x 3 = 6:
//               x = cell / (length - 1), 1 - x and 1, zero in the other action's block, so
//               one shared weight vector still values the two moves apart.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/core/rng.h"
#include "ltt/learn/environment.h"

namespace ltt::examples {

class CorridorEnvironment final : public Environment {
 public:
  static constexpr int kLeft = 0, kRight = 1, kNumActions = 2;
  static constexpr int kTableView = 0, kPositionView = 1;
  static constexpr int kPositionPerAction = 3;
  static constexpr int kPositionFeatures = kPositionPerAction * kNumActions;
  static constexpr double kStepReward = -1.0, kGoalReward = 10.0, kTrapReward = -10.0;

  // Throws ltt::Error unless length >= 3 and 0 <= slip <= 1.
  CorridorEnvironment(int length, double slip);

  int ViewIndex(const std::string& name) const override;
  int ViewSize(int view) const override;
  void Reset(std::uint64_t episode_seed) override;
  bool terminal() const override;
  void Observe(int view, Observation& out) override;
  double Step(int action_id) override;
  double episode_return() const override { return return_; }
  int episode_steps() const override { return steps_; }

  int length() const { return length_; }
  int cell() const { return cell_; }
  int start_cell() const { return length_ / 3; }
  int max_steps() const { return 4 * length_; }

 private:
  int length_;
  double slip_;
  Rng rng_;
  int cell_ = 0;
  int steps_ = 0;
  double return_ = 0.0;
};

}  // namespace ltt::examples
