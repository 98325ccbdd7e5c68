#include "ltt/registry/teacher_spec.h"

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"

namespace ltt {

std::string TeacherSpec::Get(const std::string& key, const std::string& fallback) const {
  const auto it = params.find(key);
  return it == params.end() ? fallback : it->second;
}

TeacherSpec ParseTeacherSpec(const std::string& text) {
  TeacherSpec spec;
  spec.text = text;
  const std::string owner = "teacher '" + text + "'";
  const auto [name, given] = SplitNameAndParams(owner, text);
  spec.name = name;
  spec.entry = &FindTeacherEntry(spec.name, owner);
  spec.values = ParseParams(owner, given, spec.entry->params);
  spec.params = spec.values.given();
  return spec;
}

std::unique_ptr<Teacher> MakeTeacher(const TeacherSpec& spec, const TeacherFile* learned) {
  if (!spec.entry) throw Error("teacher '" + spec.text + "': not parsed");
  return spec.entry->make(spec.values, learned);
}

}  // namespace ltt
