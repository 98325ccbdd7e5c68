#include "ltt/core/number.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace ltt {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// Past the digits from `i`; how many there were in `count`.
std::size_t SkipDigits(std::string_view s, std::size_t i, std::size_t& count) {
  const std::size_t start = i;
  while (i < s.size() && IsDigit(s[i])) ++i;
  count = i - start;
  return i;
}

bool FollowsGrammar(std::string_view s) {
  std::size_t i = 0, n = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  i = SkipDigits(s, i, n);
  const std::size_t whole = n;
  std::size_t fraction = 0;
  if (i < s.size() && s[i] == '.') i = SkipDigits(s, i + 1, fraction);
  if (whole == 0 && fraction == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    i = SkipDigits(s, i, n);
    if (n == 0) return false;
  }
  return i == s.size();
}

}  // namespace

std::optional<double> ParseStrictNumber(std::string_view text) {
  if (!FollowsGrammar(text)) return std::nullopt;
  // from_chars takes no leading '+'
  std::string_view digits = text[0] == '+' ? text.substr(1) : text;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || ptr != digits.data() + digits.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::string StrictNumberExpected() { return "a decimal number (such as 5, -0.25 or 1e-4)"; }

std::string StrictNumberProblem(std::string_view text) {
  if (ParseStrictNumber(text)) return "";
  std::string word;
  for (const char c : text.substr(!text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0))
    word.push_back(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
  if (word == "inf" || word == "infinity" || word == "nan") return "is not finite";
  if (FollowsGrammar(text)) return "is out of range (too large or too small for a double)";
  return "is not a number (expected " + StrictNumberExpected() + ")";
}

bool IsStrictInteger(std::string_view text, bool allow_sign) {
  std::size_t i = 0;
  if (allow_sign && !text.empty() && (text[0] == '+' || text[0] == '-')) ++i;
  if (i == text.size()) return false;
  for (; i < text.size(); ++i)
    if (!IsDigit(text[i])) return false;
  return true;
}

}  // namespace ltt
