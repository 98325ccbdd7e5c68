// The state strings of the domains without a format of their own: "key=value" fields
// separated by single spaces, in a fixed order (Mountain Car's "x=-0.5 v=0 steps=0"). Parsing
// is strict so that a state read back is the state written: every field, in order, nothing
// else, and numbers within their ranges.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ltt {

class StateText {
 public:
  // Splits `text` into the values of `keys`; throws ltt::Error naming `what` ("mountain-car
  // state"), the field and what was expected when a key is missing, misplaced or extra.
  StateText(std::string_view text, std::span<const char* const> keys, std::string what);

  // Field i as a number in [lo, hi]; throws naming the field, its value and the range.
  double Number(std::size_t i, double lo, double hi) const;
  long Whole(std::size_t i, long lo, long hi) const;

 private:
  [[noreturn]] void Bad(std::size_t i, const std::string& expected) const;

  std::vector<std::string_view> values_;
  std::vector<std::string> keys_;
  std::string what_;
};

// A double as the shortest text that reads back as exactly the same double.
std::string ShortestNumber(double v);

}  // namespace ltt
