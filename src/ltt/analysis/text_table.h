// A plain-text table with aligned columns, for terminal reports.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ltt {

class TextTable {
 public:
  // The first `left_columns` columns (names) are left-aligned, the rest (numbers) right-aligned
  // so that decimal points line up.
  explicit TextTable(std::vector<std::string> headers, std::size_t left_columns = 1);

  // A row with fewer cells than headers is padded with empty cells; more throws ltt::Error.
  void AddRow(std::vector<std::string> cells);
  bool empty() const { return rows_.empty(); }

  // Header, a rule of dashes, the rows; columns two spaces apart, lines ending in '\n'.
  std::string Render() const;

 private:
  std::vector<std::string> headers_;
  std::size_t left_columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace ltt
