#include "ltt/stats/descriptives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

TEST(DescriptivesTest, ThirtyValuesUseTheTQuantileWith29Df) {
  // 1..30: mean 15.5, variance n(n+1)/12 = 77.5, se = sqrt(77.5 / 30) = 1.6072751268321592;
  // 95 % CI = 15.5 -+ t_{0.975,29} * se with t_{0.975,29} = 2.045229642132703
  std::vector<double> v;
  for (int i = 1; i <= 30; ++i) v.push_back(i);
  const Descriptives d = Describe(v);
  EXPECT_DOUBLE_EQ(d.summary.mean, 15.5);
  EXPECT_DOUBLE_EQ(d.summary.sd, std::sqrt(77.5));
  EXPECT_DOUBLE_EQ(d.cv, std::sqrt(77.5) / 15.5);
  EXPECT_NEAR(d.standard_error, 1.6072751268321592, 1e-14);
  EXPECT_NEAR(d.t_critical, 2.045229642132703, 1e-12);
  const double half = 2.045229642132703 * 1.6072751268321592;
  EXPECT_NEAR(d.ci.low, 15.5 - half, 1e-11);
  EXPECT_NEAR(d.ci.high, 15.5 + half, 1e-11);
  EXPECT_DOUBLE_EQ(d.ci.level, 0.95);
}

TEST(DescriptivesTest, OtherLevelsAndTwoValues) {
  // {1, 3}: mean 2, sd sqrt(2), se 1; the 50 % t quantile with 1 df is tan(pi/4) = 1, so the
  // 50 % interval is [1, 3]
  const std::vector<double> v = {1, 3};
  const Descriptives d = Describe(v, 0.5);
  EXPECT_DOUBLE_EQ(d.standard_error, 1.0);
  EXPECT_NEAR(d.t_critical, 1.0, 1e-14);
  EXPECT_NEAR(d.ci.low, 1.0, 1e-14);
  EXPECT_NEAR(d.ci.high, 3.0, 1e-14);
  // a wider level gives a wider interval around the same mean
  const Descriptives wide = Describe(v, 0.99);
  EXPECT_LT(wide.ci.low, d.ci.low);
  EXPECT_GT(wide.ci.high, d.ci.high);
}

TEST(DescriptivesTest, ConstantSampleGivesAZeroWidthInterval) {
  const std::vector<double> v = {4, 4, 4};
  const Descriptives d = Describe(v);
  EXPECT_DOUBLE_EQ(d.ci.low, 4.0);
  EXPECT_DOUBLE_EQ(d.ci.high, 4.0);
}

TEST(DescriptivesTest, BadInputThrows) {
  EXPECT_TRUE(ThrowsErrorWith([] { Describe(std::vector<double>{}); },
                              "Describe: sample has 0 values, expected at least 2"));
  EXPECT_TRUE(ThrowsErrorWith([] { Describe(std::vector<double>{1.0}); },
                              "Describe: sample has 1 values, expected at least 2"));
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        Describe(std::vector<double>{1, 2}, 1.5);
      },
      "Describe: confidence level is 1.5, expected a value in (0, 1)"));
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        Describe(std::vector<double>{1, std::nan("")});
      },
      "Describe: sample[1] is nan, expected a finite number"));
}

}  // namespace
}  // namespace ltt
