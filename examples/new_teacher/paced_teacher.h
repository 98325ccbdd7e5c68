// A teacher that paces its budget over the student's training run: it spends no faster than
// an even share per episode, and where that pace allows it advises with probability p.
//
// At training episode e of a run planned for E episodes it may advise while
//   budget_left / budget_total  >  (E - e - 1) / E,
// i.e. while more of the budget is left than of the episodes after this one, so by the end
// of episode e at most ceil(B (e + 1) / E) pieces of advice are spent. Early Advising spends
// B at once; this one spreads it, still at random states (it does not look at Q-values).
// A teacher is not told how many episodes the run has, hence the `episodes` parameter.
#pragma once

#include <string>

#include "ltt/teach/teacher.h"
#include "ltt/teach/teacher_entry.h"

namespace ltt::examples {

class PacedTeacher final : public Teacher {
 public:
  PacedTeacher(double p, int episodes) : p_(p), episodes_(episodes) {}
  std::string name() const override { return "paced"; }
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;

  // Whether the pace allows advice at this point of the run (no random draw).
  bool WithinPace(int budget_left, int budget_total, int episode) const;

 private:
  double p_;
  int episodes_;
};

// The registry's entry: name "paced", parameters p and episodes.
TeacherEntry PacedTeacherEntry();

}  // namespace ltt::examples
