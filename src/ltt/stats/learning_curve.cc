#include "ltt/stats/learning_curve.h"

#include <string>

#include "ltt/core/error.h"
#include "ltt/stats/validate.h"

namespace ltt {

double CurveAreaSum(std::span<const double> values) {
  stats_detail::CheckSample("CurveAreaSum", "curve", values, 1);
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum;
}

double CurveAreaTrapezoid(std::span<const double> x, std::span<const double> y) {
  stats_detail::CheckSameLength("CurveAreaTrapezoid", x.size(), y.size());
  stats_detail::CheckSample("CurveAreaTrapezoid", "x", x, 2);
  stats_detail::CheckSample("CurveAreaTrapezoid", "y", y, 2);
  double area = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      throw Error("CurveAreaTrapezoid: x[" + std::to_string(i) +
                  "] = " + stats_detail::FormatNumber(x[i]) + " after x[" + std::to_string(i - 1) +
                  "] = " + stats_detail::FormatNumber(x[i - 1]) +
                  ", expected strictly increasing x");
    }
    area += 0.5 * (x[i] - x[i - 1]) * (y[i] + y[i - 1]);
  }
  return area;
}

}  // namespace ltt
