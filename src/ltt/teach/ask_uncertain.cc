#include "ltt/teach/ask_uncertain.h"

#include <algorithm>

#include "ltt/teach/teacher_entry.h"

namespace ltt {

double ValueGap(std::span<const double> q) {
  if (q.size() < 2) return 0.0;
  const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
  return *hi - *lo;
}

TeacherEntry AskUncertainEntry() {
  TeacherEntry e;
  e.name = "ask-uncertain";
  e.summary = "student-initiated: the student asks when its own Q-gap is below ask";
  e.params = {ParamSpec::Number("ask", 20, 0, 1e12,
                                "the student asks when max Q - min Q of its own values is below "
                                "this (units of the domain's returns)")};
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<AskUncertain>(p.Number("ask"));
  };
  return e;
}

TeacherEntry JointlyInitiatedEntry() {
  TeacherEntry e;
  e.name = "joint";
  e.summary =
      "jointly-initiated: the student asks (Q-gap below ask), the teacher answers "
      "where its gap exceeds t";
  e.params = {ParamSpec::Number("ask", 20, 0, 1e12, "the student's asking threshold on its Q-gap"),
              ParamSpec::Number("t", 200, 0, 1e12,
                                "the teacher answers where the acting policy's gap exceeds t")};
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<JointlyInitiated>(p.Number("ask"), p.Number("t"));
  };
  return e;
}

}  // namespace ltt
