#include "ltt/stats/rank_correlation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

TEST(AverageRanksTest, TiesShareTheMeanRank) {
  const std::vector<double> v = {20, 10, 30, 20};
  const std::vector<double> expected = {2.5, 1, 4, 2.5};
  EXPECT_EQ(AverageRanks(v), expected);
  // three-way tie over positions 5..7 -> rank 6
  const std::vector<double> w = {10, 20, 20, 30, 40, 40, 40, 50};
  const std::vector<double> expected_w = {1, 2.5, 2.5, 4, 6, 6, 6, 8};
  EXPECT_EQ(AverageRanks(w), expected_w);
  EXPECT_TRUE(AverageRanks(std::vector<double>{}).empty());
}

TEST(SpearmanTest, NoTiesMatchesTheTextbookFormula) {
  // d = rank differences {-1, 1, -1, 1, 0}: r = 1 - 6 * 4 / (5 * 24) = 0.8;
  // t = 0.8 * sqrt(3 / 0.36) = 2.3094010767585025 with 3 df (p values from numpy)
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const std::vector<double> y = {2, 1, 4, 3, 5};
  const RankCorrelation c = Spearman(x, y);
  EXPECT_EQ(c.n, 5u);
  EXPECT_NEAR(c.r, 0.8, 1e-14);
  EXPECT_DOUBLE_EQ(c.df, 3.0);
  EXPECT_NEAR(c.t, 2.3094010767585025, 1e-12);
  EXPECT_NEAR(c.p.two_sided, 0.10408803866182782, 1e-12);
  EXPECT_NEAR(c.PValue(Alternative::kGreater), 0.05204401933091391, 1e-12);
  EXPECT_NEAR(c.PValue(Alternative::kLess), 1.0 - 0.05204401933091391, 1e-12);
}

TEST(SpearmanTest, TiesUseThePearsonCorrelationOfAverageRanks) {
  // y ranks {2, 1, 3.5, 3.5, 6, 5, 8, 7}; numpy corrcoef of the ranks: r = 0.9221722216732094,
  // t = 5.84015261361684 with 6 df
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> y = {2, 1, 4, 4, 6, 5, 8, 7};
  const RankCorrelation c = Spearman(x, y);
  EXPECT_NEAR(c.r, 0.9221722216732094, 1e-13);
  EXPECT_NEAR(c.t, 5.84015261361684, 1e-11);
  EXPECT_NEAR(c.p.two_sided, 0.0011108173578061721, 1e-12);
  EXPECT_NEAR(c.p.greater, 0.0005554086789030861, 1e-12);
  EXPECT_NEAR(c.p.less, 0.9994445913210969, 1e-12);
}

TEST(SpearmanTest, TiesInBothSamples) {
  // x ranks {1, 2.5, 2.5, 4, 6, 6, 6, 8}, y ranks {5, 2, 3.5, 3.5, 8, 6.5, 6.5, 1}:
  // numpy: r = 0.11803291517422625, t = 0.29115568550893844, 6 df
  const std::vector<double> x = {10, 20, 20, 30, 40, 40, 40, 50};
  const std::vector<double> y = {3, 1, 2, 2, 5, 4, 4, 0};
  const RankCorrelation c = Spearman(x, y);
  EXPECT_NEAR(c.r, 0.11803291517422625, 1e-13);
  EXPECT_NEAR(c.t, 0.29115568550893844, 1e-12);
  EXPECT_NEAR(c.p.two_sided, 0.7807352021299845, 1e-11);
  EXPECT_NEAR(c.p.less, 0.6096323989350078, 1e-11);
}

TEST(SpearmanTest, PerfectMonotoneRelation) {
  // any strictly decreasing map has r = -1 exactly: t = -infinity, p = 0 two-sided
  const std::vector<double> x = {1, 2, 3, 4};
  const std::vector<double> y = {100, 10, 1, 0.1};
  const RankCorrelation c = Spearman(x, y);
  EXPECT_DOUBLE_EQ(c.r, -1.0);
  EXPECT_EQ(c.t, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.p.two_sided, 0.0);
  EXPECT_EQ(c.p.less, 0.0);
  EXPECT_EQ(c.p.greater, 1.0);
}

TEST(SpearmanTest, BadInputThrows) {
  const std::vector<double> two = {1, 2};
  EXPECT_TRUE(ThrowsErrorWith([&] { Spearman(two, two); },
                              "Spearman: x has 2 values, expected at least 3"));
  const std::vector<double> three = {1, 2, 3};
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_TRUE(ThrowsErrorWith([&] { Spearman(three, four); },
                              "Spearman: samples have 3 and 4 values, expected equal lengths"));
  const std::vector<double> tied = {5, 5, 5};
  EXPECT_TRUE(
      ThrowsErrorWith([&] { Spearman(three, tied); }, "Spearman: every value of y is tied"));
  const std::vector<double> inf = {1, std::numeric_limits<double>::infinity(), 3};
  EXPECT_TRUE(ThrowsErrorWith([&] { Spearman(inf, three); },
                              "Spearman: x[1] is inf, expected a finite number"));
}

}  // namespace
}  // namespace ltt
