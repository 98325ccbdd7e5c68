#include "ltt/core/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ltt {
namespace {

TEST(SummaryTest, TextbookSample) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sample variance 32/7
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = Summarize(v);
  EXPECT_EQ(s.count, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.cv(), std::sqrt(32.0 / 7.0) / 5.0);
}

TEST(SummaryTest, OddCountMedianAndSingleValue) {
  const std::vector<double> v = {3, 1, 2};
  EXPECT_DOUBLE_EQ(Summarize(v).median, 2.0);
  const std::vector<double> one = {7};
  EXPECT_DOUBLE_EQ(Summarize(one).sd, 0.0);
  EXPECT_EQ(Summarize(std::vector<double>{}).count, 0);
}

}  // namespace
}  // namespace ltt
