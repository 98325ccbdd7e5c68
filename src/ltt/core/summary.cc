#include "ltt/core/summary.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ltt {

Summary Summarize(std::span<const double> values) {
  Summary s;
  s.count = static_cast<long>(values.size());
  if (values.empty()) return s;
  // two-pass mean and variance: stable enough for scores in the thousands
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  if (values.size() > 1) s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t mid = sorted.size() / 2;
  s.median = sorted.size() % 2 == 1 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

}  // namespace ltt
