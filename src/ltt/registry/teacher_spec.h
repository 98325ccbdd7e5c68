// Teachers by name, with parameters: "NAME[:key=value,...]", e.g. "importance:t=200" or
// "qteach-off:policy=FILE". The names, parameters and defaults are the registry's
// (registry.def; `ltt list` prints them).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "ltt/core/param_schema.h"
#include "ltt/teach/teacher.h"
#include "ltt/teach/teacher_entry.h"
#include "ltt/teach/teacher_file.h"

namespace ltt {

struct TeacherSpec {
  std::string name;
  std::map<std::string, std::string> params;
  std::string text;  // as written
  const TeacherEntry* entry = nullptr;
  ParamValues values;

  bool learned() const { return entry && entry->learned; }
  bool needs_intention() const { return entry && entry->needs_intention; }
  std::string Get(const std::string& key, const std::string& fallback) const;
};

// Throws ltt::Error naming the spec, the bad part and what was expected.
TeacherSpec ParseTeacherSpec(const std::string& text);

// Builds a heuristic teacher, or a frozen learned one from `learned` (for the learned
// kinds; when null, the spec's policy=FILE is read).
std::unique_ptr<Teacher> MakeTeacher(const TeacherSpec& spec, const TeacherFile* learned = nullptr);

}  // namespace ltt
