#include "ltt/core/distribution.h"

#include <gtest/gtest.h>

#include <vector>

namespace ltt {
namespace {

TEST(DistributionTest, QuantilesAndSharesOfKnownValues) {
  // 0, 10, ..., 100 in a shuffled order: quantile p is 100 p exactly (type 7)
  std::vector<double> v = {50, 0, 100, 30, 20, 90, 10, 70, 40, 80, 60};
  const std::vector<double> p = {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1.0};
  const std::vector<double> t = {25, 50, 100, -1};
  const Distribution d = Describe(v, p, t);
  EXPECT_EQ(d.count, 11);
  EXPECT_DOUBLE_EQ(d.mean, 50.0);
  EXPECT_DOUBLE_EQ(d.min, 0.0);
  EXPECT_DOUBLE_EQ(d.max, 100.0);
  ASSERT_EQ(d.quantiles.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(d.quantiles[i], 100 * p[i], 1e-9) << p[i];
  ASSERT_EQ(d.shares.size(), t.size());
  EXPECT_DOUBLE_EQ(d.shares[0], 8.0 / 11) << "30..100 are above 25";
  EXPECT_DOUBLE_EQ(d.shares[1], 5.0 / 11) << "strictly above: 50 itself is not";
  EXPECT_DOUBLE_EQ(d.shares[2], 0.0);
  EXPECT_DOUBLE_EQ(d.shares[3], 1.0);
}

TEST(DistributionTest, InterpolatesBetweenOrderStatistics) {
  std::vector<double> v = {4, 1, 2, 3};
  const std::vector<double> p = {0.5, 0.9, 0.1};
  const Distribution d = Describe(v, p, {});
  EXPECT_DOUBLE_EQ(d.quantiles[0], 2.5);
  EXPECT_DOUBLE_EQ(d.quantiles[1], 3.7);  // rank 2.7: 3 + 0.7 (4 - 3)
  EXPECT_DOUBLE_EQ(d.quantiles[2], 1.3);
  EXPECT_TRUE(d.shares.empty());
}

TEST(DistributionTest, EmptyAndSingleSamples) {
  std::vector<double> none;
  const std::vector<double> p = {0.5};
  const std::vector<double> t = {1.0};
  const Distribution e = Describe(none, p, t);
  EXPECT_EQ(e.count, 0);
  EXPECT_DOUBLE_EQ(e.quantiles[0], 0.0);
  EXPECT_DOUBLE_EQ(e.shares[0], 0.0);
  std::vector<double> one = {7};
  const Distribution s = Describe(one, p, t);
  EXPECT_DOUBLE_EQ(s.quantiles[0], 7.0);
  EXPECT_DOUBLE_EQ(s.shares[0], 1.0);
  EXPECT_DOUBLE_EQ(s.mean, 7.0);
}

}  // namespace
}  // namespace ltt
