// The power of the report's tests: how likely a test is to find an effect of a given size.
// A claim of "no significant difference" means little when the test could not have found the
// effect the paper reports, so the report marks such claims underpowered instead of held.
#pragma once

#include <cstddef>

namespace ltt {

// Two-sided paired t-test at level alpha on n pairs whose differences have standard deviation
// sd: the probability of p < alpha when the true mean difference is `effect`, from the
// noncentral t distribution (df n - 1, noncentrality effect * sqrt(n) / sd). Needs n >= 2,
// sd > 0 and alpha in (0, 1); throws ltt::Error otherwise.
double PairedTPower(double effect, double sd, std::size_t n, double alpha);

// A Spearman correlation test on n pairs at level alpha (one- or two-tailed) when the true
// correlation is r, by Fisher's z with the rank-correlation variance 1.06 / (n - 3)
// (Fieller, Hartley and Pearson). One-tailed tests look in the direction of r. Needs n >= 4,
// |r| < 1 and alpha in (0, 1); throws ltt::Error otherwise.
double SpearmanPower(double r, std::size_t n, double alpha, bool one_tailed);

}  // namespace ltt
