#include "ltt/teach/gap_stream_task.h"

#include <algorithm>

#include "ltt/core/error.h"
#include "ltt/core/rng.h"

namespace ltt {

GapTaskResult RunGapSession(LearnedTeacher& teacher, std::span<const double> gaps,
                            const GapTaskSetup& setup, std::uint64_t seed) {
  if (gaps.empty()) throw Error("teaching-only task: no gaps");
  Rng draws(DeriveSeed(seed, 0, 1));    // the gaps
  Rng explore(DeriveSeed(seed, 0, 2));  // the teacher's exploration
  // a two-action state: the acting policy prefers action 0 by the gap
  Observation acting;
  acting.Reset(2, 0);
  acting.set_action(0, 0);
  acting.set_action(1, 1);
  ActingValues values;
  values.num_actions = 2;
  values.best = 0;
  values.worst = 1;
  teacher.BeginSession();
  const double gamma = teacher.config().params.gamma;
  const long limit = static_cast<long>(setup.horizon) * setup.decisions_per_episode;
  int left = setup.budget;
  double discount = 1.0, total = 0.0;
  long t = 0;
  for (; t < limit && left > 0; ++t, discount *= gamma) {
    const double g = gaps[draws.Below(static_cast<std::uint32_t>(gaps.size()))];
    values.q[0] = g;
    values.q[1] = 0.0;
    values.gap = g;
    const AdviceContext context{acting,
                                values,
                                std::nullopt,
                                left,
                                setup.budget,
                                static_cast<int>(t / setup.decisions_per_episode),
                                static_cast<int>(t % setup.decisions_per_episode)};
    if (teacher.ShouldAdvise(context, explore)) {
      total += discount * g;
      --left;
    }
    teacher.AfterStudentStep(0.0, false);
  }
  teacher.EndSession();
  GapTaskResult r;
  r.mean_return = total;
  r.mean_finish_decisions = static_cast<double>(t);
  r.lasted_share = left > 0 ? 1.0 : 0.0;
  return r;
}

GapTaskResult TrainOnGapTask(LearnedTeacher& teacher, std::span<const double> gaps,
                             const GapTaskSetup& setup, std::uint64_t seed) {
  for (int k = 0; k < setup.sessions; ++k) {
    const double epsilon = setup.epsilon_start * (1.0 - static_cast<double>(k) / setup.sessions);
    teacher.SetTraining(true, epsilon);
    RunGapSession(teacher, gaps, setup, DeriveSeed(seed, static_cast<std::uint64_t>(k), 31));
  }
  teacher.SetTraining(false, 0.0);
  GapTaskResult mean;
  for (int k = 0; k < setup.eval_sessions; ++k) {
    const GapTaskResult r =
        RunGapSession(teacher, gaps, setup, DeriveSeed(seed, static_cast<std::uint64_t>(k), 32));
    mean.mean_return += r.mean_return;
    mean.mean_finish_decisions += r.mean_finish_decisions;
    mean.lasted_share += r.lasted_share;
  }
  const double n = std::max(1, setup.eval_sessions);
  mean.mean_return /= n;
  mean.mean_finish_decisions /= n;
  mean.lasted_share /= n;
  return mean;
}

}  // namespace ltt
