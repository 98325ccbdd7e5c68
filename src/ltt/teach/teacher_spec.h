// Teachers by name, with parameters: "NAME[:key=value,...]". The one table of names:
//   none                       no advice
//   early                      Early Advising
//   every[:n=4]                Every-N-Steps
//   importance[:t=200,spacing=0,decay=0,decay_gamma=0.9]   Importance Advising
//   mistake[:t=100,spacing=0,decay=0,decay_gamma=0.9]      Mistake Correcting (needs intention)
//   predictive[:t=200,c=1000]  Predictive Advising (needs intention)
//   qteach-off:policy=FILE | qteach-on:policy=FILE | zimmer:policy=FILE   trained teachers
#pragma once

#include <map>
#include <memory>
#include <string>

#include "ltt/teach/teacher.h"
#include "ltt/teach/teacher_file.h"

namespace ltt {

struct TeacherSpec {
  std::string name;
  std::map<std::string, std::string> params;
  std::string text;  // as written

  bool learned() const { return name == "qteach-off" || name == "qteach-on" || name == "zimmer"; }
  std::string Get(const std::string& key, const std::string& fallback) const;
};

// Throws ltt::Error naming the spec, the bad part and what was expected.
TeacherSpec ParseTeacherSpec(const std::string& text);

// Builds a heuristic teacher, or a frozen learned one from `learned` (required for the
// learned kinds; when null, the spec's policy=FILE is read).
std::unique_ptr<Teacher> MakeTeacher(const TeacherSpec& spec, const TeacherFile* learned = nullptr);

}  // namespace ltt
