#include "ltt/run/job_cost.h"

#include <algorithm>
#include <string>

#include "ltt/registry/registry.h"

namespace ltt {
namespace {

// How long a session that ends with the budget lasts, in student episodes: the learned
// teachers spend theirs within a few (their budget finish, docs/results/budget-sweep.md).
constexpr double kEpisodesToSpendABudget = 5.0;

// A step's cost relative to one of the depth-feature student, from `ltt bench` (processor
// time per step: sarsa-custom against sarsa-depth, teach-custom against sarsa-custom). Other
// domains' views count 1: what matters is their order among themselves.
double FeatureCost(const std::string& features) { return features == "custom" ? 2.4 : 1.0; }

// The features of a student spec "learner:features" (or "learner:features:key=value...").
std::string StudentFeatures(const std::string& student) {
  const auto colon = student.find(':');
  if (colon == std::string::npos) return "";
  const auto end = student.find(':', colon + 1);
  return student.substr(colon + 1, end == std::string::npos ? end : end - colon - 1);
}

// Training episodes and the evaluation games of the protocol's curve.
double ProtocolEpisodes(const ExperimentConfig& c) {
  const double points = c.eval_every > 0 ? c.episodes / c.eval_every + 1 : 0;
  return c.episodes + points * c.eval_games;
}

}  // namespace

double ExpectedCost(const ExperimentConfig& config, const Job& job) {
  const auto b = static_cast<std::size_t>(job.block);
  switch (job.kind) {
    case JobKind::kActing: {
      const ActingBlock& a = config.acting[b];
      const double episodes = (a.file.empty() ? a.episodes : 0) + a.eval_games;
      return episodes * FeatureCost(a.features);
    }
    case JobKind::kSelect:
      return 1.0;  // reads the instances' records
    case JobKind::kTeacher: {
      const TeacherBlock& t = config.teachers[b];
      const TeacherTrainingSpec& s = t.training;
      // A session that spans the student's whole run (Zimmer's) lasts its span. The others
      // (Q-Teaching's) end at the horizon or when the budget is spent, whichever comes first,
      // and the teachers spend it within a few episodes: measured at full size, 14 Q-Teaching
      // trainings took 5-22 s and Zimmer's 325-381 s (docs/performance.md).
      const bool whole_run = FindTeacherEntry(s.kind, "teacher").session_spans_whole_run;
      const double per_session =
          whole_run ? s.zimmer_span : std::min<double>(s.horizon, kEpisodesToSpendABudget);
      // validation students train without evaluation games
      const double validation =
          t.selection.validation_trials * static_cast<double>(config.episodes);
      return t.selection.candidates * (s.sessions * per_session + validation) *
             FeatureCost(StudentFeatures(s.student.text)) * 1.2;
    }
    case JobKind::kTrial: {
      const ArmBlock& arm = config.arms[b];
      const double teaching =
          arm.trial.teacher == "none" ? 1.0 : 1.2;  // teach-custom / sarsa-custom
      return ProtocolEpisodes(config) * FeatureCost(StudentFeatures(arm.trial.student.text)) *
             teaching;
    }
  }
  return 1.0;
}

void CostliestFirst(const ExperimentConfig& config, const std::vector<Job>& plan,
                    std::vector<std::size_t>& jobs) {
  std::vector<double> cost(plan.size(), 0.0);
  for (const std::size_t i : jobs) cost[i] = ExpectedCost(config, plan[i]);
  std::stable_sort(jobs.begin(), jobs.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
}

}  // namespace ltt
