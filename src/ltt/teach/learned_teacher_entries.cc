// The registry entries of the learned teachers: each is made, frozen, from a teacher file
// (given by the runner, or read from the spec's policy=FILE) of its own kind.
#include "ltt/core/error.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/teacher_entry.h"
#include "ltt/teach/teacher_file.h"

namespace ltt {
namespace {

TeacherEntry LearnedEntry(TeacherKind kind, std::string summary) {
  TeacherEntry e;
  e.name = TeacherKindName(kind);
  e.summary = std::move(summary);
  e.params = {ParamSpec::Text("policy", "", {}, "the teacher file (made by ltt train-teacher)")};
  e.needs_intention = kind != TeacherKind::kQTeachOff;
  e.learned = true;
  e.training_defaults = [kind] { return DefaultTeachingConfig(kind); };
  e.session_spans_whole_run = kind == TeacherKind::kZimmer;
  e.make_untrained = [](const LearnedTeacherConfig& c) { return MakeLearnedTeacher(c); };
  const std::string name = e.name;
  e.make = [name](const ParamValues& p, const TeacherFile* learned) -> std::unique_ptr<Teacher> {
    TeacherFile from_disk;
    if (!learned) {
      const std::string path = p.Text("policy");
      if (path.empty())
        throw Error("teacher '" + name +
                    "': a learned teacher needs policy=FILE (made by ltt train-teacher)");
      from_disk = ReadTeacherFile(path);
      learned = &from_disk;
    }
    if (TeacherKindName(learned->config.kind) != name)
      throw Error("teacher '" + name + "': the teacher file holds a " +
                  TeacherKindName(learned->config.kind) + " teacher");
    return learned->MakeTeacher();
  };
  return e;
}

}  // namespace

TeacherEntry QTeachingOffEntry() {
  return LearnedEntry(TeacherKind::kQTeachOff,
                      "off-student Q-Teaching: learns when to advise, rewarded by Q gains");
}

TeacherEntry QTeachingOnEntry() {
  return LearnedEntry(TeacherKind::kQTeachOn,
                      "on-student Q-Teaching: as off-student, against the announced move");
}

TeacherEntry ZimmerEntry() {
  return LearnedEntry(
      TeacherKind::kZimmer,
      "Zimmer's teacher: learns when to advise, rewarded by the student's progress");
}

}  // namespace ltt
