#include "ltt/run/job_runner.h"

#include <chrono>

#include "ltt/core/distribution.h"
#include "ltt/core/error.h"
#include "ltt/learn/learner_param_schema.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "ltt/store/summaries.h"

namespace ltt {
namespace {

const std::string& Artifact(const std::map<std::string, std::string>& artifacts,
                            const std::string& name) {
  const auto it = artifacts.find(name);
  if (it == artifacts.end())
    throw Error("needs " + name + ", which is not available (did its job fail?)");
  return it->second;
}

JobOutput RunActing(const ExperimentConfig& c, const Job& job) {
  const ActingBlock& a = c.acting[static_cast<std::size_t>(job.block)];
  JobOutput out;
  Policy policy;
  const std::shared_ptr<const Domain> domain = c.MakeDomain();
  if (!a.file.empty()) {
    policy = ParsePolicy(a.file_text, a.file, {}, FileDomains());
    CheckPolicyFits(*domain, policy, a.file);  // as when the experiment was loaded
  } else {
    policy.features = a.features;
    policy.domain = domain->name();
  }
  std::unique_ptr<Environment> env_owner = domain->MakeEnvironment({policy.features});
  Environment& env = *env_owner;
  std::unique_ptr<Learner> learner;
  if (!a.file.empty()) {
    learner = LearnerFromPolicy(*domain, policy);
  } else {
    LearnerParams p = domain->StudentParams(a.learner);
    for (const LearnerParamField& f : LearnerParamFields()) p.*f.member = a.params.*f.member;
    learner =
        MakeRegisteredLearner(a.learner, env.ViewSize(0), p, domain->StudentValueForm(a.features));
    Student student(*learner, 0);
    const RunSeeds seeds{job.seed};
    Rng rng(seeds.Exploration());
    TrainingProtocol protocol;
    protocol.episodes = a.episodes;
    protocol.eval_every = 0;
    const TrainingResult r = Train(env, student, protocol, seeds, rng);
    if (!learner->q().AllFinite())
      throw Error("acting policy " + a.name + "#" + std::to_string(job.trial) + " (seed " +
                  std::to_string(job.seed) + "): weights became NaN or infinite");
    for (std::size_t e = 0; e < r.training.size(); ++e)
      out.record.episodes.push_back(
          {static_cast<int>(e) + 1, r.training[e].score, r.training[e].length, 0});
    policy = Policy::FromLearner(*learner, a.features);
    policy.domain = domain->name();
    policy.episodes = a.episodes;
    policy.seed = job.seed;
    policy.command =
        "experiment " + c.name + ", [[acting]] " + a.name + " #" + std::to_string(job.trial);
  }
  std::vector<double> gaps;
  const EvaluationStats s =
      Evaluate(env, *learner, 0, a.eval_games, DeriveSeed(job.seed, 0, 40), &gaps);
  // the importance gaps of the states its own greedy games visit (shares as fractions)
  constexpr double kGapQuantiles[] = {0.5, 0.9};
  constexpr double kGapThresholds[] = {100, 200};
  const Distribution g = Describe(gaps, kGapQuantiles, kGapThresholds);
  if (a.select == "best") {  // what the selection job compares
    policy.eval_games = a.eval_games;
    policy.eval_mean = s.mean;
  }
  ActingSummary summary;
  summary.group = a.name;
  summary.index = job.trial;
  summary.mean = s.mean;
  summary.sd = s.sd;
  summary.cv = s.cv;
  summary.median = s.median;
  summary.td_error_pct = s.mean_abs_td_error_pct;
  summary.mean_length = s.mean_length;
  summary.games = a.eval_games;
  summary.gamma = policy.params.gamma;
  summary.algorithm = policy.algorithm;
  summary.gap_p50 = g.quantiles[0];
  summary.gap_p90 = g.quantiles[1];
  summary.gap_share_100 = g.shares[0];
  summary.gap_share_200 = g.shares[1];
  out.record.summary = summary.ToJson();
  out.artifact_name = ActingArtifact(a.name, job.trial);
  out.artifact_text = FormatPolicy(policy);
  return out;
}

// select = "best": the instance with the highest evaluation mean (the first on ties), as
// recorded in the instances' policy files; its text becomes acting/<name>#best.
JobOutput RunSelect(const ExperimentConfig& c, const Job& job,
                    const std::map<std::string, std::string>& artifacts) {
  const ActingBlock& a = c.acting[static_cast<std::size_t>(job.block)];
  JobOutput out;
  std::vector<double> means;
  int best = 0;
  double best_mean = 0.0;
  for (int i = 0; i < a.count; ++i) {
    const std::string name = ActingArtifact(a.name, i);
    const Policy p = ParsePolicy(Artifact(artifacts, name), name, {}, FileDomains());
    if (p.eval_games != a.eval_games)
      throw Error(name + ": records an evaluation of " + std::to_string(p.eval_games) +
                  " games, expected " + std::to_string(a.eval_games));
    means.push_back(p.eval_mean);
    if (i == 0 || p.eval_mean > best_mean) {
      best = i;
      best_mean = p.eval_mean;
    }
  }
  SelectionSummary summary;
  summary.group = a.name;
  summary.select = a.select;
  summary.chosen = best;
  summary.mean = best_mean;
  summary.games = a.eval_games;
  summary.count = a.count;
  summary.means = means;
  out.record.summary = summary.ToJson();
  out.artifact_name = SelectedActingArtifact(a.name);
  out.artifact_text = Artifact(artifacts, ActingArtifact(a.name, best));
  return out;
}

// The instance a selected policy came from, told by its seed (each instance has its own).
int SelectedInstance(const ExperimentConfig& c, const ActingBlock& a, const Policy& p) {
  if (a.count == 1) return 0;
  for (int i = 0; i < a.count; ++i)
    if (ActingSeed(c, a, i) == p.seed) return i;
  throw Error("acting/" + a.name + "#best: its seed " + std::to_string(p.seed) +
              " is none of the instances'");
}

JobOutput RunTeacher(const ExperimentConfig& c, const Job& job,
                     const std::map<std::string, std::string>& artifacts) {
  const TeacherBlock& t = c.teachers[static_cast<std::size_t>(job.block)];
  const std::string acting_name = ActingInput(c, t.acting, 0);
  const Policy acting =
      ParsePolicy(Artifact(artifacts, acting_name), acting_name, {}, FileDomains());
  TeacherTrainingSpec training = t.training;
  training.domain = c.MakeDomain();  // each job its own
  training.acting = &acting;
  TeacherFile file = TrainSelectedTeacher(training, t.selection, job.seed);
  file.command = "experiment " + c.name + ", [[teacher]] " + t.name;
  JobOutput out;
  TeacherSummary summary;
  summary.name = t.name;
  summary.teacher_kind = t.training.kind;
  summary.intention = IntentionName(t.training.intention);
  summary.sessions = t.training.sessions;
  summary.mean_session_episodes = file.mean_session_episodes;
  summary.mean_budget_finish = file.mean_budget_finish;
  out.record.summary = summary.ToJson();
  out.artifact_name = TeacherArtifact(t.name);
  out.artifact_text = FormatTeacherFile(file);
  return out;
}

JobOutput RunTrial(const ExperimentConfig& c, const Job& job,
                   const std::map<std::string, std::string>& artifacts) {
  const ArmBlock& arm = c.arms[static_cast<std::size_t>(job.block)];
  TrialSpec tc = arm.trial;
  tc.domain = c.MakeDomain();  // each job its own
  Policy acting;
  TeacherFile learned;
  int instance = ActingInstanceOf(c, arm, job.trial);
  if (!arm.acting.empty()) {
    const std::string name = ActingInput(c, arm.acting, instance);
    acting = ParsePolicy(Artifact(artifacts, name), name, {}, FileDomains());
    tc.acting = &acting;
    if (const ActingBlock* a = c.FindActing(arm.acting); a->select == "best")
      instance = SelectedInstance(c, *a, acting);
  }
  if (!arm.learned.empty()) {
    const std::string name = TeacherArtifact(arm.learned);
    learned = ParseTeacherFile(Artifact(artifacts, name), name);
    tc.learned = &learned;
  }
  const TeachingTrialResult r = RunTrial(tc, job.seed);
  JobOutput out;
  TrialRecord& rec = out.record;
  int advice = 0;
  std::size_t next_episode = 0;
  for (const EvaluationPoint& p : r.curve) {
    while (next_episode < r.episodes.size() && static_cast<int>(next_episode) < p.episodes)
      advice += r.episodes[next_episode++].advice;
    rec.curve.push_back({p.episodes, p.mean_score, p.sd_score, advice});
  }
  for (std::size_t e = 0; e < r.episodes.size(); ++e)
    rec.episodes.push_back(
        {static_cast<int>(e) + 1, r.episodes[e].score, r.episodes[e].length, r.episodes[e].advice});
  TrialSummary summary;
  summary.panel = arm.panel;
  summary.student = arm.trial.student.text;
  summary.teacher = arm.trial.teacher;
  summary.average_score = r.average_score;
  summary.mean_training_score = r.mean_training_score;
  summary.advice_used = r.advice_used;
  summary.budget_finish_episode = r.budget_finish_episode;
  summary.acting_instance = instance;
  rec.summary = summary.ToJson();
  if (r.diverged) {
    rec.failed = true;
    rec.error = "trial " + std::to_string(job.trial) + " of arm " + arm.name + " (seed " +
                std::to_string(job.seed) + "): a weight became NaN or infinite in episode " +
                std::to_string(r.diverged_episode);
  }
  return out;
}

}  // namespace

std::vector<std::string> JobInputs(const ExperimentConfig& c, const Job& job) {
  std::vector<std::string> in;
  if (job.kind == JobKind::kSelect) {
    const ActingBlock& a = c.acting[static_cast<std::size_t>(job.block)];
    for (int i = 0; i < a.count; ++i) in.push_back(ActingArtifact(a.name, i));
  }
  if (job.kind == JobKind::kTeacher)
    in.push_back(ActingInput(c, c.teachers[static_cast<std::size_t>(job.block)].acting, 0));
  if (job.kind == JobKind::kTrial) {
    const ArmBlock& arm = c.arms[static_cast<std::size_t>(job.block)];
    if (!arm.acting.empty())
      in.push_back(ActingInput(c, arm.acting, ActingInstanceOf(c, arm, job.trial)));
    if (!arm.learned.empty()) in.push_back(TeacherArtifact(arm.learned));
  }
  return in;
}

JobOutput RunJob(const ExperimentConfig& c, const Job& job,
                 const std::map<std::string, std::string>& artifacts) {
  const auto start = std::chrono::steady_clock::now();
  JobOutput out;
  try {
    switch (job.kind) {
      case JobKind::kActing:
        out = RunActing(c, job);
        break;
      case JobKind::kSelect:
        out = RunSelect(c, job, artifacts);
        break;
      case JobKind::kTeacher:
        out = RunTeacher(c, job, artifacts);
        break;
      case JobKind::kTrial:
        out = RunTrial(c, job, artifacts);
        break;
    }
  } catch (const std::exception& e) {
    out = JobOutput{};
    out.record.failed = true;
    out.record.error = e.what();
    out.record.summary = KindOnlySummary(job.kind == JobKind::kTrial    ? TrialSummary::kKind
                                         : job.kind == JobKind::kActing ? ActingSummary::kKind
                                         : job.kind == JobKind::kSelect ? SelectionSummary::kKind
                                                                        : TeacherSummary::kKind);
  }
  out.record.arm = job.arm;
  out.record.trial = job.trial;
  out.record.seed = job.seed;
  out.record.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace ltt
