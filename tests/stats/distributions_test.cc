#include "ltt/stats/distributions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "error_matchers.h"

namespace ltt {
namespace {

// Reference values were computed without Boost: numpy Gauss-Legendre integration of the t
// density (and Python's statistics.NormalDist for the normal), then hard-coded.

TEST(DistributionsTest, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 29), 2.045229642132703, 1e-12);
  EXPECT_NEAR(StudentTQuantile(0.975, 9), 2.2621571627982036, 1e-12);
  // symmetry: the lower quantile is the negated upper one
  EXPECT_NEAR(StudentTQuantile(0.025, 29), -2.045229642132703, 1e-12);
  EXPECT_DOUBLE_EQ(StudentTQuantile(0.5, 3.5), 0.0);
}

TEST(DistributionsTest, StudentTCdfAndSurvival) {
  EXPECT_NEAR(StudentTCdf(2.0, 5), 0.9490302605850709, 1e-13);
  EXPECT_NEAR(StudentTSurvival(2.0, 5), 0.05096973941492915, 1e-13);
  // df = 1 is the Cauchy distribution: F(1) = 1/2 + atan(1)/pi = 3/4
  EXPECT_NEAR(StudentTCdf(1.0, 1), 0.75, 1e-14);
  // the complement keeps a tiny upper tail that 1 - cdf would round to zero
  EXPECT_GT(StudentTSurvival(60.0, 30), 0.0);
  EXPECT_LT(StudentTSurvival(60.0, 30), 1e-30);
}

TEST(DistributionsTest, NormalMatchesPython) {
  EXPECT_NEAR(NormalCdf(1.96), 0.9750021048517796, 1e-14);
  EXPECT_NEAR(NormalQuantile(0.975), 1.9599639845400536, 1e-12);
  EXPECT_DOUBLE_EQ(NormalCdf(0.0), 0.5);
}

TEST(DistributionsTest, PValuesOfAStatistic) {
  // t = 2 with 5 df: upper tail 0.050969..., two-sided twice that
  const PValues p = StudentTPValues(2.0, 5);
  EXPECT_NEAR(p.greater, 0.05096973941492915, 1e-13);
  EXPECT_NEAR(p.less, 0.9490302605850709, 1e-13);
  EXPECT_NEAR(p.two_sided, 2 * 0.05096973941492915, 1e-13);
  EXPECT_DOUBLE_EQ(p.For(Alternative::kGreater), p.greater);
  EXPECT_DOUBLE_EQ(StudentTPValues(0.0, 5).two_sided, 1.0);
  // a perfect correlation gives t = +infinity
  const PValues inf = StudentTPValues(std::numeric_limits<double>::infinity(), 3);
  EXPECT_EQ(inf.two_sided, 0.0);
  EXPECT_EQ(inf.greater, 0.0);
  EXPECT_EQ(inf.less, 1.0);
}

TEST(DistributionsTest, AlternativeNamesRoundTrip) {
  for (Alternative a : {Alternative::kTwoSided, Alternative::kGreater, Alternative::kLess}) {
    EXPECT_EQ(ParseAlternative(AlternativeName(a)), a);
  }
  EXPECT_EQ(ParseAlternative("greater"), Alternative::kGreater);
  EXPECT_TRUE(ThrowsErrorWith([] { ParseAlternative("bigger"); },
                              "ParseAlternative: alternative 'bigger', expected 'two-sided'"));
}

TEST(DistributionsTest, BadArgumentsThrow) {
  EXPECT_TRUE(ThrowsErrorWith([] { StudentTQuantile(1.0, 29); },
                              "StudentTQuantile: probability is 1, expected a value in (0, 1)"));
  EXPECT_TRUE(ThrowsErrorWith([] { StudentTCdf(1.0, 0.0); },
                              "StudentTCdf: degrees of freedom 0, expected a finite number > 0"));
  EXPECT_TRUE(ThrowsErrorWith([] { StudentTSurvival(std::nan(""), 3.0); },
                              "StudentTSurvival: argument is NaN"));
  EXPECT_TRUE(ThrowsErrorWith([] { NormalQuantile(0.0); }, "NormalQuantile: probability is 0"));
}

}  // namespace
}  // namespace ltt
