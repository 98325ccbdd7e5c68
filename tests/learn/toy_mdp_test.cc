// Learners on tiny environments whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "ltt/learn/make_learner.h"
#include "ltt/learn/q_lambda.h"
#include "ltt/learn/r_learning.h"
#include "ltt/learn/sarsa.h"
#include "ltt/learn/training.h"

namespace ltt {
namespace {

// A chain of states 0..n-1 with one-hot (state, action) features. Action 1 moves right,
// action 0 stays; reaching the last state pays 1 and ends the episode. `continuing`
// instead wraps back to state 0 and the episode ends after `horizon` steps.
class Chain final : public Environment {
 public:
  Chain(int n, bool continuing = false, int horizon = 0)
      : n_(n), continuing_(continuing), horizon_(horizon) {}
  int ViewIndex(const std::string&) const override { return 0; }
  int ViewSize(int) const override { return 2 * n_; }
  void Reset(std::uint64_t) override {
    s_ = 0;
    steps_ = 0;
    ret_ = 0;
    done_ = false;
  }
  bool terminal() const override { return done_; }
  void Observe(int, Observation& out) override {
    out.Reset(2, 2 * n_);
    for (int a = 0; a < 2; ++a) {
      out.set_action(a, a);
      auto row = out.mutable_features(a);
      for (double& v : row) v = 0.0;
      row[static_cast<std::size_t>(2 * s_ + a)] = 1.0;
    }
  }
  double Step(int action) override {
    ++steps_;
    double r = 0.0;
    if (action == 1) ++s_;
    if (s_ == n_ - 1) {
      r = 1.0;
      if (continuing_)
        s_ = 0;
      else
        done_ = true;
    }
    if (continuing_ && steps_ >= horizon_) done_ = true;
    ret_ += r;
    return r;
  }
  double episode_return() const override { return ret_; }
  int episode_steps() const override { return steps_; }

