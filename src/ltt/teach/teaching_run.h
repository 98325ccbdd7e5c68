// Whole teaching runs, for any Environment: one advised student's training under the
// paper's protocol (a trial), and the training of a learned teacher over many sessions.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ltt/learn/training.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/teaching_defaults.h"

namespace ltt {

struct TeachingSetup {
  TrainingProtocol protocol;     // 1000 episodes, evaluation every 10 with 30 games
  int budget = kDefaultBudget;   // B
  bool intention_known = false;  // does the student announce its intended action?
  // When set (and there is an acting policy), the acting policy's gap at every training
  // decision is appended here; a null teacher then becomes one that never advises.
  std::vector<double>* gaps = nullptr;
};

struct EpisodeStats {
  double score = 0;
  int length = 0;
  int advice = 0;
};

struct TeachingTrialResult {
  std::vector<EvaluationPoint> curve;
  std::vector<EpisodeStats> episodes;  // training episodes
  int advice_used = 0;
  std::optional<int> budget_finish_episode;  // 1-based training episode, if the budget ran out
  double average_score = 0;                  // mean of the evaluation points after training blocks
  double mean_training_score = 0;            // mean score of the training episodes
  bool diverged = false;  // a weight became NaN or infinite (checked every episode)
  int diverged_episode = 0;
};

// `teacher` may be null (no advice). The acting policy is consulted only while advice is
// possible.
TeachingTrialResult RunTeachingTrial(Environment& env, Learner& student, int student_view,
                                     ActingPolicy* acting, Teacher* teacher,
                                     const TeachingSetup& setup, const RunSeeds& seeds,
                                     const ProgressFn& progress = {});

struct TeacherTrainingSetup {
  int sessions = kDefaultTrainingSessions;
  int horizon = kDefaultTeachingHorizon;  // H: Q-Teaching sessions end at this student episode
  // Zimmer: a session spans the student's whole training run, also after the budget ran
  // out, because the student's later scores are the teacher's reward
  int zimmer_span = kDefaultZimmerSpan;
  int budget = kDefaultBudget;
  bool intention_known = false;
  double epsilon_start = kDefaultTeachingEpsilonStart;  // epsilon_k = start * (1 - k / sessions)
};

struct TeacherTrainingResult {
  std::vector<int> session_episodes;   // student episodes per session
  std::vector<int> budget_finish;      // 1-based episode the budget ran out, 0 if it lasted
  double mean_session_episodes = 0;    // the paper's "session time" (Zimmer: the span)
  double mean_active_episodes = 0;     // episodes until the teacher's last decision
  double mean_budget_finish = 0;       // over the sessions whose budget ran out (0: none did)
  std::vector<double> greedy_returns;  // keep_best: each greedy session's teaching reward
  double best_greedy_return = 0;       // keep_best: the kept teacher's
};

using StudentFactory = std::function<std::unique_ptr<Learner>()>;

// One session of teacher training, or of its greedy check: a fresh student, a full budget,
// `span` student episodes (Q-Teaching's session ends with the budget, Zimmer's does not).
struct SessionOutcome {
  int episodes = 0;
  std::optional<int> finish;  // 0-based episode the budget ran out in
};
SessionOutcome RunTeachingSession(Environment& env, const StudentFactory& make_student,
                                  int student_view, ActingPolicy& acting, LearnedTeacher& teacher,
                                  const TeacherTrainingSetup& setup, int span,
                                  const RunSeeds& seeds);
// The seed of the greedy session after learning session k (keep_best).
std::uint64_t GreedySessionSeed(std::uint64_t seed, int k);

TeacherTrainingResult TrainTeacher(Environment& env, const StudentFactory& make_student,
                                   int student_view, ActingPolicy& acting, LearnedTeacher& teacher,
                                   const TeacherTrainingSetup& setup, std::uint64_t seed,
                                   const ProgressFn& progress = {});

}  // namespace ltt
