#include "ltt/teach/importance_advising.h"

#include "ltt/teach/teacher_entry.h"

namespace ltt {
namespace {

ParamSchema ThresholdParams(double default_t) {
  return {ParamSpec::Number("t", default_t, 0, 1e12,
                            "advise when the acting policy's gap max Q - min Q exceeds t"),
          ParamSpec::Whole("spacing", 0, 0, 1e9,
                           "at least this many unadvised decisions between two pieces of advice"),
          ParamSpec::Number("decay", 0, 0, 1e9,
                            "0: a fixed threshold; f > 0: the threshold decays by this factor"),
          ParamSpec::Number("decay_gamma", 0.9, 0, 1, "the decaying threshold's rate")};
}

ThresholdOptions Thresholds(const ParamValues& p) {
  ThresholdOptions o;
  o.threshold = p.Number("t");
  o.spacing = p.Whole("spacing");
  o.decay_factor = p.Number("decay");
  o.decay_gamma = p.Number("decay_gamma");
  return o;
}

}  // namespace

TeacherEntry ImportanceAdvisingEntry() {
  TeacherEntry e;
  e.name = "importance";
  e.summary = "Importance Advising: advise where the acting policy's gap exceeds t";
  e.params = ThresholdParams(200);
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<ImportanceAdvising>(Thresholds(p));
  };
  return e;
}

TeacherEntry MistakeCorrectingEntry() {
  TeacherEntry e;
  e.name = "mistake";
  e.summary = "Mistake Correcting: advise important states where the announced move is wrong";
  e.params = ThresholdParams(100);
  e.needs_intention = true;
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<MistakeCorrecting>(Thresholds(p));
  };
  return e;
}

}  // namespace ltt
