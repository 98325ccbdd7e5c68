#include "ltt/stats/multiple_comparisons.h"

#include <algorithm>
#include <string>

#include "ltt/core/error.h"
#include "ltt/stats/validate.h"

namespace ltt {

std::vector<double> BonferroniAdjust(std::span<const double> p_values) {
  std::vector<double> adjusted(p_values.size());
  const auto k = static_cast<double>(p_values.size());
  for (std::size_t i = 0; i < p_values.size(); ++i) {
    const double p = p_values[i];
    if (!(p >= 0.0 && p <= 1.0)) {
      throw Error("BonferroniAdjust: p_values[" + std::to_string(i) + "] is " +
                  stats_detail::FormatNumber(p) + ", expected a p-value in [0, 1]");
    }
    adjusted[i] = std::min(1.0, p * k);
  }
  return adjusted;
}

std::vector<PairwiseComparison> PairwisePairedTTests(std::span<const std::vector<double>> arms,
                                                     double alpha) {
  if (arms.size() < 2) {
    throw Error("PairwisePairedTTests: panel has " + std::to_string(arms.size()) +
                " arms, expected at least 2");
  }
  stats_detail::CheckOpenUnit("PairwisePairedTTests", "alpha", alpha);
  for (std::size_t j = 1; j < arms.size(); ++j) {
    if (arms[j].size() != arms[0].size()) {
      throw Error("PairwisePairedTTests: arm " + std::to_string(j) + " has " +
                  std::to_string(arms[j].size()) + " trials and arm 0 has " +
                  std::to_string(arms[0].size()) + ", expected equal trial counts");
    }
  }
  std::vector<PairwiseComparison> comparisons;
  std::vector<double> p_values;
  for (std::size_t first = 0; first < arms.size(); ++first) {
    for (std::size_t second = first + 1; second < arms.size(); ++second) {
      PairwiseComparison c;
      c.first = first;
      c.second = second;
      try {
        c.test = PairedTTest(arms[first], arms[second]);
      } catch (const Error& e) {
        // without the pair's indices the caller cannot tell which two arms were the problem
        throw Error("PairwisePairedTTests: arms " + std::to_string(first) + " and " +
                    std::to_string(second) + ": " + e.what());
      }
      p_values.push_back(c.test.p.two_sided);
      comparisons.push_back(c);
    }
  }
  const std::vector<double> adjusted = BonferroniAdjust(p_values);
  for (std::size_t i = 0; i < comparisons.size(); ++i) {
    comparisons[i].p_adjusted = adjusted[i];
    comparisons[i].significant = adjusted[i] < alpha;
  }
  return comparisons;
}

}  // namespace ltt
