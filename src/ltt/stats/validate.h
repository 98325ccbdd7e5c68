// Input checks shared by the stats functions. Each throws ltt::Error with a one-line
// message "<function>: <what was wrong>, expected <what is required>", so a bad call is
// traced to its caller without a debugger. Internal to ltt_stats; not a public interface.
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace ltt::stats_detail {

// A number as text for an error message (up to 10 significant digits).
std::string FormatNumber(double value);

// At least `minimum` values, all finite. `what` names the argument ("sample", "x", ...).
void CheckSample(const char* function, const char* what, std::span<const double> values,
                 std::size_t minimum);

// Two samples paired by index must have the same length.
void CheckSameLength(const char* function, std::size_t a, std::size_t b);

// A probability level such as a confidence level or significance level: strictly in (0, 1).
void CheckOpenUnit(const char* function, const char* what, double value);

}  // namespace ltt::stats_detail
