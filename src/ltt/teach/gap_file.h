// Gap files: one acting-policy gap (max Q - min Q over the legal actions) per line, the
// empirical distribution of what a student visits. `ltt gaps --write FILE` writes one; the
// optimal-teaching oracle and the teaching-only task read it. '#' starts a comment line.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace ltt {

// Every gap of the file, in order; ltt::Error "path:line: ..." for a line that is not one
// finite number >= 0, and "path: no gaps" for a file without any.
std::vector<double> ReadGapFile(const std::string& path);
std::vector<double> ParseGapFile(const std::string& text, const std::string& source);
// Written atomically, each gap with enough digits to read back the same double.
void WriteGapFile(const std::string& path, std::span<const double> gaps);

}  // namespace ltt
