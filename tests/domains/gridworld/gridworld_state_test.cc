// The gridworld's state strings: a saved state loads back exactly (the same future under the
// same actions and seed), bad fields and walls are named, and truncation is told apart from
// the goal and the damaging cell.
#include <gtest/gtest.h>

#include <string>

#include "ltt/core/error.h"
#include "ltt/core/rng.h"
#include "ltt/domains/gridworld/gridworld_environment.h"

namespace ltt {
namespace {

constexpr int kUpAction = 0, kLeftAction = 3;  // action ids

std::string ErrorOf(GridworldEnvironment& env, const std::string& text) {
  try {
    env.LoadState(text, 1);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GridworldStateTest, RoundTripAlongRandomEpisodes) {
  GridworldEnvironment env(0.3), copy(0.3);
  Rng rng(5);
  for (std::uint64_t episode = 0; episode < 20; ++episode) {
    env.Reset(episode);
    EXPECT_EQ(env.SaveState(), "row=9 col=0 steps=0 return=0");
    while (!env.terminal()) {
      const std::string saved = env.SaveState();
      copy.LoadState(saved, 11);
      EXPECT_EQ(copy.SaveState(), saved);
      EXPECT_EQ(copy.cell(), env.cell());
      EXPECT_EQ(copy.episode_return(), env.episode_return());
      env.Step(static_cast<int>(rng.Below(4)));
    }
  }
}

TEST(GridworldStateTest, TheSameStateAndSeedGiveTheSameFuture) {
  GridworldEnvironment a(0.5), b(0.5);
  a.LoadState("row=5 col=5 steps=10 return=-10", 42);
  b.LoadState("row=5 col=5 steps=10 return=-10", 42);
  while (!a.terminal()) {
    a.Step(kUpAction);
    b.Step(kUpAction);
    EXPECT_EQ(a.SaveState(), b.SaveState());
  }
  EXPECT_TRUE(b.terminal());
}

TEST(GridworldStateTest, TruncatedOnlyAtTheLimitOffTheTerminalCells) {
  GridworldEnvironment env(0.0);
  env.LoadState("row=9 col=0 steps=99 return=-99", 0);
  EXPECT_FALSE(env.terminal());
  env.Step(kLeftAction);  // a bump into the border: still on the start cell
  EXPECT_TRUE(env.terminal());
  EXPECT_TRUE(env.truncated());
  EXPECT_EQ(env.episode_return(), -100.0);
  env.LoadState("row=1 col=9 steps=99 return=-99", 0);
  env.Step(kUpAction);  // onto the goal on the last step
  EXPECT_TRUE(env.terminal());
  EXPECT_FALSE(env.truncated());
}

TEST(GridworldStateTest, BadStatesNameTheField) {
  GridworldEnvironment env;
  env.Reset(0);
  EXPECT_NE(ErrorOf(env, "row=10 col=0 steps=0 return=0")
                .find("field row='10': expected a whole number in 0..9"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "row=3 col=4 steps=0 return=0").find("(3, 4) is a wall"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "row=0 col=0 steps=101 return=0").find("field steps='101'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "row=0 col=0 steps=1 return=x").find("field return='x'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(env, "row=0 col=0 return=0").find("field 3 should be steps=..."),
            std::string::npos);
  EXPECT_EQ(env.SaveState(), "row=9 col=0 steps=0 return=0");
}

}  // namespace
}  // namespace ltt
