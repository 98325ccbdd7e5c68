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
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  const std::string owner = "teacher '" + text + "'";
  spec.entry = &FindTeacherEntry(spec.name, owner);
  spec.values = ParseParams(owner, colon == std::string::npos ? "" : text.substr(colon + 1),
                            spec.entry->params);
  spec.params = spec.values.given();
  return spec;
}

std::unique_ptr<Teacher> MakeTeacher(const TeacherSpec& spec, const TeacherFile* learned) {
  if (!spec.entry) throw Error("teacher '" + spec.text + "': not parsed");
  return spec.entry->make(spec.values, learned);
}

}  // namespace ltt
