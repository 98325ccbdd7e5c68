// Mountain Car's state strings: a saved state loads back exactly (the same future under the
// same actions), bad fields are named, and truncation is told apart from reaching the goal.
#include <gtest/gtest.h>

#include <string>

#include "ltt/core/error.h"
#include "ltt/core/rng.h"
#include "ltt/domains/mountain_car/mountain_car_environment.h"

namespace ltt {
namespace {

using L = MountainCarLimits;

std::string ErrorOf(MountainCarEnvironment& env, const std::string& text) {
  try {
    env.LoadState(text, 1);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MountainCarStateTest, RoundTripAlongRandomEpisodes) {
  MountainCarEnvironment env, copy;
  Rng rng(3);
  for (int episode = 0; episode < 5; ++episode) {
    env.Reset(0);
    EXPECT_EQ(env.SaveState(), "x=-0.5 v=0 steps=0");
    while (!env.terminal()) {
      const std::string saved = env.SaveState();
      copy.LoadState(saved, 7);
      EXPECT_EQ(copy.SaveState(), saved);
      EXPECT_EQ(copy.state().position, env.state().position);
      EXPECT_EQ(copy.state().velocity, env.state().velocity);
      EXPECT_EQ(copy.episode_steps(), env.episode_steps());
      const int action = static_cast<int>(rng.Below(3));
      copy.Step(action);
      env.Step(action);
      EXPECT_EQ(copy.SaveState(), env.SaveState());
      EXPECT_EQ(copy.terminal(), env.terminal());
    }
  }
}

TEST(MountainCarStateTest, TruncatedOnlyAtTheLimitWithoutTheGoal) {
  MountainCarEnvironment env;
  env.Reset(0);
  for (int i = 0; i < L::kMaxSteps; ++i) {
    EXPECT_FALSE(env.truncated());
    env.Step(1);  // coasting never leaves the valley
  }
  EXPECT_TRUE(env.terminal());
  EXPECT_TRUE(env.truncated());
  // at the goal on the last allowed step: terminated, not truncated
  env.LoadState("x=0.5 v=0.01 steps=500", 0);
  EXPECT_TRUE(env.terminal());
  EXPECT_FALSE(env.truncated());
}

TEST(MountainCarStateTest, BadStatesNameTheField) {
  MountainCarEnvironment env;
  env.Reset(0);
  EXPECT_NE(
      ErrorOf(env, "x=0.7 v=0 steps=0").find("field x='0.7': expected a number in [-1.2, 0.6]"),
      std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 v=0.08 steps=0").find("field v='0.08'"), std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 v=0 steps=501")
                .find("field steps='501': expected a whole number in 0..500"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 v=nan steps=1").find("field v='nan'"), std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 steps=1").find("field 2 should be v=..."), std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 v=0 steps=1 more").find("unexpected text after steps"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "").find("field 1 should be x="), std::string::npos);
  EXPECT_NE(ErrorOf(env, "x=0 v=0 steps=1.5").find("field steps='1.5'"), std::string::npos);
  // a refused state leaves the environment as it was
  EXPECT_EQ(env.SaveState(), "x=-0.5 v=0 steps=0");
}

}  // namespace
}  // namespace ltt
