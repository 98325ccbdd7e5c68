// Early Advising (Torrey & Taylor's "advise at first"): advise at every decision until the
// budget is spent, so the first B training decisions are all advised (about two episodes
// with B = 1000). The simplest teacher, and the model to copy for a new one:
//
//   1. derive from Teacher and give it a short name();
//   2. say whether it needs the student's intended action (needs_intention());
//   3. decide in ShouldAdvise() from the AdviceContext alone: the acting policy's values,
//      the budget, the episode and step, and, if announced, the student's intention;
//   4. register its name and parameters in teacher_spec.cc, and add a test with scripted
//      contexts on both sides of its rule.
// It never touches the budget: the advised student spends it.
#pragma once

#include "ltt/teach/teacher.h"

namespace ltt {

class EarlyAdvising final : public Teacher {
 public:
  std::string name() const override { return "early"; }
  bool ShouldAdvise(const AdviceContext& /*context*/, Rng& /*rng*/) override { return true; }
};

// No advice at all: the baseline every teacher is compared with.
class NoAdvice final : public Teacher {
 public:
  std::string name() const override { return "none"; }
  bool ShouldAdvise(const AdviceContext& /*context*/, Rng& /*rng*/) override { return false; }
};

}  // namespace ltt
