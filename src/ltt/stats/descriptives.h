// Descriptive statistics with a t-based confidence interval for the mean: what a results
// table reports for each arm. Builds on ltt::Summarize, which owns mean, SD and median.
#pragma once

#include <span>

#include "ltt/core/summary.h"

namespace ltt {

struct ConfidenceInterval {
  double level = 0.95;  // coverage, in (0, 1)
  double low = 0.0;
  double high = 0.0;
};

struct Descriptives {
  Summary summary;              // count, mean, sample SD (n - 1), median, min, max
  double cv = 0.0;              // summary.cv(): sd / mean, 0 when the mean is 0
  double standard_error = 0.0;  // sd / sqrt(n)
  double t_critical = 0.0;      // t quantile at 1 - (1 - level) / 2 with n - 1 df
  ConfidenceInterval ci;        // mean -+ t_critical * standard_error
};

// Needs at least 2 finite values (a variance) and level in (0, 1); throws ltt::Error
// otherwise. A zero-variance sample is allowed and gives a zero-width interval.
Descriptives Describe(std::span<const double> values, double level = 0.95);

}  // namespace ltt
