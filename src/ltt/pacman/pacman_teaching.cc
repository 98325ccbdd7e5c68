#include "ltt/pacman/pacman_teaching.h"

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/pacman/pacman_environment.h"
#include "ltt/teach/teacher_spec.h"

namespace ltt {
namespace {

std::vector<std::string> Views(const std::string& student, const Policy* acting) {
  std::vector<std::string> views{student};
  if (acting && acting->features != student) views.push_back(acting->features);
  return views;
}

ActingPolicy MakeActing(const Policy& policy, const PacmanEnvironment& env) {
  LinearQ q(static_cast<int>(policy.weights.size()));
  q.SetWeights(policy.bias, policy.weights);
  return ActingPolicy(std::move(q), env.ViewIndex(policy.features), policy.params.gamma);
}

}  // namespace

TeachingTrialResult RunPacmanTrial(const PacmanTrialConfig& c, std::uint64_t seed,
                                   const ProgressFn& progress) {
  const TeacherSpec spec = ParseTeacherSpec(c.teacher);
  const bool advising = spec.name != "none";
  if (advising && !c.acting) throw Error("teacher '" + c.teacher + "' needs an acting policy");
  if (c.setup.budget < 0)
    throw Error("budget " + std::to_string(c.setup.budget) + ": expected >= 0");
  // recording the gaps needs the acting policy even when no advice is given
  const bool gaps = c.setup.gaps != nullptr;
  if (gaps && !c.acting) throw Error("recording the gaps needs an acting policy");
  auto game = std::make_shared<const Game>(Maze::A(), c.rules);
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(),
                        Views(c.student.features, advising || gaps ? c.acting : nullptr));
  auto learner = MakeLearner(c.student.algorithm, env.ViewSize(0), c.student.params);
  const RunSeeds seeds{seed};
  if (!advising && !gaps)
    return RunTeachingTrial(env, *learner, 0, nullptr, nullptr, c.setup, seeds, progress);
  ActingPolicy acting = MakeActing(*c.acting, env);
  acting.set_learning(c.update_acting);
  if (!advising)
    return RunTeachingTrial(env, *learner, 0, &acting, nullptr, c.setup, seeds, progress);
  std::unique_ptr<Teacher> teacher = MakeTeacher(spec, c.learned);
  if (auto* learned = dynamic_cast<LearnedTeacher*>(teacher.get())) {
    if (learned->config().acting_features != env.ViewSize(acting.view()))
      throw Error("teacher '" + c.teacher + "' was trained with " +
                  std::to_string(learned->config().acting_features) +
                  " acting features, the acting policy has " +
                  std::to_string(env.ViewSize(acting.view())));
  }
  return RunTeachingTrial(env, *learner, 0, &acting, teacher.get(), c.setup, seeds, progress);
}

TeacherFile TrainPacmanTeacher(const PacmanTeacherTraining& c, std::uint64_t seed,
                               const ProgressFn& progress) {
  if (!c.acting) throw Error("training a teacher needs an acting policy");
  auto game = std::make_shared<const Game>(Maze::A(), c.rules);
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(),
                        Views(c.student.features, c.acting));
  ActingPolicy acting = MakeActing(*c.acting, env);
  LearnedTeacherConfig tc = c.options;
  tc.kind = ParseTeacherKind(c.kind);
  tc.intention_known = c.setup.intention_known;
  tc.budget = c.setup.budget;
  tc.horizon = tc.kind == TeacherKind::kZimmer ? c.setup.zimmer_span : c.setup.horizon;
  tc.acting_features = env.ViewSize(acting.view());
  LearnedTeacher teacher(tc);
  const StudentSpec student = c.student;
  const int size = env.ViewSize(0);
  const TeacherTrainingResult r = TrainTeacher(
      env, [&] { return MakeLearner(student.algorithm, size, student.params); }, 0, acting, teacher,
      c.setup, seed, progress);
  TeacherFile file = TeacherFile::FromTeacher(teacher, c.acting->features);
  file.sessions = c.setup.sessions;
  file.seed = seed;
  file.mean_session_episodes = r.mean_session_episodes;
  file.mean_budget_finish = r.mean_budget_finish;
  return file;
}

}  // namespace ltt
