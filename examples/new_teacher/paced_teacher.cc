#include "paced_teacher.h"

#include <cstdint>
#include <memory>

namespace ltt::examples {

bool PacedTeacher::WithinPace(int budget_left, int budget_total, int episode) const {
  if (budget_total <= 0) return false;
  // left / total > after / E, cross-multiplied in 64 bits so no rounding decides it
  const std::int64_t after = episode + 1 >= episodes_ ? 0 : episodes_ - episode - 1;
  return static_cast<std::int64_t>(budget_left) * episodes_ >
         after * static_cast<std::int64_t>(budget_total);
}

bool PacedTeacher::ShouldAdvise(const AdviceContext& context, Rng& rng) {
  if (!WithinPace(context.budget_left, context.budget_total, context.student_episode)) return false;
  // the run's seeded Rng, never a generator of our own: a trial stays a function of its seed
  return rng.Bernoulli(p_);
}

TeacherEntry PacedTeacherEntry() {
  TeacherEntry e;
  e.name = "paced";
  e.summary = "spreads the budget evenly over the run; advises with probability p within pace";
  e.params = {ParamSpec::Number("p", 0.5, 0, 1,
                                "the chance of advising at a decision where the pace allows it"),
              ParamSpec::Whole("episodes", 1000, 1, 1e9,
                               "the training episodes the budget is spread over (the run's)")};
  e.make = [](const ParamValues& params, const TeacherFile* /*learned*/) {
    return std::make_unique<PacedTeacher>(params.Number("p"), params.Whole("episodes"));
  };
  return e;
}

}  // namespace ltt::examples
