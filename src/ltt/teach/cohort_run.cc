#include "ltt/teach/cohort_run.h"

#include <memory>

#include "ltt/core/error.h"
#include "ltt/core/summary.h"

namespace ltt {
namespace {

// What one member needs while the cohort runs: its agents, its budget, its exploration
// stream and what it has scored so far.
struct MemberRun {
  std::unique_ptr<Student> plain;  // evaluation games: never advised
  std::unique_ptr<AdvisedStudent> advised;
  Agent* trainee = nullptr;
  Rng rng{0};
  double training_sum = 0.0;
  bool running = false;  // inside a training episode
  bool stopped = false;  // diverged: trains no more
  int advice_before = 0;
};

EvaluationPoint Evaluate(const CohortMember& m, MemberRun& run, const TrainingProtocol& protocol,
                         int point, int episodes_done) {
  std::vector<double> scores;
  scores.reserve(static_cast<std::size_t>(protocol.eval_games));
  for (int g = 0; g < protocol.eval_games; ++g)
    scores.push_back(
        RunEpisode(*m.env, *run.plain, /*test=*/true, m.seeds.EvaluationGame(point, g), run.rng)
            .score);
  const Summary s = Summarize(scores);
  return {episodes_done, s.mean, s.sd};
}

// The mean of the evaluation points after training blocks, as a single trial scores it.
void Finish(TeachingTrialResult& r, double training_sum) {
  if (!r.episodes.empty())
    r.mean_training_score = training_sum / static_cast<double>(r.episodes.size());
  if (r.curve.size() > 1) {
    double total = 0.0;
    for (std::size_t i = 1; i < r.curve.size(); ++i) total += r.curve[i].mean_score;
    r.average_score = total / static_cast<double>(r.curve.size() - 1);
  } else {
    r.average_score = r.mean_training_score;
  }
}

}  // namespace

RunSeeds CohortSeeds(std::uint64_t trial_seed, int student) {
  if (student == 0) return RunSeeds{trial_seed};
  return RunSeeds{DeriveSeed(trial_seed, static_cast<std::uint64_t>(student), 71)};
}

CohortResult RunCohort(const std::vector<CohortMember>& members, const TeachingSetup& setup,
                       BudgetSharing sharing) {
  if (members.empty()) throw Error("a cohort needs at least one student");
  if (setup.budget < 0) throw Error("budget " + std::to_string(setup.budget) + ": expected >= 0");
  const std::size_t n = members.size();
  // one budget per student, or one for all: the advised students spend from theirs
  std::vector<Budget> budgets;
  budgets.reserve(sharing == BudgetSharing::kShared ? 1 : n);
  for (std::size_t i = 0; i < (sharing == BudgetSharing::kShared ? 1 : n); ++i)
    budgets.emplace_back(setup.budget);
  std::vector<MemberRun> runs(n);
  CohortResult result;
  result.students.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const CohortMember& m = members[i];
    MemberRun& run = runs[i];
    run.plain = std::make_unique<Student>(*m.learner, m.view);
    if (m.teacher && m.acting) {
      Budget& budget = budgets[sharing == BudgetSharing::kShared ? 0 : i];
      run.advised = std::make_unique<AdvisedStudent>(*m.learner, m.view, *m.acting, *m.teacher,
                                                     budget, setup.intention_known);
      run.trainee = run.advised.get();
    } else {
      run.trainee = run.plain.get();
    }
    run.rng = Rng(m.seeds.Exploration());
  }
  const TrainingProtocol& protocol = setup.protocol;
  const bool curve = protocol.eval_every > 0 && protocol.eval_games > 0;
  int point = 0;
  if (curve)
    for (std::size_t i = 0; i < n; ++i)
      result.students[i].curve.push_back(Evaluate(members[i], runs[i], protocol, point, 0));
  ++point;
  for (int e = 0; e < protocol.episodes; ++e) {
    // every student starts episode e, then they decide in turn until all have ended it
    std::size_t active = 0;
    for (std::size_t i = 0; i < n; ++i) {
      MemberRun& run = runs[i];
      if (run.stopped) continue;
      if (run.advised) run.advised->set_episode(e);
      members[i].env->Reset(members[i].seeds.TrainingEpisode(e));
      run.trainee->StartEpisode(*members[i].env, /*test=*/false, run.rng);
      run.running = true;
      ++active;
    }
    while (active > 0) {
      for (std::size_t i = 0; i < n; ++i) {
        MemberRun& run = runs[i];
        Environment& env = *members[i].env;
        if (!run.running) continue;
        if (env.terminal()) {
          run.trainee->EndEpisode(env, /*test=*/false);
          run.running = false;
          --active;
          continue;
        }
        const int action = run.trainee->Act(env, run.rng);
        const double reward = env.Step(action);
        run.trainee->AfterStep(env, reward, run.rng);
      }
    }
    const bool evaluate = curve && (e + 1) % protocol.eval_every == 0;
    for (std::size_t i = 0; i < n; ++i) {
      MemberRun& run = runs[i];
      if (run.stopped) continue;
      TeachingTrialResult& r = result.students[i];
      const Environment& env = *members[i].env;
      r.episodes.push_back({env.episode_return(), env.episode_steps(),
                            run.advised ? run.advised->advice_this_episode() : 0});
      run.training_sum += env.episode_return();
      if (!members[i].learner->q().AllFinite()) {
        r.diverged = true;
        r.diverged_episode = e + 1;
        run.stopped = true;
        continue;
      }
      if (evaluate) r.curve.push_back(Evaluate(members[i], run, protocol, point, e + 1));
    }
    if (evaluate) ++point;
  }
  for (std::size_t i = 0; i < n; ++i) {
    TeachingTrialResult& r = result.students[i];
    MemberRun& run = runs[i];
    for (const EpisodeStats& s : r.episodes) r.advice_used += s.advice;
    if (run.advised && run.advised->budget_finish_episode())
      r.budget_finish_episode = *run.advised->budget_finish_episode() + 1;
    Finish(r, run.training_sum);
    result.advice_used += r.advice_used;
    if (sharing == BudgetSharing::kShared && r.budget_finish_episode &&
        (!result.shared_finish_episode || *r.budget_finish_episode < *result.shared_finish_episode))
      result.shared_finish_episode = r.budget_finish_episode;
  }
  return result;
}

}  // namespace ltt
