#include "advice_map_study/advice_map_study.h"

#include <algorithm>
#include <memory>
#include <unordered_set>

#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/domains/gridworld/value_iteration.h"
#include "ltt/domains/gridworld/visit_counting_environment.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {
namespace {

void CheckSetup(const AdviceMapSetup& s) {
  if (s.trials < 1)
    throw Error("advice map: trials = " + std::to_string(s.trials) + ": expected >= 1");
  if (s.protocol.episodes < 1)
    throw Error("advice map: episodes = " + std::to_string(s.protocol.episodes) +
                ": expected >= 1");
  if (s.budget < 0)
    throw Error("advice map: budget = " + std::to_string(s.budget) + ": expected >= 0");
}

// Means and spread over the trials of each evaluation point (every trial has the same points
// unless one diverged, which tabular Sarsa cannot; a short curve is cut to the shortest).
std::vector<EvaluationPoint> MeanCurve(const std::vector<std::vector<EvaluationPoint>>& curves) {
  std::vector<EvaluationPoint> mean;
  if (curves.empty()) return mean;
  std::size_t points = curves[0].size();
  for (const auto& c : curves) points = std::min(points, c.size());
  std::vector<double> at(curves.size());
  for (std::size_t p = 0; p < points; ++p) {
    for (std::size_t t = 0; t < curves.size(); ++t) at[t] = curves[t][p].mean_score;
    const Summary s = Summarize(at);
    mean.push_back({curves[0][p].episodes, s.mean, s.sd});
  }
  return mean;
}

}  // namespace

AdviceMapResult RunAdviceMap(const std::string& teacher_spec, const AdviceMapSetup& setup) {
  CheckSetup(setup);
  const TeacherSpec spec = ParseTeacherSpec(teacher_spec);
  GridworldEnvironment env(setup.slip);
  ActingPolicy acting = MakeGridworldActingPolicy(setup.slip, GridworldStudentParams().gamma);
  AdviceMapResult result;
  result.teacher = teacher_spec;
  result.trials = setup.trials;
  std::vector<std::vector<EvaluationPoint>> curves;
  for (int t = 0; t < setup.trials; ++t) {
    // a fresh teacher per trial: thresholds with spacing or decay keep state
    std::unique_ptr<Teacher> inner = MakeTeacher(spec);
    AdviceMapTeacher teacher(*inner, env);
    std::unique_ptr<Learner> student = MakeGridworldStudent(env);
    TeachingSetup teaching;
    teaching.protocol = setup.protocol;
    teaching.budget = setup.budget;
    // the student announces its intended move, so Mistake Correcting can run; the other
    // teachers ignore it
    teaching.intention_known = true;
    const RunSeeds seeds{DeriveSeed(setup.seed, static_cast<std::uint64_t>(t), 31)};
    VisitCountingEnvironment counted(env);
    std::unordered_set<std::uint64_t> training;
    for (int e = 0; e < setup.protocol.episodes; ++e) training.insert(seeds.TrainingEpisode(e));
    counted.CountOnlySeeds(std::move(training));
    const TeachingTrialResult r = RunTeachingTrial(
        counted, *student, GridworldEnvironment::kTableView, &acting, &teacher, teaching, seeds);
    for (std::size_t c = 0; c < result.visits.size(); ++c) result.visits[c] += counted.visits()[c];
    for (std::size_t c = 0; c < result.counts.size(); ++c) result.counts[c] += teacher.counts()[c];
    result.advice_used += r.advice_used;
    result.trial_scores.push_back(r.average_score);
    result.trial_training_scores.push_back(r.mean_training_score);
    result.trial_advice.push_back(r.advice_used);
    result.trial_budget_finish.push_back(r.budget_finish_episode.value_or(0));
    result.damaged_by_episode.resize(std::max(result.damaged_by_episode.size(), r.episodes.size()));
    int damaged = 0;
    for (std::size_t e = 0; e < r.episodes.size(); ++e) {
      const int hit = EndedInDamage(r.episodes[e].score) ? 1 : 0;
      damaged += hit;
      result.damaged_by_episode[e] += hit;
    }
    result.trial_damaged.push_back(damaged);
    curves.push_back(r.curve);
  }
  result.mean_curve = MeanCurve(curves);
  return result;
}

}  // namespace ltt
