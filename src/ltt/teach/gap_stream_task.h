// The teaching-only task: the off-student teaching objective with no student. At each
// decision a gap is drawn i.i.d. from an empirical distribution (a gap file); the teacher
// advises or not; advising earns the gap and spends one unit of budget; rewards are
// discounted by gamma_T per decision; a session ends when the budget is spent (or after
// `horizon` episodes of `decisions_per_episode` decisions). SolveOptimalTeaching gives this
// task's exact optimum, so a learned teacher's return and finish here say how close its
// representation and learner come to the objective's optimum, before any student is involved.
#pragma once

#include <cstdint>
#include <span>

#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/teaching_defaults.h"

namespace ltt {

struct GapTaskSetup {
  int budget = kDefaultBudget;
  int decisions_per_episode = 376;  // the student's decisions per episode (for f3)
  int horizon = 500;                // episodes: a session never runs longer
  int sessions = 500;               // training sessions
  double epsilon_start = 0.5;       // epsilon_k = epsilon_start * (1 - k / sessions)
  int eval_sessions = 20;           // greedy sessions measured after training
};

struct GapTaskResult {
  double mean_return = 0;            // discounted return of the greedy sessions
  double mean_finish_decisions = 0;  // decisions until the budget was spent (the horizon's
                                     // decisions when it lasted)
  double lasted_share = 0;           // share of greedy sessions whose budget lasted
};

// One session of the task with the teacher as it is (training or greedy, as set).
GapTaskResult RunGapSession(LearnedTeacher& teacher, std::span<const double> gaps,
                            const GapTaskSetup& setup, std::uint64_t seed);

// Trains the teacher for setup.sessions sessions (decaying exploration), then measures it
// greedily on setup.eval_sessions sessions of other seeds.
GapTaskResult TrainOnGapTask(LearnedTeacher& teacher, std::span<const double> gaps,
                             const GapTaskSetup& setup, std::uint64_t seed);

}  // namespace ltt
