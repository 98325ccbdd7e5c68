// Which alternative hypothesis a p-value is for, and the three p-values a test with a
// symmetric statistic gives. Tests report all three so that the direction is chosen by
// the caller when reading the result, not baked in when running the test.
#pragma once

#include <string>
#include <string_view>

namespace ltt {

enum class Alternative {
  kTwoSided,  // the effect is not zero
  kGreater,   // the effect is positive (first sample larger, correlation positive)
  kLess,      // the effect is negative
};

// "two-sided", "greater" or "less" (scipy's spelling); throws ltt::Error otherwise.
Alternative ParseAlternative(std::string_view name);
std::string AlternativeName(Alternative alternative);

struct PValues {
  double two_sided = 1.0;  // P(|T| >= |t|) under the null
  double greater = 1.0;    // P(T >= t): evidence that the effect is positive
  double less = 1.0;       // P(T <= t): evidence that the effect is negative
  double For(Alternative alternative) const;
};

}  // namespace ltt
