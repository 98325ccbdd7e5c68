// Bonferroni's correction, and the all-pairs comparison of a panel of arms that a results
// table needs: every pair of arms gets a paired t-test, then the family is corrected.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ltt/stats/t_test.h"

namespace ltt {

// p_adjusted[i] = min(1, p[i] * k) for k p-values, each in [0, 1]; throws ltt::Error for a
// p-value outside [0, 1]. An empty family gives an empty result.
std::vector<double> BonferroniAdjust(std::span<const double> p_values);

struct PairwiseComparison {
  std::size_t first = 0;     // index of arm a in the panel
  std::size_t second = 0;    // index of arm b, always > first
  TTest test;                // PairedTTest(arms[first], arms[second])
  double p_adjusted = 1.0;   // Bonferroni-adjusted two-sided p over all m(m-1)/2 pairs
  bool significant = false;  // p_adjusted < alpha
};

// arms[j][i] is the value of arm j on trial i; trials are paired across arms by index, so
// every arm needs the same number of trials. Needs m >= 2 arms and alpha in (0, 1). Pairs
// come in the order (0,1), (0,2), ..., (0,m-1), (1,2), ..., (m-2,m-1). Throws ltt::Error for
// bad input, including a pair whose differences have zero variance (the message names it).
std::vector<PairwiseComparison> PairwisePairedTTests(std::span<const std::vector<double>> arms,
                                                     double alpha = 0.05);

}  // namespace ltt
