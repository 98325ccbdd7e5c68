#include "ltt/stats/power.h"

#include <boost/math/distributions/non_central_t.hpp>
#include <cmath>
#include <string>

#include "ltt/core/error.h"
#include "ltt/stats/distributions.h"

namespace ltt {
namespace {

void CheckAlpha(const char* function, double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw Error(std::string(function) + ": alpha must be in (0, 1)");
}

}  // namespace

double PairedTPower(double effect, double sd, std::size_t n, double alpha) {
  CheckAlpha("PairedTPower", alpha);
  if (n < 2) throw Error("PairedTPower: needs n >= 2 pairs");
  if (!(sd > 0.0) || !std::isfinite(sd) || !std::isfinite(effect))
    throw Error("PairedTPower: needs a finite effect and a finite sd > 0");
  const double df = static_cast<double>(n) - 1.0;
  const double ncp = effect * std::sqrt(static_cast<double>(n)) / sd;
  const double critical = StudentTQuantile(1.0 - alpha / 2.0, df);
  const boost::math::non_central_t t(df, ncp);
  return boost::math::cdf(boost::math::complement(t, critical)) + boost::math::cdf(t, -critical);
}

double SpearmanPower(double r, std::size_t n, double alpha, bool one_tailed) {
  CheckAlpha("SpearmanPower", alpha);
  if (n < 4) throw Error("SpearmanPower: needs n >= 4 pairs");
  if (!(std::fabs(r) < 1.0)) throw Error("SpearmanPower: needs |r| < 1");
  const double shift = std::fabs(std::atanh(r)) / std::sqrt(1.06 / (static_cast<double>(n) - 3.0));
  const double critical = NormalQuantile(1.0 - (one_tailed ? alpha : alpha / 2.0));
  const double power = NormalCdf(shift - critical);
  return one_tailed ? power : power + NormalCdf(-shift - critical);
}

}  // namespace ltt
