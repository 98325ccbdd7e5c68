// The new-student example (docs/extending.md): registers Expected Sarsa at run time, checks
// that it learns the executed (advised) action towards the expected target, trains it alone
// on the gridworld and checks that it improves, and has it taught on Pac-Man through
// RunTrial. Exits non-zero on a failure.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "../common/check.h"
#include "../common/train_acting.h"
#include "allocation_counter.h"
#include "expected_sarsa.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"

namespace ltt::examples {
namespace {

// Two actions, a one-hot row each (feature i for action i), no bias: the weights are the
// Q-values, so what a step learned can be read off them.
void CheckLearnsTheExecutedAction(Checks& checks) {
  Observation obs;
  obs.ResetSparse(2, 2, 1);
  for (int a = 0; a < 2; ++a) {
    obs.set_action(a, a);
    obs.mutable_active(a)[0] = a;
  }
  LearnerParams params;
  params.alpha = 0.5;
  params.epsilon = 0.0;  // chooses action 0 (the first maximum)
  auto learner = MakeRegisteredLearner("expected-sarsa", 2, params, ValueForm{false, 0.0});
  Rng rng(1);
  learner->StartEpisode(obs, false, rng);
  learner->Override(1);  // advice: action 1 is executed instead
  learner->AfterStep(1.0, nullptr, rng);
  const auto weights = learner->q().weights();
  const std::vector<double> w(weights.begin(), weights.end());  // a copy, compared below
  checks.Expect(w[0] == 0.0 && w[1] == 0.5, "a step updates the executed (advised) action only");
  learner->StartEpisode(obs, true, rng);
  learner->AfterStep(1.0, nullptr, rng);
  const auto after = learner->q().weights();
  checks.Expect(std::vector<double>(after.begin(), after.end()) == w,
                "test episodes learn nothing");
}

// One step into a state whose values are (2, 4): with epsilon 0.5 the target's expectation
// is 0.5 * 4 + 0.5 * mean(2, 4) = 3.5, whatever action is explored there next.
void CheckTargetIsTheExpectation(Checks& checks) {
  Observation first, next;
  first.ResetSparse(2, 4, 1);
  next.ResetSparse(2, 4, 1);
  for (int a = 0; a < 2; ++a) {
    first.set_action(a, a);
    first.mutable_active(a)[0] = a;
    next.set_action(a, a);
    next.mutable_active(a)[0] = 2 + a;
  }
  LearnerParams params;
  params.alpha = 0.5;
  params.epsilon = 0.5;
  params.gamma = 0.9;
  auto learner = MakeRegisteredLearner("expected-sarsa", 4, params, ValueForm{false, 0.0});
  learner->q().SetWeights(0.0, {0.0, 0.0, 2.0, 4.0});
  Rng rng(2);
  learner->StartEpisode(first, false, rng);
  learner->Override(0);
  learner->AfterStep(1.0, &next, rng);
  const double expected = 0.5 * (1.0 + 0.9 * 3.5);
  checks.Expect(std::abs(learner->q().weights()[0] - expected) < 1e-12,
                "the target is the expectation under the epsilon-greedy policy");
}

double Mean(const std::vector<EpisodeStats>& episodes, std::size_t from, std::size_t count) {
  double sum = 0.0;
  for (std::size_t i = from; i < from + count; ++i) sum += episodes[i].score;
  return sum / static_cast<double>(count);
}

void CheckLearnsTheGridworld(Checks& checks) {
  constexpr int kEpisodes = 300, kBlock = 50;
  TrialSpec c;
  c.domain = MakeDomain("gridworld");
  c.student = StudentSpec::Parse("expected-sarsa:table", *c.domain);
  c.protocol.episodes = kEpisodes;
  c.protocol.eval_every = 0;
  const TeachingTrialResult r = RunTrial(c, 7);
  const double first = Mean(r.episodes, 0, kBlock);
  const double last = Mean(r.episodes, kEpisodes - kBlock, kBlock);
  std::cout << "gridworld, no teacher: mean return of the first " << kBlock << " episodes " << first
            << ", of the last " << kBlock << " " << last << "\n";
  checks.Expect(last > first + 20.0, "the gridworld return improves by more than 20");
}

// A learner's step is on the hot path: once an episode has grown its storage, learning
// allocates nothing.
void CheckNoAllocation(Checks& checks) {
  const std::shared_ptr<const Domain> domain = MakeDomain("gridworld");
  auto env = domain->MakeEnvironment({"table"});
  auto learner = MakeRegisteredLearner("expected-sarsa", env->ViewSize(0),
                                       domain->StudentParams("expected-sarsa"),
                                       domain->StudentValueForm("table"));
  Student student(*learner, 0);
  Rng rng(3);
  RunEpisode(*env, student, false, 1, rng);
  const long before = testing::AllocationCount();
  for (std::uint64_t e = 2; e < 12; ++e) RunEpisode(*env, student, false, e, rng);
  const long allocated = testing::AllocationCount() - before;  // before building any text
  checks.Expect(allocated == 0, "learning allocates nothing once warm");
}

void CheckTaughtOnPacman(Checks& checks) {
  constexpr int kBudget = 50;
  const std::shared_ptr<const Domain> domain = MakeDomain("pacman");
  const Policy acting = TrainActing(*domain, "custom", 5);
  TrialSpec c;
  c.domain = domain;
  c.student = StudentSpec::Parse("expected-sarsa:custom", *domain);
  c.teacher = "early";
  c.acting = &acting;
  c.budget = kBudget;
  c.protocol.episodes = 3;
  c.protocol.eval_every = 3;
  c.protocol.eval_games = 1;
  const TeachingTrialResult r = RunTrial(c, 3);
  std::cout << "pacman, early advising: advice used " << r.advice_used << " of " << kBudget
            << ", average score " << r.average_score << "\n";
  checks.Expect(r.advice_used == kBudget, "early advising spends the whole budget");
  checks.Expect(!r.diverged && std::isfinite(r.average_score), "the weights stay finite");
}

}  // namespace
}  // namespace ltt::examples

int main() {
  using namespace ltt::examples;
  Checks checks;
  try {
    ltt::RegisterLearner(ExpectedSarsaEntry());
    CheckLearnsTheExecutedAction(checks);
    CheckTargetIsTheExpectation(checks);
    CheckLearnsTheGridworld(checks);
    CheckNoAllocation(checks);
    CheckTaughtOnPacman(checks);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return 1;
  }
  return checks.Status();
}
