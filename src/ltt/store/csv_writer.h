// Writing one CSV file: fields are quoted only when they must be, lines end in \n. The file is
// written atomically (ltt::AtomicFile): until Close() the path keeps what it held before.
#pragma once

#include <string>
#include <string_view>

#include "ltt/core/text_file.h"

namespace ltt::store_detail {

// Formats a double so that parsing it gives the same double back, in as few digits as that
// takes (std::to_chars shortest form); NaN and infinities as NaN, Inf and -Inf.
std::string FormatDouble(double value);

class CsvWriter {
 public:
  // Throws ltt::Error if the file cannot be created or `path` is not a regular file or new name.
  explicit CsvWriter(const std::string& path);

  void Field(std::string_view text);
  void Field(double value) { Field(FormatDouble(value)); }
  void EndRow();
  // Writes out and renames into place; throws ltt::Error naming the file if anything failed.
  // Without Close() (an exception) the temporary is removed and the path left as it was.
  void Close();

 private:
  AtomicFile file_;
  bool row_started_ = false;
};

}  // namespace ltt::store_detail
