#include "ltt/teach/teaching_run.h"

#include <optional>
#include <vector>

#include "ltt/core/summary.h"

namespace ltt {
namespace {

EvaluationPoint Evaluation(Environment& env, Student& plain, const TrainingProtocol& protocol,
                           const RunSeeds& seeds, int point, int episodes_done, Rng& rng) {
  std::vector<double> scores;
  scores.reserve(static_cast<std::size_t>(protocol.eval_games));
  for (int g = 0; g < protocol.eval_games; ++g)
    scores.push_back(
        RunEpisode(env, plain, /*test=*/true, seeds.EvaluationGame(point, g), rng).score);
  const Summary s = Summarize(scores);
  return {episodes_done, s.mean, s.sd};
}

// No advice, for recording the gaps of a student trained alone: consulting it changes
// nothing, so the student's run is the one it has without a teacher.
class NeverAdvise final : public Teacher {
 public:
  std::string name() const override { return "none"; }
  bool ShouldAdvise(const AdviceContext& /*context*/, Rng& /*rng*/) override { return false; }
};

}  // namespace

TeachingTrialResult RunTeachingTrial(Environment& env, Learner& student, int student_view,
                                     ActingPolicy* acting, Teacher* teacher,
                                     const TeachingSetup& setup, const RunSeeds& seeds,
                                     const ProgressFn& progress) {
  TeachingTrialResult result;
  Student plain(student, student_view);  // test episodes: never advised
  Budget budget(setup.budget);
  std::unique_ptr<AdvisedStudent> advised;
  NeverAdvise silent;
  if (!teacher && acting && setup.gaps) teacher = &silent;
  if (teacher && acting) {
    advised = std::make_unique<AdvisedStudent>(student, student_view, *acting, *teacher, budget,
                                               setup.intention_known);
    advised->set_gap_record(setup.gaps);
  }
  Agent& trainee = advised ? static_cast<Agent&>(*advised) : static_cast<Agent&>(plain);
  Rng rng(seeds.Exploration());
  const TrainingProtocol& protocol = setup.protocol;
  const bool curve = protocol.eval_every > 0 && protocol.eval_games > 0;
  int point = 0;
  if (curve) result.curve.push_back(Evaluation(env, plain, protocol, seeds, point++, 0, rng));
  double sum = 0.0;
  for (int e = 0; e < protocol.episodes; ++e) {
    if (advised) advised->set_episode(e);
    const EpisodeResult r = RunEpisode(env, trainee, /*test=*/false, seeds.TrainingEpisode(e), rng);
    result.episodes.push_back({r.score, r.length, advised ? advised->advice_this_episode() : 0});
    sum += r.score;
    if (!student.q().AllFinite()) {
      result.diverged = true;
      result.diverged_episode = e + 1;
      break;
    }
    if (curve && (e + 1) % protocol.eval_every == 0)
      result.curve.push_back(Evaluation(env, plain, protocol, seeds, point++, e + 1, rng));
    if (progress) progress(e + 1);
  }
  result.advice_used = budget.used();
  if (advised && advised->budget_finish_episode())
    result.budget_finish_episode = *advised->budget_finish_episode() + 1;
  if (!result.episodes.empty())
    result.mean_training_score = sum / static_cast<double>(result.episodes.size());
  if (result.curve.size() > 1) {
    double total = 0.0;
    for (std::size_t i = 1; i < result.curve.size(); ++i) total += result.curve[i].mean_score;
    result.average_score = total / static_cast<double>(result.curve.size() - 1);
  } else {
    result.average_score = result.mean_training_score;
  }
  return result;
}

SessionOutcome RunTeachingSession(Environment& env, const StudentFactory& make_student,
                                  int student_view, ActingPolicy& acting, LearnedTeacher& teacher,
                                  const TeacherTrainingSetup& setup, int span,
                                  const RunSeeds& seeds) {
  // Zimmer's teacher is rewarded by what follows the budget: its session is the whole span
  const bool whole_run = teacher.observes_whole_run();
  teacher.BeginSession();
  std::unique_ptr<Learner> student = make_student();
  Budget budget(setup.budget);
  AdvisedStudent advised(*student, student_view, acting, teacher, budget, setup.intention_known);
  Rng rng(seeds.Exploration());
  SessionOutcome out;
  for (int e = 0; e < span; ++e) {
    advised.set_episode(e);
    RunEpisode(env, advised, /*test=*/false, seeds.TrainingEpisode(e), rng);
    out.episodes = e + 1;
    // Q-Teaching sessions end with the budget; Zimmer's span the whole run
    if (budget.exhausted() && !whole_run) break;
  }
  advised.StopTeaching();
  out.finish = advised.budget_finish_episode();
  return out;
}

std::uint64_t GreedySessionSeed(std::uint64_t seed, int k) {
  return DeriveSeed(seed, static_cast<std::uint64_t>(k), 22);
}

TeacherTrainingResult TrainTeacher(Environment& env, const StudentFactory& make_student,
                                   int student_view, ActingPolicy& acting, LearnedTeacher& teacher,
                                   const TeacherTrainingSetup& setup, std::uint64_t seed,
                                   const ProgressFn& progress) {
  TeacherTrainingResult result;
  const int span = teacher.observes_whole_run() ? setup.zimmer_span : setup.horizon;
  // keep_best (Zimmer's protocol): after each learning session a greedy one, and the
  // weights whose greedy session earned the most teaching reward are kept (ties: the later)
  const bool keep_best = teacher.config().keep_best;
  std::vector<double> best_weights;
  double best_bias = 0.0, best_return = 0.0;
  bool have_best = false;
  long total = 0, active = 0;
  for (int k = 0; k < setup.sessions; ++k) {
    // one session: a fresh student, a full budget, decaying exploration of the teacher
    const double epsilon = setup.epsilon_start * (1.0 - static_cast<double>(k) / setup.sessions);
    teacher.SetTraining(true, epsilon);
    const SessionOutcome s =
        RunTeachingSession(env, make_student, student_view, acting, teacher, setup, span,
                           RunSeeds{DeriveSeed(seed, static_cast<std::uint64_t>(k), 21)});
    active += s.finish ? *s.finish + 1 : s.episodes;
    result.session_episodes.push_back(s.episodes);
    result.budget_finish.push_back(s.finish ? *s.finish + 1 : 0);
    total += s.episodes;
    if (keep_best) {
      teacher.SetTraining(false, 0.0);
      RunTeachingSession(env, make_student, student_view, acting, teacher, setup, span,
                         RunSeeds{GreedySessionSeed(seed, k)});
      result.greedy_returns.push_back(teacher.session_return());
      if (!have_best || teacher.session_return() >= best_return) {
        best_return = teacher.session_return();
        best_bias = teacher.bias();
        const auto w = teacher.weights();
        best_weights.assign(w.begin(), w.end());
        have_best = true;
      }
    }
    if (progress) progress(k + 1);
  }
  if (have_best) {
    teacher.SetWeights(best_bias, best_weights);
    result.best_greedy_return = best_return;
  }
  teacher.SetTraining(false, 0.0);
  if (setup.sessions > 0) {
    result.mean_session_episodes = static_cast<double>(total) / setup.sessions;
    result.mean_active_episodes = static_cast<double>(active) / setup.sessions;
    long finished = 0, finish_sum = 0;
    for (int f : result.budget_finish)
      if (f > 0) ++finished, finish_sum += f;
    if (finished > 0)
      result.mean_budget_finish = static_cast<double>(finish_sum) / static_cast<double>(finished);
  }
  return result;
}

}  // namespace ltt
