// Student-initiated advising ("ask when uncertain"): the student asks for advice when its
// own Q-values barely separate its moves, i.e. when the gap max_a Q_student - min_a Q_student
// is below `ask` (strict); the teacher answers every question while the budget lasts. The
// teacher's own values play no part in when advice is given, only in what it is.
//
// Jointly-initiated advising (Amir, Kamar, Kolobov & Grosz 2016): the student asks as above,
// and the teacher answers only where the state matters to it, where the acting policy's gap
// exceeds `t` (as Importance Advising would). Advice needs both the student's doubt and the
// teacher's judgement, so it is spent more sparingly than by either alone.
//
// A state with one legal move has gap 0: a student on a corridor asks, and a teacher with
// t >= 0 then never answers it (its own gap is 0 too).
#pragma once

#include <span>

#include "ltt/teach/teacher.h"

namespace ltt {

// max - min of the values (0 for fewer than two).
double ValueGap(std::span<const double> q);

class AskUncertain final : public Teacher {
 public:
  explicit AskUncertain(double ask) : ask_(ask) {}
  std::string name() const override { return "ask-uncertain"; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    return ValueGap(c.student_q) < ask_;
  }

 private:
  double ask_;
};

class JointlyInitiated final : public Teacher {
 public:
  JointlyInitiated(double ask, double t) : ask_(ask), t_(t) {}
  std::string name() const override { return "joint"; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    return ValueGap(c.student_q) < ask_ && c.values.gap > t_;
  }

 private:
  double ask_, t_;
};

}  // namespace ltt
