#include "ltt/stats/t_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

// Student's sleep data (Cushny and Peebles), R's `sleep`: extra hours of sleep of the same
// ten patients under two drugs. R reports for it
//   t.test(extra ~ group, data = sleep, paired = TRUE): t = -4.0621, df = 9, p = 0.002833
//   t.test(extra ~ group, data = sleep):                t = -1.8608, df = 17.776, p = 0.07939
// The full-precision values below were computed with numpy (t density integrated).
const std::vector<double> kDrug1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kDrug2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

TEST(PairedTTestTest, SleepData) {
  const TTest r = PairedTTest(kDrug1, kDrug2);
  EXPECT_NEAR(r.estimate, -1.58, 1e-12);
  EXPECT_NEAR(r.standard_error, 0.3889587238883952, 1e-12);
  EXPECT_NEAR(r.t, -4.062127683382037, 1e-10);
  EXPECT_DOUBLE_EQ(r.df, 9.0);
  EXPECT_NEAR(r.p.two_sided, 0.0028328901973842724, 1e-12);
  // one-sided: drug 1 gives less sleep than drug 2
  EXPECT_NEAR(r.PValue(Alternative::kLess), 0.0014164450986921362, 1e-12);
  EXPECT_NEAR(r.PValue(Alternative::kGreater), 0.9985835549013079, 1e-12);
}

TEST(PairedTTestTest, SwappingArmsNegatesT) {
  const TTest ab = PairedTTest(kDrug1, kDrug2);
  const TTest ba = PairedTTest(kDrug2, kDrug1);
  EXPECT_DOUBLE_EQ(ba.t, -ab.t);
  EXPECT_DOUBLE_EQ(ba.p.two_sided, ab.p.two_sided);
  EXPECT_DOUBLE_EQ(ba.p.greater, ab.p.less);
}

TEST(PairedTTestTest, BadInputThrows) {
  const std::vector<double> three = {1, 2, 3};
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairedTTest(three, four); },
                              "PairedTTest: samples have 3 and 4 values, expected equal lengths"));
  const std::vector<double> one = {1};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairedTTest(one, one); },
                              "PairedTTest: a has 1 values, expected at least 2"));
  // every difference is 1: no variance, so t would be infinite
  const std::vector<double> shifted = {2, 3, 4};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairedTTest(shifted, three); },
                              "PairedTTest: every difference a[i] - b[i] is 1 (zero variance)"));
}

TEST(WelchTTestTest, SleepDataAsIndependentSamples) {
  const TTest r = WelchTTest(kDrug1, kDrug2);
  EXPECT_NEAR(r.estimate, -1.58, 1e-12);
  EXPECT_NEAR(r.t, -1.8608134674868526, 1e-10);
  EXPECT_NEAR(r.df, 17.776473516178495, 1e-9);
  EXPECT_NEAR(r.p.two_sided, 0.0793941401873583, 1e-10);
  EXPECT_NEAR(r.p.less, 0.03969707009367915, 1e-10);
  EXPECT_NEAR(r.p.greater, 1.0 - 0.03969707009367915, 1e-10);
}

TEST(WelchTTestTest, UnequalSizesWikipediaExample3) {
  // Wikipedia "Welch's t-test", example 3 (sizes 10 and 20): t = -2.22, df = 25.0, p = 0.036
  const std::vector<double> a = {19.8, 20.4, 19.6, 17.8, 18.5, 18.9, 18.3, 18.9, 19.5, 22.0};
  const std::vector<double> b = {28.2, 26.6, 20.1, 23.3, 25.2, 22.1, 17.7, 27.6, 20.6, 13.7,
                                 23.2, 17.5, 20.6, 18.0, 23.9, 21.6, 24.3, 20.4, 23.9, 13.3};
  const TTest r = WelchTTest(a, b);
  EXPECT_NEAR(r.estimate, -2.22, 1e-12);
  EXPECT_NEAR(r.t, -2.225512039969852, 1e-10);
  EXPECT_NEAR(r.df, 24.524634944257343, 1e-9);
  EXPECT_NEAR(r.p.two_sided, 0.03548453083001036, 1e-10);
  EXPECT_NEAR(r.p.less, 0.01774226541500518, 1e-10);
}

TEST(WelchTTestTest, OneConstantSampleIsAllowed) {
  // b has no variance: df reduces to n_a - 1 and se to sd_a / sqrt(n_a)
  const std::vector<double> a = {1, 2, 3, 4};
  const std::vector<double> b = {0, 0, 0};
  const TTest r = WelchTTest(a, b);
  EXPECT_DOUBLE_EQ(r.df, 3.0);
  EXPECT_NEAR(r.t, 2.5 / (std::sqrt(5.0 / 3.0) / 2.0), 1e-12);
}

TEST(WelchTTestTest, BadInputThrows) {
  const std::vector<double> one = {1};
  const std::vector<double> two = {1, 2};
  EXPECT_TRUE(ThrowsErrorWith([&] { WelchTTest(two, one); },
                              "WelchTTest: b has 1 values, expected at least 2"));
  const std::vector<double> fives = {5, 5};
  const std::vector<double> sevens = {7, 7, 7};
  EXPECT_TRUE(
      ThrowsErrorWith([&] { WelchTTest(fives, sevens); },
                      "WelchTTest: both samples have zero variance (a is all 5, b is all 7)"));
}

}  // namespace
}  // namespace ltt
