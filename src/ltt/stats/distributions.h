// The few distribution functions the tests need, as thin wrappers over Boost.Math so that
// Boost stays out of the public headers. Arguments are checked here and bad ones throw
// ltt::Error, instead of Boost's std::domain_error.
#pragma once

#include "ltt/stats/alternative.h"

namespace ltt {

// Student's t with df > 0 degrees of freedom (df need not be an integer).
double StudentTCdf(double t, double df);
// P(T > t), computed as Boost's complement so that small upper tails keep their precision.
double StudentTSurvival(double t, double df);
// The p-quantile, p in (0, 1): StudentTQuantile(0.975, 29) = 2.045229642132703.
double StudentTQuantile(double p, double df);

// The standard normal distribution.
double NormalCdf(double z);
double NormalQuantile(double p);

// Two-sided and one-sided p-values of an observed t statistic; t may be +-infinity
// (a perfect correlation), which gives p-values of 0 or 1.
PValues StudentTPValues(double t, double df);

}  // namespace ltt
