#include "ltt/stats/multiple_comparisons.h"

#include <gtest/gtest.h>

#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

TEST(BonferroniTest, MultipliesByFamilySizeAndCapsAtOne) {
  const std::vector<double> p = {0.01, 0.02, 0.3, 0.5};
  const std::vector<double> adjusted = BonferroniAdjust(p);
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.08);
  EXPECT_DOUBLE_EQ(adjusted[2], 1.0);  // 1.2 capped
  EXPECT_DOUBLE_EQ(adjusted[3], 1.0);  // 2.0 capped
  EXPECT_TRUE(BonferroniAdjust(std::vector<double>{}).empty());
  EXPECT_DOUBLE_EQ(BonferroniAdjust(std::vector<double>{0.03})[0], 0.03);
}

TEST(BonferroniTest, RejectsNonProbabilities) {
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        BonferroniAdjust(std::vector<double>{0.1, 1.5});
      },
      "BonferroniAdjust: p_values[1] is 1.5, expected a p-value in [0, 1]"));
  EXPECT_TRUE(
      ThrowsErrorWith([] { BonferroniAdjust(std::vector<double>{-0.1}); }, "p_values[0] is -0.1"));
}

// Arms 0 and 1 are R's sleep data (paired two-sided p = 0.0028328901973842724); arm 2 is
// arm 0 with +-0.1 alternating, so arms 0 and 2 do not differ (mean difference ~0) and arms
// 1 and 2 differ about as much as 0 and 1 (numpy: t = 4.107631242547483, p = 0.0026463574...).
std::vector<std::vector<double>> Panel() {
  return {{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0},
          {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4},
          {0.8, -1.7, -0.1, -1.3, 0.0, 3.3, 3.8, 0.7, 0.1, 1.9}};
}

TEST(PairwisePairedTTestsTest, ThreeArmsGiveThreeCorrectedPairs) {
  const std::vector<PairwiseComparison> c = PairwisePairedTTests(Panel(), 0.05);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].first, 0u);
  EXPECT_EQ(c[0].second, 1u);
  EXPECT_EQ(c[1].first, 0u);
  EXPECT_EQ(c[1].second, 2u);
  EXPECT_EQ(c[2].first, 1u);
  EXPECT_EQ(c[2].second, 2u);
  // (0, 1): 3 * 0.0028328901973842724
  EXPECT_NEAR(c[0].test.t, -4.062127683382037, 1e-10);
  EXPECT_NEAR(c[0].p_adjusted, 0.008498670592152816, 1e-11);
  EXPECT_TRUE(c[0].significant);
  // (0, 2): raw p close to 1, so the adjusted p is capped at 1
  EXPECT_GT(c[1].test.p.two_sided, 0.9);
  EXPECT_DOUBLE_EQ(c[1].p_adjusted, 1.0);
  EXPECT_FALSE(c[1].significant);
  // (1, 2): 3 * 0.0026463574319690155
  EXPECT_NEAR(c[2].test.t, 4.107631242547483, 1e-9);
  EXPECT_NEAR(c[2].p_adjusted, 0.007939072295907047, 1e-11);
  EXPECT_TRUE(c[2].significant);
}

TEST(PairwisePairedTTestsTest, AlphaDecidesSignificanceOnTheAdjustedP) {
  // the raw p of (0, 1) is 0.0028 < 0.005, but the adjusted 0.0085 is not
  const std::vector<PairwiseComparison> c = PairwisePairedTTests(Panel(), 0.005);
  EXPECT_LT(c[0].test.p.two_sided, 0.005);
  EXPECT_FALSE(c[0].significant);
}

TEST(PairwisePairedTTestsTest, BadPanelsThrow) {
  const std::vector<std::vector<double>> one_arm = {{1, 2, 3}};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairwisePairedTTests(one_arm); },
                              "PairwisePairedTTests: panel has 1 arms, expected at least 2"));
  const std::vector<std::vector<double>> ragged = {{1, 2, 3}, {1, 2}};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairwisePairedTTests(ragged); },
                              "arm 1 has 2 trials and arm 0 has 3, expected equal trial counts"));
  EXPECT_TRUE(ThrowsErrorWith([] { PairwisePairedTTests(Panel(), 0.0); },
                              "PairwisePairedTTests: alpha is 0, expected a value in (0, 1)"));
  // arm 2 is arm 0 plus 1 on every trial: that pair has zero-variance differences
  const std::vector<std::vector<double>> shifted = {{1, 2, 4}, {3, 1, 2}, {2, 3, 5}};
  EXPECT_TRUE(ThrowsErrorWith([&] { PairwisePairedTTests(shifted); },
                              "PairwisePairedTTests: arms 0 and 2: PairedTTest: every difference"));
}

}  // namespace
}  // namespace ltt
