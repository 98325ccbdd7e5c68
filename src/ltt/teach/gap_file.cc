#include "ltt/teach/gap_file.h"

#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"

namespace ltt {

std::vector<double> ParseGapFile(const std::string& text, const std::string& source) {
  std::vector<double> gaps;
  std::istringstream in(text);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const double g = ParseFiniteNumber(source, line_number, "gap", trimmed);
    if (g < 0) FailAt(source, line_number, "gap '" + trimmed + "' is negative (expected >= 0)");
    gaps.push_back(g);
  }
  if (gaps.empty()) throw Error(source + ": no gaps (expected one number per line)");
  return gaps;
}

std::vector<double> ReadGapFile(const std::string& path) {
  return ParseGapFile(ReadTextFile(path, "gap file", kMaxTrajectoryBytes), path);
}

void WriteGapFile(const std::string& path, std::span<const double> gaps) {
  std::string text = "# ltt gaps: one acting-policy gap per decision\n";
  for (const double g : gaps) text += ExactNumber(g) + "\n";
  WriteTextFileAtomically(path, text, "gap file");
}

}  // namespace ltt
