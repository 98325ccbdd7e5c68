#include "ltt/stats/descriptives.h"

#include <cmath>

#include "ltt/stats/distributions.h"
#include "ltt/stats/validate.h"

namespace ltt {

Descriptives Describe(std::span<const double> values, double level) {
  stats_detail::CheckSample("Describe", "sample", values, 2);
  stats_detail::CheckOpenUnit("Describe", "confidence level", level);
  Descriptives d;
  d.summary = Summarize(values);
  d.cv = d.summary.cv();
  const auto n = static_cast<double>(values.size());
  d.standard_error = d.summary.sd / std::sqrt(n);
  d.t_critical = StudentTQuantile(1.0 - (1.0 - level) / 2.0, n - 1.0);
  d.ci.level = level;
  d.ci.low = d.summary.mean - d.t_critical * d.standard_error;
  d.ci.high = d.summary.mean + d.t_critical * d.standard_error;
  return d;
}

}  // namespace ltt
