// Writing one CSV file: fields are quoted only when they must be, lines end in \n.
#pragma once

#include <fstream>
#include <string>
#include <string_view>

namespace ltt::store_detail {

// Formats a double so that parsing it gives the same double back, in as few digits as that
// takes (std::to_chars shortest form); NaN and infinities as NaN, Inf and -Inf.
std::string FormatDouble(double value);

class CsvWriter {
 public:
  explicit CsvWriter(std::string path);  // throws ltt::Error if the file cannot be created

  void Field(std::string_view text);
  void Field(double value) { Field(FormatDouble(value)); }
  void EndRow();
  // Flushes and closes; throws ltt::Error naming the file if anything failed to write.
  void Close();

 private:
  std::string path_;
  std::ofstream file_;
  bool row_started_ = false;
};

}  // namespace ltt::store_detail
