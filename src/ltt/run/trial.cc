#include "ltt/run/trial.h"

#include <algorithm>
#include <optional>

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/teaching_state.h"

namespace ltt {
namespace {

const ViewInfo& ActingView(const Domain& domain, const Policy& policy) {
  return CheckPolicyFits(domain, policy, "acting policy");
}

void CheckView(const Domain& domain, const StudentSpec& student) {
  if (!domain.FindView(student.features))
    throw Error("student '" + student.text + "': " + domain.name() + " has no view '" +
                student.features + "'");
}

}  // namespace

const ViewInfo& CheckPolicyFits(const Domain& domain, const Policy& policy,
                                const std::string& source) {
  if (policy.domain != domain.name())
    throw Error(source + ": a policy for " + policy.domain + " (view " + policy.features +
                "), used on " + domain.name() + ": expected a " + domain.name() + " policy");
  const ViewInfo* v = domain.FindView(policy.features);
  if (!v) {
    std::vector<std::string> views;
    for (const ViewInfo& view : domain.views()) views.push_back(view.name);
    throw Error(source + ": its feature view '" + policy.features + "' is not one of " +
                domain.name() + "'s (" + NameList(views) + ")");
  }
  if (static_cast<int>(policy.weights.size()) != v->features)
    throw Error(source + ": " + std::to_string(policy.weights.size()) + " weights, view " +
                v->name + " of " + domain.name() + " has " + std::to_string(v->features) +
                " features");
  return *v;
}

void CheckTeacherFileFits(const Domain& domain, const TeacherFile& file, const Policy& acting,
                          const std::string& source) {
  if (file.domain != domain.name())
    throw Error(source + ": a teacher trained on " + file.domain + ", used on " + domain.name() +
                ": expected a " + domain.name() + " teacher file");
  // the file's acting size against its own acting view, as the domain sizes it
  if (const ViewInfo* own = domain.FindView(file.acting_features);
      own && file.config.acting_features != own->features)
    throw Error(source + ": acting-size " + std::to_string(file.config.acting_features) +
                " does not match acting-features " + own->name + " (" +
                std::to_string(own->features) + " features)");
  const ViewInfo* v = domain.FindView(acting.features);
  if (file.acting_features != acting.features)
    throw Error(source + ": a teacher trained with an acting policy over view " +
                file.acting_features + " (" + std::to_string(file.config.acting_features) +
                " features), the acting policy has view " + acting.features +
                (v ? " (" + std::to_string(v->features) + " features)" : ""));
  if (v && file.config.acting_features != v->features)
    throw Error(source + ": acting-size " + std::to_string(file.config.acting_features) +
                ", view " + v->name + " of " + domain.name() + " has " +
                std::to_string(v->features) + " features");
}

std::unique_ptr<Learner> LearnerFromPolicy(const Domain& domain, const Policy& policy) {
  const ViewInfo& view = ActingView(domain, policy);
  auto learner =
      MakeRegisteredLearner(policy.algorithm == "unknown" ? "q" : policy.algorithm, view.features,
                            policy.params, domain.StudentValueForm(view.name));
  policy.ApplyTo(*learner);
  return learner;
}

std::vector<std::string> Views(const std::string& student, const Policy* acting) {
  std::vector<std::string> views{student};
  if (acting && acting->features != student) views.push_back(acting->features);
  return views;
}

ActingPolicy MakeActing(const Domain& domain, const Policy& policy, const Environment& env) {
  ActingView(domain, policy);
  LinearQ q(static_cast<int>(policy.weights.size()), domain.StudentValueForm(policy.features));
  q.SetWeights(policy.bias, policy.weights);
  return ActingPolicy(std::move(q), env.ViewIndex(policy.features), policy.params.gamma);
}

std::unique_ptr<Teacher> MakeTrialTeacher(const TrialSpec& c, const Domain& domain,
                                          const Environment& env, const ActingPolicy& acting) {
  const TeacherSpec spec = ParseTeacherSpec(c.teacher);
  // a learned teacher's file is read here, once, and checked against the domain and the
  // acting policy before the trial starts
  std::optional<TeacherFile> from_disk;
  const TeacherFile* learned_file = c.learned;
  std::string learned_source = "teacher '" + c.teacher + "'";
  if (spec.learned() && !learned_file) {
    const std::string path = spec.Get("policy", "");
    if (path.empty())
      throw Error("teacher '" + c.teacher + "': a learned teacher needs policy=FILE");
    from_disk = ReadTeacherFile(path);
    learned_file = &*from_disk;
    learned_source = path;
  }
  if (spec.learned()) CheckTeacherFileFits(domain, *learned_file, *c.acting, learned_source);
  std::unique_ptr<Teacher> teacher = MakeTeacher(spec, learned_file);
  if (auto* learned = dynamic_cast<LearnedTeacher*>(teacher.get())) {
    if (learned->config().acting_state &&
        learned->config().acting_features != env.ViewSize(acting.view()))
      throw Error("teacher '" + c.teacher + "' was trained with " +
                  std::to_string(learned->config().acting_features) +
                  " acting features, the acting policy has " +
                  std::to_string(env.ViewSize(acting.view())));
    learned->set_domain(&domain);
  }
  return teacher;
}

TeachingTrialResult RunTrial(const TrialSpec& c, std::uint64_t seed, const ProgressFn& progress) {
  return RunTrial(c, seed, TrialParts{}, progress);
}

TeachingTrialResult RunTrial(const TrialSpec& c, std::uint64_t seed, const TrialParts& parts,
                             const ProgressFn& progress) {
  c.Validate();
  const std::shared_ptr<const Domain>& domain = c.domain;
  CheckView(*domain, c.student);
  // a ready teacher stands for itself: the spec is parsed only when the teacher is made here
  const TeacherSpec spec = parts.teacher ? TeacherSpec{} : ParseTeacherSpec(c.teacher);
  const std::string teacher_name = parts.teacher ? parts.teacher->name() : c.teacher;
  const bool advising = parts.teacher != nullptr || spec.name != "none";
  const bool needs_intention =
      parts.teacher ? parts.teacher->needs_intention() : spec.needs_intention();
  if (advising && !c.acting) throw Error("teacher '" + teacher_name + "' needs an acting policy");
  if (needs_intention && !IsKnown(c.intention))
    throw Error("teacher '" + teacher_name +
                "' needs the student's intended action: set intention = known");
  const bool gaps = c.gaps != nullptr;
  const Policy* acting_policy = advising || gaps ? c.acting : nullptr;
  if (acting_policy && spec.entry && spec.entry->dense_acting &&
      ActingView(*domain, *acting_policy).sparse)
    throw Error("teacher '" + c.teacher + "' reads the acting policy's feature values, and " +
                domain->name() + "'s view '" + acting_policy->features +
                "' is sparse: use a teacher that reads only Q-values");
  std::unique_ptr<Environment> env =
      domain->MakeEnvironment(Views(c.student.features, acting_policy));
  std::unique_ptr<Learner> made;
  if (!parts.student)
    made = MakeRegisteredLearner(c.student.algorithm, env->ViewSize(0), c.student.params,
                                 c.student.form);
  Learner& learner = parts.student ? *parts.student : *made;
  // a learner whose values come from elsewhere (a Python student's) has no linear weights
  if (learner.q().size() != 0 && learner.q().size() != env->ViewSize(0))
    throw Error("student '" + c.student.text + "': " + std::to_string(learner.q().size()) +
                " weights, view " + c.student.features + " of " + domain->name() + " has " +
                std::to_string(env->ViewSize(0)));
  const RunSeeds seeds{seed};
  const TeachingSetup setup = c.Setup();
  if (!acting_policy)
    return RunTeachingTrial(*env, learner, 0, nullptr, nullptr, setup, seeds, progress);
  ActingPolicy acting = MakeActing(*domain, *acting_policy, *env);
  acting.set_learning(c.update_acting);
  if (!advising)
    return RunTeachingTrial(*env, learner, 0, &acting, nullptr, setup, seeds, progress);
  if (parts.teacher)
    return RunTeachingTrial(*env, learner, 0, &acting, parts.teacher, setup, seeds, progress);
  std::unique_ptr<Teacher> teacher = MakeTrialTeacher(c, *domain, *env, acting);
  return RunTeachingTrial(*env, learner, 0, &acting, teacher.get(), setup, seeds, progress);
}

TeacherFile TrainLearnedTeacher(const TeacherTrainingSpec& c, std::uint64_t seed,
                                const ProgressFn& progress) {
  c.Validate();
  const std::shared_ptr<const Domain>& domain = c.domain;
  CheckView(*domain, c.student);
  const ViewInfo& acting_view = ActingView(*domain, *c.acting);
  std::unique_ptr<Environment> env = domain->MakeEnvironment(Views(c.student.features, c.acting));
  ActingPolicy acting = MakeActing(*domain, *c.acting, *env);
  const TeacherEntry& entry = FindTeacherEntry(c.kind, "teacher");
  if (!entry.learned)
    throw Error("teacher '" + c.kind + "' is not a learned teacher: it has nothing to train");
  LearnedTeacherConfig tc = c.options;
  tc.kind = ParseTeacherKind(c.kind);
  tc.intention_known = IsKnown(c.intention);
  tc.budget = c.budget;
  tc.horizon = entry.session_spans_whole_run ? c.zimmer_span : c.horizon;
  tc.acting_features = env->ViewSize(acting.view());
  // a sparse view's thousands of binary features do not fit a linear teaching state: the
  // teacher then sees the run (budget, episode, advice) and, when asked, the gap. Zimmer's
  // tiled state takes them as its tiles.
  tc.acting_sparse = acting_view.sparse;
  if (acting_view.sparse && !tc.tiled()) tc.acting_state = false;
  const StudentSpec student = c.student;
  const int size = env->ViewSize(0);
  if (tc.gap_scale == kAutoGapScale) {
    // the gap feature's scale: the mean gap over the first episodes of a student learning
    // without advice, so the feature is about 1 whatever the acting policy's Q-scale
    std::vector<double> gaps;
    TeachingSetup probe;
    probe.protocol.episodes = kGapScaleEpisodes;
    probe.protocol.eval_every = 0;
    probe.gaps = &gaps;
    std::unique_ptr<Learner> learner =
        MakeRegisteredLearner(student.algorithm, size, student.params, student.form);
    RunTeachingTrial(*env, *learner, 0, &acting, nullptr, probe, RunSeeds{DeriveSeed(seed, 0, 23)});
    tc.gap_scale = MeanGapScale(gaps);
  }
  if (tc.tiled()) tc.tiling_seed = DeriveSeed(seed, 0, 24);
  const std::unique_ptr<LearnedTeacher> teacher = entry.make_untrained(tc);
  teacher->set_domain(domain.get());
  const TeacherTrainingResult r = TrainTeacher(
      *env,
      [&] { return MakeRegisteredLearner(student.algorithm, size, student.params, student.form); },
      0, acting, *teacher, c.Setup(), seed, progress);
  TeacherFile file = TeacherFile::FromTeacher(*teacher, c.acting->features);
  file.domain = domain->name();
  file.sessions = c.sessions;
  file.seed = seed;
  file.mean_session_episodes = r.mean_session_episodes;
  file.mean_budget_finish = r.mean_budget_finish;
  return file;
}

TeacherFile TrainSelectedTeacher(const TeacherTrainingSpec& c, const TeacherSelection& selection,
                                 std::uint64_t seed, const ProgressFn& progress) {
  if (selection.candidates < 1 || selection.candidates > 1000)
    throw Error("teacher candidates " + std::to_string(selection.candidates) +
                ": expected 1..1000");
  if (selection.candidates == 1) return TrainLearnedTeacher(c, seed, progress);
  if (selection.validation_trials < 1 || selection.validation_trials > 1000)
    throw Error("validation trials " + std::to_string(selection.validation_trials) +
                ": expected 1..1000");
  std::vector<TeacherFile> files;
  files.reserve(static_cast<std::size_t>(selection.candidates));
  std::vector<double> scores;
  for (int k = 0; k < selection.candidates; ++k) {
    // candidate 0 is the teacher a single training with this seed gives
    const std::uint64_t candidate_seed =
        k == 0 ? seed : DeriveSeed(seed, static_cast<std::uint64_t>(k), 61);
    const ProgressFn each =
        progress ? ProgressFn([&, k](int done) { progress(k * c.sessions + done); }) : ProgressFn{};
    files.push_back(TrainLearnedTeacher(c, candidate_seed, each));
    TrialSpec trial;
    trial.domain = c.domain;
    trial.student = c.student;
    trial.teacher = TeacherKindName(files.back().config.kind);
    trial.acting = c.acting;
    trial.learned = &files.back();
    trial.budget = c.budget;
    trial.intention = c.intention;
    trial.protocol = selection.protocol;
    trial.protocol.eval_every = 0;
    double total = 0.0;
    for (int t = 0; t < selection.validation_trials; ++t) {
      const int stream = k * 1000 + t;
      total += RunTrial(trial, DeriveSeed(seed, static_cast<std::uint64_t>(stream), 62))
                   .mean_training_score;
    }
    scores.push_back(total / selection.validation_trials);
  }
  const auto best = std::max_element(scores.begin(), scores.end()) - scores.begin();
  TeacherFile chosen = files[static_cast<std::size_t>(best)];
  chosen.validation_scores = scores;
  chosen.chosen = static_cast<int>(best);
  return chosen;
}

}  // namespace ltt
