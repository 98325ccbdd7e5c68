// The domain's timeout option: Zimmer's students bootstrap through the 500-step time-out;
// by default it is terminal for the student's update, as in every run recorded so far.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/mountain_car/mountain_car_domain.h"
#include "ltt/learn/agent.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"

namespace ltt {
namespace {

// The weights of a student after its first episode, which times out (Q from -250: the
// untrained car does not reach the goal in 500 steps).
std::vector<double> AfterFirstEpisode(bool bootstrap, int* steps, bool* truncated) {
  MountainCarTiling tiling;
  tiling.bootstrap_timeout = bootstrap;
  const MountainCarDomain domain(tiling);
  auto env = domain.MakeEnvironment({"tiles"});
  auto learner = MakeRegisteredLearner("sarsa", env->ViewSize(0), domain.StudentParams("sarsa"),
                                       domain.StudentValueForm("tiles"));
  Student student(*learner, 0);
  Rng rng(3);
  RunEpisode(*env, student, /*test=*/false, 11, rng);
  *steps = env->episode_steps();
  *truncated = env->truncated();
  EXPECT_EQ(env->bootstraps_at_truncation(), bootstrap);
  const auto w = learner->q().weights();
  return {w.begin(), w.end()};
}

TEST(MountainCarTimeoutTest, BootstrappingChangesOnlyTheLastUpdateOfATimedOutEpisode) {
  int steps_t = 0, steps_b = 0;
  bool cut_t = false, cut_b = false;
  const std::vector<double> terminal = AfterFirstEpisode(false, &steps_t, &cut_t);
  const std::vector<double> bootstrap = AfterFirstEpisode(true, &steps_b, &cut_b);
  ASSERT_TRUE(cut_t);
  ASSERT_TRUE(cut_b);
  EXPECT_EQ(steps_t, 500);
  EXPECT_EQ(steps_b, 500);
  // the same trajectory; the last update bootstraps from Q(s', a') ~ -250 instead of 0, so
  // the weights of the last state-actions are lower
  double sum_t = 0, sum_b = 0;
  for (std::size_t i = 0; i < terminal.size(); ++i) sum_t += terminal[i], sum_b += bootstrap[i];
  EXPECT_LT(sum_b, sum_t);
}

TEST(MountainCarTimeoutTest, TheDomainParameterChoosesIt) {
  EXPECT_FALSE(MakeDomain("mountain-car")->MakeEnvironment({"tiles"})->bootstraps_at_truncation());
  EXPECT_TRUE(MakeDomain("mountain-car:timeout=bootstrap")
                  ->MakeEnvironment({"tiles"})
                  ->bootstraps_at_truncation());
  EXPECT_THROW(MakeDomain("mountain-car:timeout=later"), Error);
}

}  // namespace
}  // namespace ltt
