#include "ltt/domains/gridworld/gridworld_environment.h"

#include <cmath>
#include <cstdlib>

#include "ltt/core/check.h"
#include "ltt/core/error.h"
#include "ltt/learn/state_text.h"

namespace ltt {
namespace {

using L = GridworldLayout;

double Manhattan(GridCell a, GridCell b) {
  return static_cast<double>(std::abs(a.row - b.row) + std::abs(a.col - b.col));
}

}  // namespace

GridworldEnvironment::GridworldEnvironment(double slip) : slip_(slip) {
  if (!(slip >= 0.0 && slip <= 1.0))
    throw Error("gridworld slip = " + std::to_string(slip) + ": expected a probability in [0, 1]");
}

int GridworldEnvironment::ViewIndex(const std::string& name) const {
  if (name == "table") return kTableView;
  if (name == "coords") return kCoordsView;
  return -1;
}

int GridworldEnvironment::ViewSize(int view) const {
  LTT_CHECK(view == kTableView || view == kCoordsView);
  return view == kTableView ? kTableFeatures : kCoordsFeatures;
}

void GridworldEnvironment::Reset(std::uint64_t episode_seed) {
  rng_.Seed(episode_seed);
  cell_ = L::kStart;
  steps_ = 0;
  return_ = 0.0;
  last_direction_ = -1;
  last_slipped_ = false;
}

bool GridworldEnvironment::terminal() const {
  return IsTerminalCell(cell_) || steps_ >= L::kMaxSteps;
}

void GridworldEnvironment::Observe(int view, Observation& out) {
  if (view == kTableView) {
    out.ResetSparse(L::kNumActions, kTableFeatures, 1);
    for (int a = 0; a < L::kNumActions; ++a) {
      out.set_action(a, a);
      out.mutable_active(a)[0] = TableIndex(cell_, a);
    }
    return;
  }
  LTT_CHECK(view == kCoordsView);
  out.Reset(L::kNumActions, kCoordsFeatures);
  const double far = static_cast<double>(L::kRows - 1 + L::kCols - 1);
  const double own[kCoordsPerAction] = {
      cell_.row / static_cast<double>(L::kRows - 1), cell_.col / static_cast<double>(L::kCols - 1),
      Manhattan(cell_, L::kGoal) / far, Manhattan(cell_, L::kDamage) / far, 1.0};
  for (int a = 0; a < L::kNumActions; ++a) {
    out.set_action(a, a);
    std::span<double> row = out.mutable_features(a);
    for (double& v : row) v = 0.0;
    for (int k = 0; k < kCoordsPerAction; ++k) {
      const int feature = a * kCoordsPerAction + k;
      row[static_cast<std::size_t>(feature)] = own[k];
    }
  }
}

double GridworldEnvironment::Step(int action_id) {
  LTT_CHECK(action_id >= 0 && action_id < L::kNumActions);
  LTT_CHECK(!terminal());
  // one uniform draw every step, a second only when it slips: the draws of a seed are the
  // same whatever the actions
  last_slipped_ = rng_.Uniform() < slip_;
  last_direction_ = last_slipped_ ? static_cast<int>(rng_.Below(L::kNumActions)) : action_id;
  cell_ = GridMove(cell_, last_direction_);
  ++steps_;
  const double reward = ArrivalReward(cell_);
  return_ += reward;
  return reward;
}

std::string GridworldEnvironment::FeatureName(int view, int i) const {
  static constexpr const char* kActions[] = {"up", "right", "down", "left"};
  static constexpr const char* kCoords[kCoordsPerAction] = {"row", "col", "goal", "damage", "bias"};
  LTT_CHECK(i >= 0 && i < ViewSize(view));
  if (view == kTableView) {
    const GridCell c = CellAt(i / L::kNumActions);
    return "r" + std::to_string(c.row) + "c" + std::to_string(c.col) + "." +
           kActions[i % L::kNumActions];
  }
  return std::string(kActions[i / kCoordsPerAction]) + "." + kCoords[i % kCoordsPerAction];
}

bool GridworldEnvironment::truncated() const {
  return steps_ >= L::kMaxSteps && !IsTerminalCell(cell_);
}

std::string GridworldEnvironment::SaveState() const {
  return "row=" + std::to_string(cell_.row) + " col=" + std::to_string(cell_.col) +
         " steps=" + std::to_string(steps_) + " return=" + ShortestNumber(return_);
}

void GridworldEnvironment::LoadState(std::string_view text, std::uint64_t episode_seed) {
  static constexpr const char* kKeys[] = {"row", "col", "steps", "return"};
  const StateText fields(text, kKeys, "gridworld state");
  const GridCell cell{static_cast<int>(fields.Whole(0, 0, L::kRows - 1)),
                      static_cast<int>(fields.Whole(1, 0, L::kCols - 1))};
  if (IsWall(cell))
    throw Error("gridworld state '" + Shorten(text) + "': (" + std::to_string(cell.row) + ", " +
                std::to_string(cell.col) + ") is a wall: expected an open cell");
  const long steps = fields.Whole(2, 0, L::kMaxSteps);
  // a return is -1 per step plus at most one end reward, so no state has more than these
  const double bound = L::kGoalReward + static_cast<double>(L::kMaxSteps);
  const double ret = fields.Number(3, -bound, bound);
  Reset(episode_seed);
  cell_ = cell;
  steps_ = static_cast<int>(steps);
  return_ = ret;
}

}  // namespace ltt
