// Importance Advising (Torrey & Taylor): advise when the state matters, i.e. when the
// acting policy's gap max_a Q - min_a Q exceeds t (strict). Needs no intention.
// Parameters: t (200 in the paper), optional spacing m and decaying threshold (f, gamma).
#pragma once

#include "ltt/teach/teacher.h"
#include "ltt/teach/threshold_schedule.h"

namespace ltt {

class ImportanceAdvising final : public Teacher {
 public:
  explicit ImportanceAdvising(ThresholdOptions o) : schedule_(o) {}
  std::string name() const override { return "importance"; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    return schedule_.Decide(c.values.gap > schedule_.threshold());
  }

 private:
  ThresholdSchedule schedule_;
};

// Mistake Correcting (Torrey & Taylor): advise when the state matters (gap > t) and the
// student's announced move differs from the teacher's. Needs the intention.
// Parameters: t (100 low-asymptote / 200 high-asymptote in the paper), spacing, decay.
class MistakeCorrecting final : public Teacher {
 public:
  explicit MistakeCorrecting(ThresholdOptions o) : schedule_(o) {}
  std::string name() const override { return "mistake"; }
  bool needs_intention() const override { return true; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    return schedule_.Decide(c.values.gap > schedule_.threshold() && c.intended.has_value() &&
                            *c.intended != c.values.best);
  }

 private:
  ThresholdSchedule schedule_;
};

}  // namespace ltt
