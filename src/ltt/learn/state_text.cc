#include "ltt/learn/state_text.h"

#include <charconv>
#include <cmath>
#include <optional>

#include "ltt/core/error.h"
#include "ltt/core/number.h"

namespace ltt {

StateText::StateText(std::string_view text, std::span<const char* const> keys, std::string what)
    : keys_(keys.begin(), keys.end()), what_(std::move(what)) {
  std::string expected;
  for (const char* k : keys) expected += (expected.empty() ? "" : " ") + std::string(k) + "=...";
  std::size_t pos = 0;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const std::string prefix = keys_[i] + "=";
    const std::size_t end = pos > text.size() ? pos : std::min(text.find(' ', pos), text.size());
    const std::string_view field = pos > text.size() ? "" : text.substr(pos, end - pos);
    if (field.substr(0, prefix.size()) != prefix)
      throw Error(what_ + " '" + Shorten(text) + "': field " + std::to_string(i + 1) +
                  " should be " + keys_[i] + "=... (expected \"" + expected + "\")");
    values_.push_back(field.substr(prefix.size()));
    pos = end + 1;
  }
  if (pos < text.size() + 1)
    throw Error(what_ + " '" + Shorten(text) + "': unexpected text after " + keys_.back() +
                " (expected \"" + expected + "\")");
}

void StateText::Bad(std::size_t i, const std::string& expected) const {
  throw Error(what_ + " field " + keys_[i] + "='" + Shorten(values_[i]) + "': expected " +
              expected);
}

double StateText::Number(std::size_t i, double lo, double hi) const {
  // the one number grammar (ltt/core/number.h)
  const std::optional<double> parsed = ParseStrictNumber(values_[i]);
  const std::string range = "a number in [" + ShortestNumber(lo) + ", " + ShortestNumber(hi) + "]";
  if (!parsed || *parsed < lo || *parsed > hi) Bad(i, range);
  return *parsed;
}

long StateText::Whole(std::size_t i, long lo, long hi) const {
  const std::string_view v = values_[i];
  long out = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  const std::string range = "a whole number in " + std::to_string(lo) + ".." + std::to_string(hi);
  if (v.empty() || ec != std::errc() || ptr != v.data() + v.size()) Bad(i, range);
  if (out < lo || out > hi) Bad(i, range);
  return out;
}

std::string ShortestNumber(double v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, v);
  return std::string(text, result.ptr);
}

}  // namespace ltt
