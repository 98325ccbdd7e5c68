// ParseTeacherFile on arbitrary text; a parsed file makes a teacher and survives a round trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ltt/core/error.h"
#include "ltt/teach/teacher_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ltt::TeacherFile f = ltt::ParseTeacherFile(text, "fuzz.teacher");
    (void)f.MakeTeacher();
    const ltt::TeacherFile back =
        ltt::ParseTeacherFile(ltt::FormatTeacherFile(f), "round-trip.teacher");
    if (back.weights != f.weights || back.bias != f.bias) std::abort();
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
