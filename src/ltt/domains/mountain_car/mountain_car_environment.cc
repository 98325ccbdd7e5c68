#include "ltt/domains/mountain_car/mountain_car_environment.h"

#include <algorithm>
#include <cstdio>

#include "ltt/core/error.h"
#include "ltt/learn/state_text.h"

namespace ltt {
namespace {

TileCoder MakeCoder(const MountainCarTiling& t) {
  using L = MountainCarLimits;
  if (t.tilings < 1 || t.tilings > 64)
    throw Error("mountain car tilings = " + std::to_string(t.tilings) + ": expected 1..64");
  if (t.tiles < 1 || t.tiles > 256)
    throw Error("mountain car tiles = " + std::to_string(t.tiles) + ": expected 1..256");
  return TileCoder({L::kMinPosition, L::kMaxPosition, -L::kMaxSpeed, L::kMaxSpeed}, t.tilings,
                   t.tiles, t.seed);
}

}  // namespace

MountainCarEnvironment::MountainCarEnvironment(MountainCarTiling tiling)
    : coder_(MakeCoder(tiling)), bootstrap_timeout_(tiling.bootstrap_timeout) {}

int MountainCarEnvironment::ViewSize(int view) const {
  LTT_CHECK(view == 0);
  return MountainCarLimits::kNumActions * coder_.size();
}

void MountainCarEnvironment::Reset(std::uint64_t /*episode_seed*/) {
  state_ = MountainCarState{};
  steps_ = 0;
}

bool MountainCarEnvironment::terminal() const {
  return AtGoal(state_) || steps_ >= MountainCarLimits::kMaxSteps;
}

void MountainCarEnvironment::Observe(int view, Observation& out) {
  LTT_DCHECK(view == 0);
  (void)view;
  const int k = coder_.tilings();
  out.ResetSparse(MountainCarLimits::kNumActions, ViewSize(0), k);
  const std::span<int> cells(cells_.data(), static_cast<std::size_t>(k));
  coder_.Encode(state_.position, state_.velocity, cells);
  for (int a = 0; a < MountainCarLimits::kNumActions; ++a) {
    out.set_action(a, a);
    const int base = a * coder_.size();  // the action's own copy of the tiles
    std::span<int> row = out.mutable_active(a);
    for (int t = 0; t < k; ++t)
      row[static_cast<std::size_t>(t)] = base + cells[static_cast<std::size_t>(t)];
  }
}

double MountainCarEnvironment::Step(int action_id) {
  LTT_CHECK(action_id >= 0 && action_id < MountainCarLimits::kNumActions);
  state_ = MountainCarStep(state_, action_id);
  ++steps_;
  return -1.0;
}

bool MountainCarEnvironment::truncated() const {
  return steps_ >= MountainCarLimits::kMaxSteps && !AtGoal(state_);
}

std::string MountainCarEnvironment::SaveState() const {
  return "x=" + ShortestNumber(state_.position) + " v=" + ShortestNumber(state_.velocity) +
         " steps=" + std::to_string(steps_);
}

void MountainCarEnvironment::LoadState(std::string_view text, std::uint64_t /*episode_seed*/) {
  using L = MountainCarLimits;
  static constexpr const char* kKeys[] = {"x", "v", "steps"};
  const StateText fields(text, kKeys, "mountain-car state");
  // the ranges the dynamics keep the car in, so that a loaded state is one an episode reaches
  const double x = fields.Number(0, L::kMinPosition, L::kMaxPosition);
  const double v = fields.Number(1, -L::kMaxSpeed, L::kMaxSpeed);
  const long steps = fields.Whole(2, 0, L::kMaxSteps);
  state_ = {x, v};
  steps_ = static_cast<int>(steps);
}

ValueForm MountainCarValueForm(const MountainCarTiling& tiling) {
  return ValueForm{.bias = false, .initial_weight = -250.0 / tiling.tilings};
}

std::string MountainCarEnvironment::DescribeState() const {
  char text[96];
  std::snprintf(text, sizeof text, "x=%.17g v=%.17g", state_.position, state_.velocity);
  return text;
}

}  // namespace ltt
