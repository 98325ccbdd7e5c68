// One number for a learning curve, so that curves of different teachers can be compared.
#pragma once

#include <span>

namespace ltt {

// The plain sum of the curve's points. This is what the reference harness reports as "area
// under the curve": with evaluation points equally spaced it is the area up to that
// spacing, and it keeps our numbers comparable with the reference's. Needs at least one
// finite value; throws ltt::Error otherwise.
double CurveAreaSum(std::span<const double> values);

// The trapezoid rule over points (x[i], y[i]), x strictly increasing: for unequally spaced
// evaluation points. Needs equal lengths, at least 2 finite points; throws ltt::Error
// otherwise.
double CurveAreaTrapezoid(std::span<const double> x, std::span<const double> y);

}  // namespace ltt
