// The new-domain example (docs/extending.md): registers the corridor at run time, checks
// the environment's invariants at every step of random episodes and that learning on it
// allocates nothing, and runs every registered teacher on it through RunTrial, as
// tests/registry/every_teacher_on_every_domain_test.cc does for the built-in domains. Exits
// non-zero on a failure.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "../common/check.h"
#include "../common/train_acting.h"
#include "allocation_counter.h"
#include "corridor_domain.h"
#include "corridor_environment.h"
#include "ltt/core/error.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"

namespace ltt::examples {
namespace {

using Corridor = CorridorEnvironment;

// What every observation of a state must be, under both views.
bool ObservationHolds(Corridor& env, Observation& obs) {
  bool ok = true;
  env.Observe(Corridor::kTableView, obs);
  ok = ok && obs.sparse() && obs.num_actions() == 2 && obs.active_per_row() == 1 &&
       obs.num_features() == 2 * env.length();
  for (int a = 0; ok && a < 2; ++a)
    ok = obs.action(a) == a && obs.active(a)[0] == env.cell() * 2 + a;
  env.Observe(Corridor::kPositionView, obs);
  ok = ok && !obs.sparse() && obs.num_actions() == 2 &&
       obs.num_features() == Corridor::kPositionFeatures;
  const double x = env.cell() / static_cast<double>(env.length() - 1);
  for (int a = 0; ok && a < 2; ++a) {
    const std::span<const double> row = obs.features(a);
    const int own = a * Corridor::kPositionPerAction;
    for (int k = 0; k < Corridor::kPositionFeatures; ++k) {
      const double v = row[static_cast<std::size_t>(k)];
      const double expected = k == own ? x : k == own + 1 ? 1.0 - x : k == own + 2 ? 1.0 : 0.0;
      ok = ok && v == expected;
    }
  }
  return ok;
}

// Random episodes, every invariant checked after every step; replaying an episode's seed
// and actions gives the same rewards.
void CheckInvariants(Checks& checks) {
  Corridor env(7, 0.2);
  Observation obs;
  Rng actions(11);
  bool ok = true, deterministic = true;
  int reached_goal = 0, trapped = 0, timed_out = 0;
  for (int episode = 0; episode < 200 && ok; ++episode) {
    const std::uint64_t seed = DeriveSeed(3, static_cast<std::uint64_t>(episode));
    env.Reset(seed);
    ok = !env.terminal() && env.cell() == env.start_cell() && env.episode_steps() == 0 &&
         env.episode_return() == 0.0;
    std::vector<int> taken;
    std::vector<double> rewards;
    double sum = 0.0;
    while (ok && !env.terminal()) {
      ok = ObservationHolds(env, obs);
      const int before = env.cell();
      const int action = static_cast<int>(actions.Below(2));
      const double r = env.Step(action);
      taken.push_back(action);
      rewards.push_back(r);
      sum += r;
      const bool at_end = env.cell() == 0 || env.cell() == env.length() - 1;
      ok = ok && std::abs(env.cell() - before) == 1 && env.cell() >= 0 &&
           env.cell() < env.length() && env.episode_steps() == static_cast<int>(taken.size()) &&
           env.episode_return() == sum && env.episode_steps() <= env.max_steps() &&
           env.terminal() == (at_end || env.episode_steps() == env.max_steps()) &&
           r == (env.cell() == 0                  ? Corridor::kTrapReward
                 : env.cell() == env.length() - 1 ? Corridor::kGoalReward
                                                  : Corridor::kStepReward);
    }
    if (env.cell() == env.length() - 1)
      ++reached_goal;
    else if (env.cell() == 0)
      ++trapped;
    else
      ++timed_out;
    env.Reset(seed);
    for (std::size_t i = 0; i < taken.size(); ++i)
      deterministic = deterministic && env.Step(taken[i]) == rewards[i];
  }
  std::cout << "random walks: " << reached_goal << " reached the goal, " << trapped
            << " fell in the trap, " << timed_out << " timed out\n";
  checks.Expect(ok, "every invariant held at every step of 200 random episodes");
  checks.Expect(deterministic, "an episode is a function of its seed and its actions");
  checks.Expect(reached_goal > 0 && trapped > 0, "random walks end both ways");
}

// Once an episode has grown the observations to their size, neither the environment nor a
// student learning on it allocates: every step of a run is on the hot path.
void CheckNoAllocation(Checks& checks) {
  const std::shared_ptr<const Domain> domain = MakeDomain("corridor");
  for (const ViewInfo& view : domain->views()) {
    auto env = domain->MakeEnvironment({view.name});
    auto learner = MakeRegisteredLearner("sarsa", view.features, domain->StudentParams("sarsa"),
                                         domain->StudentValueForm(view.name));
    Student student(*learner, 0);
    Rng rng(3);
    RunEpisode(*env, student, false, 1, rng);
    const long before = testing::AllocationCount();
    for (std::uint64_t e = 2; e < 12; ++e) RunEpisode(*env, student, false, e, rng);
    const long allocated = testing::AllocationCount() - before;  // before building any text
    checks.Expect(allocated == 0, "learning on view " + view.name + " allocates nothing once warm");
  }
}

constexpr int kBudget = 40;

// A short taught trial of a Sarsa student on the corridor's table view.
TrialSpec ShortTrial(const std::shared_ptr<const Domain>& domain, const Policy& acting,
                     const std::string& teacher) {
  TrialSpec c;
  c.domain = domain;
  c.student = StudentSpec::Parse("sarsa:table", *domain);
  c.teacher = teacher;
  c.acting = &acting;
  c.budget = kBudget;
  c.protocol.episodes = 20;
  c.protocol.eval_every = 10;
  c.protocol.eval_games = 2;
  return c;
}

void CheckEveryTeacher(Checks& checks) {
  const std::shared_ptr<const Domain> domain = MakeDomain("corridor:length=8");
  // the acting policy on the dense view, so that the teachers reading features run as well
  const Policy acting = TrainActing(*domain, "position", 5, 20);
  for (const TeacherEntry& t : TeacherEntries()) {
    TrialSpec c = ShortTrial(domain, acting, t.name);
    c.intention = IntentionOf(t.needs_intention);
    TeacherFile learned;
    if (t.learned) {
      TeacherTrainingSpec tc;
      tc.domain = domain;
      tc.student = c.student;
      tc.kind = t.name;
      tc.acting = &acting;
      tc.sessions = 2;
      tc.horizon = 5;
      tc.zimmer_span = 5;
      tc.budget = kBudget;
      tc.intention = IntentionOf(t.needs_intention);
      learned = TrainLearnedTeacher(tc, 9);
      c.learned = &learned;
    }
    const TeachingTrialResult r = RunTrial(c, 3);
    std::cout << "  " << t.name << ": advice " << r.advice_used << ", average score "
              << r.average_score << "\n";
    bool ok = r.advice_used >= 0 && r.advice_used <= kBudget && r.episodes.size() == 20 &&
              std::isfinite(r.average_score) && !r.diverged;
    if (t.name == "none") ok = ok && r.advice_used == 0;
    if (t.name == "early") ok = ok && r.advice_used == kBudget;
    checks.Expect(ok, t.name + " ran within its budget");
  }
  // thresholds are in units of the domain's returns; the defaults are Pac-Man's
  const TeachingTrialResult r = RunTrial(ShortTrial(domain, acting, "importance:t=1"), 3);
  std::cout << "  importance:t=1: advice " << r.advice_used << "\n";
  checks.Expect(r.advice_used > 0 && r.advice_used <= kBudget,
                "importance advises at a threshold in the corridor's units");
}

void CheckRegistration(Checks& checks) {
  checks.Expect(DescribeRegistry().find("corridor:") != std::string::npos,
                "`ltt list`'s table shows the domain");
  try {
    MakeDomain("corridor:length=2");
    checks.Expect(false, "corridor:length=2 is refused");
  } catch (const Error& e) {
    checks.Expect(std::string(e.what()).find("length=2") != std::string::npos,
                  "corridor:length=2 is refused");
  }
  // Predictive Advising learns from the acting policy's rows, sparse ones too: it runs on
  // the table view and stays within its budget
  const std::shared_ptr<const Domain> domain = MakeDomain("corridor");
  const Policy sparse_acting = TrainActing(*domain, "table", 5);
  TrialSpec c;
  c.domain = domain;
  c.student = StudentSpec::Parse("sarsa:table", *domain);
  c.teacher = "predictive";
  c.acting = &sparse_acting;
  c.intention = Intention::kKnown;  // predictive compares with the announced move
  c.budget = 40;
  c.protocol.episodes = 3;
  const TeachingTrialResult r = RunTrial(c, 1);
  std::cout << "  predictive on the table view: advice " << r.advice_used << "\n";
  checks.Expect(r.advice_used >= 0 && r.advice_used <= 40,
                "predictive runs on a sparse acting view within its budget");
}

}  // namespace
}  // namespace ltt::examples

int main() {
  using namespace ltt::examples;
  Checks checks;
  try {
    ltt::RegisterDomain(CorridorDomainEntry());
    CheckRegistration(checks);
    CheckInvariants(checks);
    CheckNoAllocation(checks);
    std::cout << "every registered teacher on the corridor:\n";
    CheckEveryTeacher(checks);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return 1;
  }
  return checks.Status();
}
