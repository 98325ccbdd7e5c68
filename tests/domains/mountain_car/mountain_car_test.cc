// The dynamics against values worked out from the formulas by hand (in double precision),
// and an every-step random simulation: bounds, rewards, the episode limit, observations.
#include "ltt/domains/mountain_car/mountain_car.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "ltt/core/rng.h"
#include "ltt/domains/mountain_car/mountain_car_environment.h"

namespace ltt {
namespace {

using L = MountainCarLimits;

TEST(MountainCarTest, OneStepFollowsTheFormulas) {
  // v = 0.001 - 0.0025 cos(-1.5); x = -0.5 + v
  const MountainCarState s1 = MountainCarStep({}, 2);
  EXPECT_DOUBLE_EQ(s1.velocity, 0.0008231569958307428);
  EXPECT_DOUBLE_EQ(s1.position, -0.49917684300416926);
  // pushing back
  const MountainCarState s2 = MountainCarStep(s1, 0);
  EXPECT_DOUBLE_EQ(s2.velocity, -0.00035984367518397545);
  EXPECT_DOUBLE_EQ(s2.position, -0.49953668667935325);
}

// Pushing the way the car already moves pumps energy in: the goal in 124 steps.
TEST(MountainCarTest, PumpingEnergyReachesTheGoalIn124Steps) {
  MountainCarEnvironment env;
  env.Reset(0);
  while (!env.terminal()) env.Step(env.state().velocity >= 0 ? 2 : 0);
  EXPECT_EQ(env.episode_steps(), 124);
  EXPECT_TRUE(AtGoal(env.state()));
  EXPECT_DOUBLE_EQ(env.state().position, 0.5349499825655736);
  EXPECT_EQ(env.episode_return(), -124.0);
}

// The car is underpowered: full throttle alone never climbs out; the episode ends at 500.
TEST(MountainCarTest, FullThrottleAloneHitsTheStepLimit) {
  MountainCarEnvironment env;
  env.Reset(0);
  double highest = -2;
  while (!env.terminal()) {
    env.Step(2);
    highest = std::max(highest, env.state().position);
  }
  EXPECT_EQ(env.episode_steps(), L::kMaxSteps);
  EXPECT_FALSE(AtGoal(env.state()));
  EXPECT_LT(highest, -0.26);
}

TEST(MountainCarTest, TheLeftWallStopsTheCar) {
  const MountainCarState s = MountainCarStep({-1.15, -0.07}, 0);
  EXPECT_EQ(s.position, L::kMinPosition);
  EXPECT_EQ(s.velocity, 0.0);
  // moving away from the wall keeps its speed
  const MountainCarState away = MountainCarStep({-1.2, 0.01}, 2);
  EXPECT_GT(away.velocity, 0.0);
}

TEST(MountainCarTest, SpeedIsClamped) {
  // left of the valley's bottom gravity pulls forward too: v would be 0.0715
  const MountainCarState s = MountainCarStep({-0.6, 0.0699}, 2);
  EXPECT_EQ(s.velocity, L::kMaxSpeed);
}

// Random play, checked at every step.
TEST(MountainCarTest, RandomSimulationKeepsEveryInvariant) {
  MountainCarEnvironment env;
  Rng rng(7);
  Observation obs;
  int goals = 0;
  for (int episode = 0; episode < 200; ++episode) {
    env.Reset(static_cast<std::uint64_t>(episode));
    EXPECT_EQ(env.state().position, L::kStartPosition);
    EXPECT_EQ(env.state().velocity, 0.0);
    double total = 0;
    while (!env.terminal()) {
      env.Observe(0, obs);
      ASSERT_EQ(obs.num_actions(), 3);
      ASSERT_TRUE(obs.sparse());
      ASSERT_EQ(obs.active_per_row(), 8);
      std::set<int> all;
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(obs.action(a), a);
        for (int i : obs.active(a)) {
          ASSERT_GE(i, 0);
          ASSERT_LT(i, env.ViewSize(0));
          all.insert(i);
        }
      }
      ASSERT_EQ(all.size(), 24u) << "every action has its own 8 tiles";
      const double r = env.Step(static_cast<int>(rng.Below(3)));
      ASSERT_EQ(r, -1.0);
      total += r;
      const MountainCarState& s = env.state();
      ASSERT_TRUE(std::isfinite(s.position) && std::isfinite(s.velocity));
      ASSERT_GE(s.position, L::kMinPosition);
      ASSERT_LE(s.position, L::kMaxPosition);
      ASSERT_LE(std::abs(s.velocity), L::kMaxSpeed);
      ASSERT_LE(env.episode_steps(), L::kMaxSteps);
    }
    EXPECT_EQ(total, env.episode_return());
    EXPECT_TRUE(AtGoal(env.state()) || env.episode_steps() == L::kMaxSteps);
    goals += AtGoal(env.state()) ? 1 : 0;
  }
  EXPECT_LT(goals, 200);  // random play rarely climbs out
}

TEST(MountainCarTest, ViewsAndBadTilings) {
  MountainCarEnvironment env;
  EXPECT_EQ(env.ViewIndex("tiles"), 0);
  EXPECT_EQ(env.ViewIndex("depth"), -1);
  EXPECT_EQ(env.ViewSize(0), 3 * 8 * 17 * 17);
  EXPECT_THROW(MountainCarEnvironment(MountainCarTiling{.tilings = 0}), Error);
  EXPECT_THROW(MountainCarEnvironment(MountainCarTiling{.tiles = 0}), Error);
}

}  // namespace
}  // namespace ltt
