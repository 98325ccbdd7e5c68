// Student's paired t-test and Welch's unequal-variance t-test. Both report every p-value
// (two-sided, greater, less) so one run answers either a one- or a two-sided question.
#pragma once

#include <span>

#include "ltt/stats/alternative.h"

namespace ltt {

struct TTest {
  double estimate = 0.0;        // mean(a - b) for the paired test, mean(a) - mean(b) for Welch
  double standard_error = 0.0;  // of the estimate; t = estimate / standard_error
  double t = 0.0;
  double df = 0.0;  // n - 1 for the paired test, Welch-Satterthwaite (non-integer) for Welch
  PValues p;        // p.greater tests "a is larger than b", p.less "a is smaller than b"
  double PValue(Alternative alternative) const { return p.For(alternative); }
};

// a and b paired by index (trial i of arm a with trial i of arm b). Needs equal lengths,
// n >= 2 finite values and differences that are not all equal (zero variance); throws
// ltt::Error otherwise.
TTest PairedTTest(std::span<const double> a, std::span<const double> b);

// Independent samples with possibly different variances and sizes: t = (mean_a - mean_b) /
// sqrt(var_a / n_a + var_b / n_b), df = (var_a/n_a + var_b/n_b)^2 /
// ((var_a/n_a)^2 / (n_a - 1) + (var_b/n_b)^2 / (n_b - 1)). Needs n >= 2 finite values in each
// sample and not both variances zero; throws ltt::Error otherwise.
TTest WelchTTest(std::span<const double> a, std::span<const double> b);

}  // namespace ltt
