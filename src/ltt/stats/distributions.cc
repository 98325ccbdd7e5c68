#include "ltt/stats/distributions.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <string>

#include "ltt/core/error.h"
#include "ltt/stats/validate.h"

namespace ltt {
namespace {

using stats_detail::FormatNumber;

void CheckDf(const char* function, double df) {
  if (!(df > 0.0) || std::isinf(df)) {
    throw Error(std::string(function) + ": degrees of freedom " + FormatNumber(df) +
                ", expected a finite number > 0");
  }
}

void CheckNotNan(const char* function, double x) {
  if (std::isnan(x)) throw Error(std::string(function) + ": argument is NaN, expected a number");
}

}  // namespace

double StudentTCdf(double t, double df) {
  CheckDf("StudentTCdf", df);
  CheckNotNan("StudentTCdf", t);
  return boost::math::cdf(boost::math::students_t(df), t);
}

double StudentTSurvival(double t, double df) {
  CheckDf("StudentTSurvival", df);
  CheckNotNan("StudentTSurvival", t);
  return boost::math::cdf(boost::math::complement(boost::math::students_t(df), t));
}

double StudentTQuantile(double p, double df) {
  CheckDf("StudentTQuantile", df);
  stats_detail::CheckOpenUnit("StudentTQuantile", "probability", p);
  return boost::math::quantile(boost::math::students_t(df), p);
}

double NormalCdf(double z) {
  CheckNotNan("NormalCdf", z);
  return boost::math::cdf(boost::math::normal(), z);
}

double NormalQuantile(double p) {
  stats_detail::CheckOpenUnit("NormalQuantile", "probability", p);
  return boost::math::quantile(boost::math::normal(), p);
}

PValues StudentTPValues(double t, double df) {
  PValues p;
  p.greater = StudentTSurvival(t, df);
  p.less = StudentTCdf(t, df);
  // the upper tail of |t| doubled, not 2 * min(greater, less), so it is computed from the
  // small tail directly; min keeps rounding from pushing it above 1 at t = 0
  p.two_sided = std::min(1.0, 2.0 * StudentTSurvival(std::fabs(t), df));
  return p;
}

}  // namespace ltt
