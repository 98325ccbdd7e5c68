#include "ltt/teach/early_advising.h"

#include "ltt/teach/teacher_entry.h"

namespace ltt {

TeacherEntry NoAdviceEntry() {
  TeacherEntry e;
  e.name = "none";
  e.summary = "no advice: the baseline every teacher is compared with";
  e.make = [](const ParamValues&, const TeacherFile*) { return std::make_unique<NoAdvice>(); };
  return e;
}

TeacherEntry EarlyAdvisingEntry() {
  TeacherEntry e;
  e.name = "early";
  e.summary = "Early Advising: advise at every decision until the budget is spent";
  e.make = [](const ParamValues&, const TeacherFile*) { return std::make_unique<EarlyAdvising>(); };
  return e;
}

}  // namespace ltt
