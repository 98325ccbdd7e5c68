#include "corridor_environment.h"

#include "ltt/core/check.h"
#include "ltt/core/error.h"

namespace ltt::examples {

CorridorEnvironment::CorridorEnvironment(int length, double slip) : length_(length), slip_(slip) {
  if (length < 3)
    throw Error("corridor length = " + std::to_string(length) + ": expected at least 3");
  if (!(slip >= 0.0 && slip <= 1.0))
    throw Error("corridor slip = " + std::to_string(slip) + ": expected a probability in [0, 1]");
  cell_ = start_cell();
}

int CorridorEnvironment::ViewIndex(const std::string& name) const {
  if (name == "table") return kTableView;
  if (name == "position") return kPositionView;
  return -1;
}

int CorridorEnvironment::ViewSize(int view) const {
  LTT_CHECK(view == kTableView || view == kPositionView);
  return view == kTableView ? length_ * kNumActions : kPositionFeatures;
}

void CorridorEnvironment::Reset(std::uint64_t episode_seed) {
  rng_.Seed(episode_seed);
  cell_ = start_cell();
  steps_ = 0;
  return_ = 0.0;
}

bool CorridorEnvironment::terminal() const {
  return cell_ == 0 || cell_ == length_ - 1 || steps_ >= max_steps();
}

void CorridorEnvironment::Observe(int view, Observation& out) {
  // Reset and ResetSparse reuse the observation's storage: no allocation after the first
  if (view == kTableView) {
    out.ResetSparse(kNumActions, length_ * kNumActions, 1);
    for (int a = 0; a < kNumActions; ++a) {
      out.set_action(a, a);
      out.mutable_active(a)[0] = cell_ * kNumActions + a;
    }
    return;
  }
  LTT_CHECK(view == kPositionView);
  out.Reset(kNumActions, kPositionFeatures);
  const double x = cell_ / static_cast<double>(length_ - 1);
  const double own[kPositionPerAction] = {x, 1.0 - x, 1.0};
  for (int a = 0; a < kNumActions; ++a) {
    out.set_action(a, a);
    std::span<double> row = out.mutable_features(a);
    for (double& v : row) v = 0.0;
    for (int k = 0; k < kPositionPerAction; ++k)
      row[static_cast<std::size_t>(a * kPositionPerAction + k)] = own[k];
  }
}

double CorridorEnvironment::Step(int action_id) {
  LTT_CHECK(action_id == kLeft || action_id == kRight);
  LTT_CHECK(!terminal());
  // one draw every step whatever the action, so a seed's draws do not depend on the actions
  const bool slipped = rng_.Uniform() < slip_;
  const int direction = (action_id == kRight) != slipped ? 1 : -1;
  cell_ += direction;
  ++steps_;
  const double reward = cell_ == length_ - 1 ? kGoalReward : cell_ == 0 ? kTrapReward : kStepReward;
  return_ += reward;
  return reward;
}

}  // namespace ltt::examples
