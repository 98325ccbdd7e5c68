// Mountain Car as learners and teachers see it: one feature view, "tiles", the binary tile
// coding Zimmer, Viappiani & Weng (2014) used: 8 tilings of 16 x 16 cells over (position,
// velocity), crossed with the action (each action has its own copy of the tiles), so a
// state-action has 8 active features among 3 x 8 x 17 x 17 = 6936.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "ltt/domains/mountain_car/mountain_car.h"
#include "ltt/domains/mountain_car/tile_coding.h"
#include "ltt/learn/environment.h"
#include "ltt/learn/linear_q.h"

namespace ltt {

struct MountainCarTiling {
  int tilings = 8;
  int tiles = 16;
  std::uint64_t seed = 1;  // the tilings' offsets; a policy is only valid with its own
  // Zimmer's students bootstrap through the 500-step time-out rather than treating it as
  // terminal (the domain's timeout=bootstrap); off by default, as the runs recorded so far
  bool bootstrap_timeout = false;
};

class MountainCarEnvironment final : public Environment {
 public:
  explicit MountainCarEnvironment(MountainCarTiling tiling = {});

  int ViewIndex(const std::string& name) const override { return name == "tiles" ? 0 : -1; }
  int ViewSize(int view) const override;
  void Reset(std::uint64_t episode_seed) override;
  bool terminal() const override;
  void Observe(int view, Observation& out) override;
  double Step(int action_id) override;
  double episode_return() const override { return -static_cast<double>(steps_); }
  int episode_steps() const override { return steps_; }
  std::string DescribeState() const override;  // "x=... v=..." in full precision
  bool truncated() const override;
  bool bootstraps_at_truncation() const override { return bootstrap_timeout_; }
  // "x=-0.5 v=0 steps=0": position, velocity and the steps taken, numbers exact.
  std::string SaveState() const override;
  void LoadState(std::string_view text, std::uint64_t episode_seed) override;

  const MountainCarState& state() const { return state_; }
  void set_state(const MountainCarState& s) { state_ = s; }

 private:
  TileCoder coder_;
  MountainCarState state_;
  int steps_ = 0;
  bool bootstrap_timeout_ = false;
  std::array<int, 64> cells_{};  // one cell per tiling, reused every step
};

// The value function of Zimmer's tile-coded students: no bias, Q of every state-action
// initialised to -250 (split evenly over the active tiles).
ValueForm MountainCarValueForm(const MountainCarTiling& tiling = {});

}  // namespace ltt
