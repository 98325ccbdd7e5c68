#include "ltt/stats/rank_correlation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "ltt/core/error.h"
#include "ltt/stats/distributions.h"
#include "ltt/stats/validate.h"

namespace ltt {

std::vector<double> AverageRanks(std::span<const double> values) {
  stats_detail::CheckSample("AverageRanks", "values", values, 0);
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  std::vector<double> ranks(values.size());
  std::size_t start = 0;
  while (start < order.size()) {
    std::size_t end = start + 1;
    while (end < order.size() && values[order[end]] == values[order[start]]) ++end;
    // positions start..end-1 hold ranks start+1..end; their mean is (start + 1 + end) / 2
    const double rank = 0.5 * static_cast<double>(start + 1 + end);
    for (std::size_t k = start; k < end; ++k) ranks[order[k]] = rank;
    start = end;
  }
  return ranks;
}

RankCorrelation Spearman(std::span<const double> x, std::span<const double> y) {
  stats_detail::CheckSameLength("Spearman", x.size(), y.size());
  stats_detail::CheckSample("Spearman", "x", x, 3);
  stats_detail::CheckSample("Spearman", "y", y, 3);
  const std::vector<double> rx = AverageRanks(x);
  const std::vector<double> ry = AverageRanks(y);
  const auto n = static_cast<double>(x.size());
  // both rank vectors have mean (n + 1) / 2 whatever the ties
  const double mean_rank = 0.5 * (n + 1.0);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean_rank) * (ry[i] - mean_rank);
    sxx += (rx[i] - mean_rank) * (rx[i] - mean_rank);
    syy += (ry[i] - mean_rank) * (ry[i] - mean_rank);
  }
  if (sxx == 0.0 || syy == 0.0) {
    throw Error(std::string("Spearman: every value of ") + (sxx == 0.0 ? "x" : "y") +
                " is tied, expected a sample with at least two distinct values");
  }
  RankCorrelation c;
  c.n = x.size();
  // clamp: rounding can take |r| a hair past 1 for perfectly monotone data
  c.r = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  c.df = n - 2.0;
  const double one_minus_r2 = 1.0 - c.r * c.r;
  c.t = one_minus_r2 > 0.0 ? c.r * std::sqrt(c.df / one_minus_r2)
                           : std::copysign(std::numeric_limits<double>::infinity(), c.r);
  c.p = StudentTPValues(c.t, c.df);
  return c;
}

}  // namespace ltt
