// What the registry holds of one teacher: its name, a line for help texts, its parameters
// (with defaults and ranges), what it needs from the run, and its factory. Each teacher
// defines its entry in its own source file; src/ltt/registry/registry.def lists them.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ltt/core/param_schema.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/teacher.h"

namespace ltt {

struct TeacherFile;

struct TeacherEntry {
  std::string name;
  std::string summary;
  ParamSchema params;
  // compares with the student's announced move: trials must set intention = known
  bool needs_intention = false;
  // trained by `ltt train-teacher` or a [[teacher]] block; made from a teacher file
  bool learned = false;
  // reads the acting policy's feature values (not only its Q-values), so it cannot run on
  // a domain whose acting view is binary sparse
  bool dense_acting = false;
  // `learned`: the teacher file it is made from (learned teachers only; when null they read
  // their policy=FILE parameter)
  std::function<std::unique_ptr<Teacher>(const ParamValues& params, const TeacherFile* learned)>
      make;

  // Learned teachers' training, so ltt train-teacher, [[teacher]] blocks and the training
  // code ask the entry rather than branch on the kind: the settings it is trained with
  // unless told otherwise, whether a training session spans the student's whole run (its
  // reward is the student's later progress) or ends with the budget, and the untrained
  // teacher (zero weights) a training starts from.
  std::function<LearnedTeacherConfig()> training_defaults;
  bool session_spans_whole_run = false;
  std::function<std::unique_ptr<LearnedTeacher>(const LearnedTeacherConfig&)> make_untrained;
};

}  // namespace ltt
