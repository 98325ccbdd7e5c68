// Zimmer's student (gradient Sarsa(lambda) over the tile coding, epsilon 0.05, alpha 0.08
// split over 8 tilings, lambda 0.9, gamma 1, Q starting at -250) learns to climb out, and
// its learning loop allocates nothing once warm, and what it learns is pinned bit for bit.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "ltt/domains/mountain_car/mountain_car_student.h"
#include "ltt/learn/agent.h"
#include "ltt/learn/training.h"

namespace ltt {
namespace {

TEST(MountainCarLearningTest, ZimmersParameters) {
  const LearnerParams p = MountainCarStudentParams();
  EXPECT_DOUBLE_EQ(p.alpha, 0.01);
  EXPECT_EQ(p.epsilon, 0.05);
  EXPECT_EQ(p.gamma, 1.0);
  EXPECT_EQ(p.lambda, 0.9);
}

TEST(MountainCarLearningTest, TheValueFunctionStartsAtMinus250WithoutBias) {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  env.Reset(0);
  Observation obs;
  env.Observe(0, obs);
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(learner->q().Value(obs.row(a)), -250.0);
  EXPECT_FALSE(learner->q().has_bias());
}

TEST(MountainCarLearningTest, SarsaLearnsToClimbOut) {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  Student student(*learner, 0);
  Rng rng(11);
  TrainingProtocol protocol;
  protocol.episodes = 200;
  protocol.eval_every = 100;
  protocol.eval_games = 1;  // the dynamics are deterministic: one greedy game says it all
  const TrainingResult r = Train(env, student, protocol, RunSeeds{5}, rng);
  ASSERT_EQ(r.curve.size(), 3u);
  EXPECT_EQ(r.curve.front().mean_score, -500.0);  // untrained: optimism never reaches the goal
  EXPECT_GT(r.curve.back().mean_score, -200.0);   // the best policies take about 100 steps
  EXPECT_TRUE(learner->q().AllFinite());
}

// What 300 training episodes from seed 21 leave behind, recorded before the learner's trace
// slots were made branch-free and its loops vectorised: any change to the arithmetic of
// Zimmer's student (its order, its rounding, a lost or doubled trace) moves these numbers.
TEST(MountainCarLearningTest, WhatItLearnsIsPinnedBitForBit) {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  Student student(*learner, 0);
  Rng rng(21);
  long steps = 0;
  for (std::uint64_t e = 0; e < 300; ++e) steps += RunEpisode(env, student, false, e, rng).length;
  double sum = 0.0, weighted = 0.0;
  long moved = 0;  // weights no longer at their start, -250 / 8
  const auto w = learner->q().weights();
  for (std::size_t i = 0; i < w.size(); ++i) {
    sum += w[i];
    weighted += w[i] * static_cast<double>(i % 97);
    moved += w[i] != -31.25;
  }
  EXPECT_EQ(steps, 79271);
  EXPECT_EQ(sum, -0x1.99f9e059c336dp+17);
  EXPECT_EQ(weighted, -0x1.32cabb8ff3992p+23);
  EXPECT_EQ(moved, 4159);
}

TEST(MountainCarLearningTest, LearningAllocatesNothingOnceWarm) {
  MountainCarEnvironment env;
  auto learner = MakeMountainCarStudent(env);
  Student student(*learner, 0);
  Rng rng(3);
  RunEpisode(env, student, false, 1, rng);  // warm: storage grows to its size once
  const long before = testing::AllocationCount();
  for (std::uint64_t e = 2; e < 12; ++e) RunEpisode(env, student, false, e, rng);
  EXPECT_EQ(testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace ltt
