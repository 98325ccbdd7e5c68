// Teacher specs ("NAME[:k=v,...]", then the heuristic teacher they name) and student specs
// ("ALGORITHM:FEATURES[:k=v,...]") on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/student_spec.h"
#include "ltt/registry/teacher_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ltt::TeacherSpec spec = ltt::ParseTeacherSpec(text);
    // learned teachers read policy=FILE from disk: the teacher-file fuzzer covers those
    if (!spec.learned()) (void)ltt::MakeTeacher(spec);
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  try {
    static const std::shared_ptr<const ltt::Domain> pacman = ltt::MakeDomain("pacman");
    (void)ltt::StudentSpec::Parse(text, *pacman);
  } catch (const ltt::Error&) {
  }
  return 0;
}
