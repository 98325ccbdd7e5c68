#include "ltt/store/csv_writer.h"

#include <array>
#include <charconv>
#include <cmath>

#include "ltt/core/error.h"

namespace ltt::store_detail {

std::string FormatDouble(double value) {
  // the spellings R and pandas both read back as these values
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

CsvWriter::CsvWriter(const std::string& path) : file_(path, "CSV file") {}

void CsvWriter::Field(std::string_view text) {
  if (row_started_) file_.Write(",");
  row_started_ = true;
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    file_.Write(text);
    return;
  }
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  file_.Write(quoted);
}

void CsvWriter::EndRow() {
  file_.Write("\n");
  row_started_ = false;
}

void CsvWriter::Close() { file_.Commit(); }

}  // namespace ltt::store_detail
