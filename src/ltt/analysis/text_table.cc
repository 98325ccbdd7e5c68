#include "ltt/analysis/text_table.h"

#include <algorithm>
#include <utility>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// Width in characters, not bytes: the report uses a few non-ASCII signs.
std::size_t Width(const std::string& text) {
  std::size_t width = 0;
  for (const char c : text) width += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return width;
}

}  // namespace

TextTable::TextTable(std::vector<std::string> headers, std::size_t left_columns)
    : headers_(std::move(headers)), left_columns_(left_columns) {}

void TextTable::AddRow(std::vector<std::string> cells) {
  if (cells.size() > headers_.size()) {
    throw Error("TextTable: row has " + std::to_string(cells.size()) + " cells, expected at most " +
                std::to_string(headers_.size()));
  }
  cells.resize(headers_.size());
  rows_.push_back(std::move(cells));
}

std::string TextTable::Render() const {
  std::vector<std::size_t> widths;
  for (const std::string& h : headers_) widths.push_back(Width(h));
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], Width(row[c]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string pad(widths[c] - Width(cells[c]), ' ');
      if (c > 0) out += "  ";
      out += c < left_columns_ ? cells[c] + pad : pad + cells[c];
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out + "\n";
  };
  std::string out = line(headers_);
  std::vector<std::string> rule;
  for (const std::size_t w : widths) rule.emplace_back(w, '-');
  out += line(rule);
  for (const auto& row : rows_) out += line(row);
  return out;
}

}  // namespace ltt
