#include "ltt/teach/every_n_steps.h"

#include "ltt/teach/teacher_entry.h"

namespace ltt {

TeacherEntry EveryNStepsEntry() {
  TeacherEntry e;
  e.name = "every";
  e.summary = "Every-N-Steps: advise the first decision of an episode and every n-th after it";
  e.params = {ParamSpec::Whole("n", 4, 1, 1e9, "advise every n-th decision of an episode")};
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<EveryNSteps>(p.Whole("n"));
  };
  return e;
}

}  // namespace ltt
