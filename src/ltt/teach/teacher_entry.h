// What the registry holds of one teacher: its name, a line for help texts, its parameters
// (with defaults and ranges), what it needs from the run, and its factory. Each teacher
// defines its entry in its own source file; src/ltt/registry/registry.def lists them.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ltt/core/param_schema.h"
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
};

}  // namespace ltt
