// The vector environment: the same results for any thread count, each environment the
// single environment of its seed (auto-reset included), and illegal actions refused before
// anything moves.
#include "ltt/vec/vector_environment.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"

namespace ltt {
namespace {

// A uniformly random legal action per environment, read from the mask.
std::vector<std::int64_t> RandomActions(VectorEnvironment& vec, Rng& rng) {
  std::vector<std::int64_t> actions;
  for (int i = 0; i < vec.size(); ++i) {
    std::vector<std::int64_t> legal;
    for (int a = 0; a < kMaxActions; ++a)
      if (vec.mask()[static_cast<std::size_t>(i * kMaxActions + a)]) legal.push_back(a);
    actions.push_back(legal[rng.Below(static_cast<std::uint32_t>(legal.size()))]);
  }
  return actions;
}

// Every output of `steps` random steps, concatenated.
std::vector<double> Trace(const std::string& domain, int threads, int steps) {
  VectorEnvironment vec(MakeDomain(domain), MakeDomain(domain)->default_view(), 9, threads, 4);
  Rng rng(1);
  std::vector<double> out;
  for (int s = 0; s < steps; ++s) {
    vec.Step(RandomActions(vec, rng));
    for (float v : vec.obs()) out.push_back(v);
    for (int i = 0; i < vec.size(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      out.insert(out.end(),
                 {vec.reward()[u], vec.score()[u], static_cast<double>(vec.terminated()[u]),
                  static_cast<double>(vec.truncated()[u]), static_cast<double>(vec.steps()[u]),
                  static_cast<double>(vec.episode()[u])});
    }
  }
  return out;
}

TEST(VectorEnvironmentTest, AnyThreadCountGivesTheSameResults) {
  for (const std::string domain : {"pacman", "gridworld"}) {
    const auto one = Trace(domain, 1, 120);
    EXPECT_EQ(one, Trace(domain, 2, 120)) << domain;
    EXPECT_EQ(one, Trace(domain, 9, 120)) << domain;
  }
}

TEST(VectorEnvironmentTest, EachEnvironmentIsTheSingleEnvironmentOfItsSeed) {
  const auto domain = MakeDomain("gridworld:slip=0.3");
  VectorEnvironment vec(domain, "table", 3, 2, 8);
  std::vector<std::unique_ptr<Environment>> singles;
  std::vector<std::uint64_t> episode(3, 0);
  for (std::uint64_t i = 0; i < 3; ++i) {
    singles.push_back(domain->MakeEnvironment({"table"}));
    singles.back()->Reset(EpisodeSeed(EnvSeed(8, i), 0));
  }
  Rng rng(3);
  int restarts = 0;
  for (int s = 0; s < 300; ++s) {
    const auto actions = RandomActions(vec, rng);
    vec.Step(actions);
    for (std::size_t i = 0; i < 3; ++i) {
      Environment& env = *singles[i];
      if (env.terminal()) {  // the vector environment restarts it on this step
        env.Reset(EpisodeSeed(EnvSeed(8, i), ++episode[i]));
        EXPECT_EQ(vec.reward()[i], 0.0);
        ++restarts;
      } else {
        EXPECT_EQ(vec.reward()[i], env.Step(static_cast<int>(actions[i])));
      }
      EXPECT_EQ(vec.score()[i], env.episode_return());
      EXPECT_EQ(vec.steps()[i], env.episode_steps());
      EXPECT_EQ(vec.truncated()[i] != 0, env.terminal() && env.truncated());
      EXPECT_EQ(vec.terminated()[i] != 0, env.terminal() && !env.truncated());
      Observation obs;
      env.Observe(0, obs);
      const auto cell = static_cast<std::size_t>(obs.active(0)[0]);
      EXPECT_EQ(vec.obs()[i * 4 * 400 + cell], 1.0f);
      EXPECT_EQ(vec.active()[i * 4], obs.active(0)[0]);
    }
  }
  EXPECT_GE(restarts, 3);
}

TEST(VectorEnvironmentTest, AnIllegalActionIsRefusedBeforeAnythingMoves) {
  VectorEnvironment vec(MakeDomain("pacman"), "custom", 3, 2, 1);
  try {
    vec.Step(std::vector<std::int64_t>{1, 0, 1});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "vector environment step: environment 1: action 0 is not legal (legal: 1, 3)");
  }
  EXPECT_EQ(vec.steps()[0], 0);
  EXPECT_THROW(vec.Step(std::vector<std::int64_t>{1, 1}), Error);
  vec.Step(std::vector<std::int64_t>{1, 1, 3});
  EXPECT_EQ(vec.steps()[2], 1);
}

TEST(VectorEnvironmentTest, BadSizesAndViewsAreNamed) {
  EXPECT_THROW(VectorEnvironment(MakeDomain("pacman"), "custom", 0, 1, 1), Error);
  EXPECT_THROW(VectorEnvironment(MakeDomain("pacman"), "custom", 2, 3, 1), Error);
  try {
    VectorEnvironment(MakeDomain("mountain-car"), "table", 2, 1, 1);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "mountain-car: no feature view 'table' (expected tiles)");
  }
}

}  // namespace
}  // namespace ltt