 private:
  int n_, s_ = 0, steps_ = 0;
  bool continuing_;
  int horizon_;
  bool done_ = false;
  double ret_ = 0;
};

// With one-hot features the bias is shared by all pairs; Q(s, a) = b + w[s, a].
double QOf(const Learner& l, int s, int a) {
  return l.q().bias() + l.q().weights()[static_cast<std::size_t>(2 * s + a)];
}

TEST(ToyMdpTest, QLearningFindsTheDiscountedValues) {
  // a 4-state chain, gamma 0.9: Q*(s, right) = 0.9^(2 - s); Q*(s, stay) = 0.9 Q*(s, right)
  LearnerParams p;
  p.alpha = 0.1;
  p.epsilon = 0.3;
  p.gamma = 0.9;
  p.lambda = 0.0;
  QLambda learner(8, p);
  Chain chain(4);
  Student student(learner, 0);
  Rng rng(3);
  TrainingProtocol protocol;
  protocol.episodes = 3000;
  protocol.eval_every = 0;
  Train(chain, student, protocol, RunSeeds{1}, rng);
  for (int s = 0; s < 3; ++s) {
    const double right = std::pow(0.9, 2 - s);
    EXPECT_NEAR(QOf(learner, s, 1), right, 0.02) << "state " << s;
    EXPECT_NEAR(QOf(learner, s, 0), 0.9 * right, 0.03) << "state " << s;
  }
}

TEST(ToyMdpTest, SarsaLambdaLearnsTheGreedyPath) {
  // on-policy with epsilon 0.1: values are below Q* but right must beat stay everywhere,
  // and greedy evaluation walks straight to the goal in 3 steps
  LearnerParams p;
  p.alpha = 0.1;
  p.epsilon = 0.1;
  p.gamma = 0.9;
  p.lambda = 0.9;
  Sarsa learner(8, p);
  Chain chain(4);
  Student student(learner, 0);
  Rng rng(4);
  TrainingProtocol protocol;
  protocol.episodes = 2000;
  protocol.eval_every = 0;
  Train(chain, student, protocol, RunSeeds{2}, rng);
  for (int s = 0; s < 3; ++s) EXPECT_GT(QOf(learner, s, 1), QOf(learner, s, 0)) << "state " << s;
  EXPECT_NEAR(QOf(learner, 2, 1), 1.0, 0.05);
  const EpisodeResult greedy = RunEpisode(chain, student, /*test=*/true, 0, rng);
  EXPECT_EQ(greedy.length, 3);
}

TEST(ToyMdpTest, RLearningFindsTheAverageReward) {
  // continuing 3-state cycle: always moving right earns 1 every 2 steps, so the optimal
  // average reward is 0.5; rho must approach it, and moving right must look better than
  // staying in both states. Driven as a continuing task (no episode end).
  LearnerParams p;
  p.alpha = 0.05;
  p.epsilon = 0.02;
  p.lambda = 0.0;
  p.beta = 0.005;
  RLearning learner(6, p);
  Chain chain(3, /*continuing=*/true, /*horizon=*/1 << 30);
  Rng rng(5);
  Observation obs;
  chain.Reset(0);
  chain.Observe(0, obs);
  learner.StartEpisode(obs, false, rng);
  for (int t = 0; t < 100000; ++t) {
    const double r = chain.Step(learner.current().action(learner.executed()));
    chain.Observe(0, obs);
    learner.AfterStep(r, &obs, rng);
  }
  EXPECT_NEAR(learner.rho(), 0.5, 0.01);
  EXPECT_GT(QOf(learner, 0, 1), QOf(learner, 0, 0));
  EXPECT_GT(QOf(learner, 1, 1), QOf(learner, 1, 0));
}

TEST(ToyMdpTest, RLearningKeepsRhoAtEpisodeEnds) {
  // the end of an episode bootstraps 0, which says nothing about the reward rate: rho
  // must not move on that transition (it would be dragged towards -Q)
  LearnerParams p;
  p.epsilon = 0.0;
  RLearning learner(8, p);
  learner.set_rho(0.25);
  std::vector<double> w(8, 0.0);
  w[1] = w[3] = w[5] = 100.0;
  learner.q().SetWeights(0.0, w);
  Chain chain(4);
  Student student(learner, 0);
  Rng rng(1);
  RunEpisode(chain, student, /*test=*/false, 0, rng);
  // step 1: delta = 0 - rho0 + 100 - 100, so rho1 = rho0 (1 - beta) and the bias moves by
  // -alpha rho0; step 2 sees the next state's Q lowered by that bias shift:
  // rho2 = rho1 + beta (-rho1 - alpha rho0); the terminal step 3 leaves rho alone
  const double alpha = 0.001, beta = 0.0001, rho0 = 0.25;
  const double rho1 = rho0 * (1 - beta);
  const double after_two = rho1 + beta * (-rho1 - alpha * rho0);
  EXPECT_NEAR(learner.rho(), after_two, 1e-12);
}

TEST(ToyMdpTest, SarsaBootstrapsOnTheExecutedAction) {
  // one decision, then an overridden second decision: the first transition's update must
  // use Q of the executed (overridden) action, not of the learner's own choice
  LearnerParams p;
  p.alpha = 0.5;
  p.epsilon = 0.0;
  p.gamma = 1.0;
  p.lambda = 0.0;
  Sarsa learner(8, p);
  Chain chain(4);
  chain.Reset(0);
  Rng rng(0);
  // pre-set the value of (state 0, stay) so that bootstrapping on it is visible
  std::vector<double> w(8, 0.0);
  w[0] = 4.0;  // (state 0, stay)
  learner.q().SetWeights(0.0, w);
  Observation obs;
  chain.Observe(0, obs);
  learner.StartEpisode(obs, false, rng);
  ASSERT_EQ(learner.chosen(), 0);  // greedy: stay (Q 4 > 0)
  learner.Override(1);             // advice: move right
  const double r1 = chain.Step(1);
  chain.Observe(0, obs);
  learner.AfterStep(r1, &obs, rng);  // now in state 1, chooses by its own Q (0 vs 0 -> stay)
  learner.Override(1);               // advice again
  const double r2 = chain.Step(1);
  chain.Observe(0, obs);
  learner.AfterStep(r2, &obs, rng);  // completes transition 1 with Q(s1, right) = 0
  // transition 1: delta = 0 + 1 * Q(s1, right) - Q(s0, right) = 0 - 0: w[1] unchanged
  EXPECT_DOUBLE_EQ(learner.q().weights()[1], 0.0);
  // had it bootstrapped on its own choice in s1 (stay, also 0) nothing would differ, so set
  // up a second check where the two differ
  Sarsa other(8, p);
  std::vector<double> w2(8, 0.0);
  w2[2] = 2.0;  // (state 1, stay) is worth 2, (state 1, right) 0
  other.q().SetWeights(0.0, w2);
  chain.Reset(0);
  chain.Observe(0, obs);
  other.StartEpisode(obs, false, rng);
  other.Override(1);
  chain.Step(1);
  chain.Observe(0, obs);
  other.AfterStep(0.0, &obs, rng);
  ASSERT_EQ(other.chosen(), 0);  // its own choice in s1 would be "stay" (Q 2)
  other.Override(1);             // but advice makes it move right (Q 0)
  chain.Step(1);
  chain.Observe(0, obs);
  other.AfterStep(0.0, &obs, rng);
  // delta = 0 + Q(s1, right) - Q(s0, right) = 0: weight of (s0, right) stays 0;
  // bootstrapping on "stay" would have given 0.5 * 2 = 1
  EXPECT_DOUBLE_EQ(other.q().weights()[1], 0.0);
}

TEST(ToyMdpTest, QLambdaCutsTracesAfterAdvice) {
  LearnerParams p;
  p.alpha = 0.5;
  p.epsilon = 0.0;
  p.gamma = 1.0;
  p.lambda = 1.0;
  QLambda learner(8, p);
  Chain chain(4);
  Rng rng(0);
  Observation obs;
  chain.Reset(0);
  chain.Observe(0, obs);
  learner.StartEpisode(obs, false, rng);
  // greedy step (stay, index 0 on ties), then an advised non-greedy step (right)
  chain.Step(0);
  chain.Observe(0, obs);
  learner.AfterStep(0.0, &obs, rng);
  learner.Override(1);
  chain.Step(1);
  chain.Observe(0, obs);
  learner.AfterStep(0.0, &obs, rng);
  // the advised step cut the traces: only (s0, right) and the bias carry a trace now
  learner.q().Update(1.0);
  EXPECT_DOUBLE_EQ(learner.q().weights()[0], 0.0);
  EXPECT_DOUBLE_EQ(learner.q().weights()[1], 1.0);
}

TEST(ToyMdpTest, TestEpisodesNeverChangeWeights) {
  LearnerParams p;
  Sarsa learner(8, p);
  Chain chain(4);
  Student student(learner, 0);
  Rng rng(1);
  std::vector<double> w(8, 0.0);
  w[1] = w[3] = w[5] = 1.0;  // "right" is greedy everywhere, so the episode ends
  learner.q().SetWeights(0.5, w);
  const auto before = learner.q().AllWeights();
  RunEpisode(chain, student, /*test=*/true, 0, rng);
  EXPECT_EQ(learner.q().AllWeights(), before);
}

}  // namespace
}  // namespace ltt
