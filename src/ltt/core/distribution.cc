#include "ltt/core/distribution.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/check.h"

namespace ltt {

double SortedQuantile(std::span<const double> sorted, double p) {
  LTT_CHECK(p >= 0.0 && p <= 1.0);
  if (sorted.empty()) return 0.0;
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Distribution Describe(std::vector<double>& values, std::span<const double> probabilities,
                      std::span<const double> thresholds) {
  Distribution d;
  d.quantiles.assign(probabilities.size(), 0.0);
  d.shares.assign(thresholds.size(), 0.0);
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.count = static_cast<long>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / static_cast<double>(values.size());
  d.min = values.front();
  d.max = values.back();
  for (std::size_t i = 0; i < probabilities.size(); ++i)
    d.quantiles[i] = SortedQuantile(values, probabilities[i]);
  for (std::size_t i = 0; i < thresholds.size(); ++i) {
    // values > t start after the last value <= t
    const auto above = values.end() - std::upper_bound(values.begin(), values.end(), thresholds[i]);
    d.shares[i] = static_cast<double>(above) / static_cast<double>(values.size());
  }
  return d;
}

}  // namespace ltt
