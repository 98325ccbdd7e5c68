#include "ltt/stats/probability_of_improvement.h"

#include <gtest/gtest.h>

#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

TEST(ProbabilityOfImprovementTest, CountsWinsAndHalfTies) {
  // x = {3, 4, 5} against y = {1, 4}: 3 beats 1; 4 beats 1 and ties 4 (0.5); 5 beats both:
  // 4.5 of 6 pairs
  const std::vector<double> x = {3, 4, 5};
  const std::vector<double> y = {1, 4};
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(x, y), 0.75);
  // and P(Y > X) is the rest
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(y, x), 0.25);
}

TEST(ProbabilityOfImprovementTest, SeparatedAndIdenticalSamples) {
  const std::vector<double> low = {1, 2, 3};
  const std::vector<double> high = {10, 11, 12, 13};
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(high, low), 1.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(low, high), 0.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(low, low), 0.5);
}

TEST(ProbabilityOfImprovementTest, MatrixAveragesOverTasks) {
  // task 0: x always wins (1); task 1: {3, 4, 5} vs {1, 4} as above (0.75) -> 0.875
  const ScoreMatrix x = ScoreMatrix::FromRows({{10, 3}, {11, 4}, {12, 5}});
  const ScoreMatrix y = ScoreMatrix::FromRows({{0, 1}, {1, 4}});
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(x, y), 0.875);
}

TEST(ProbabilityOfImprovementTest, IntervalForSeparatedSamplesIsExactlyOne) {
  const ScoreMatrix x = ScoreMatrix::FromRows({{10, 30}, {11, 31}, {12, 32}});
  const ScoreMatrix y = ScoreMatrix::FromRows({{1, 3}, {2, 4}, {3, 5}});
  const BootstrapInterval i = ProbabilityOfImprovementCi(x, y, 9);
  EXPECT_DOUBLE_EQ(i.estimate, 1.0);
  EXPECT_DOUBLE_EQ(i.ci.low, 1.0);
  EXPECT_DOUBLE_EQ(i.ci.high, 1.0);
}

TEST(ProbabilityOfImprovementTest, IntervalForOverlappingSamples) {
  const ScoreMatrix x = ScoreMatrix::FromRows({{5, 2}, {7, 4}, {6, 9}, {8, 3}, {4, 6}});
  const ScoreMatrix y = ScoreMatrix::FromRows({{3, 1}, {6, 5}, {5, 2}, {2, 7}});
  BootstrapOptions options;
  options.resamples = 1000;
  const BootstrapInterval a = ProbabilityOfImprovementCi(x, y, 21, options);
  const BootstrapInterval b = ProbabilityOfImprovementCi(x, y, 21, options);
  EXPECT_DOUBLE_EQ(a.estimate, ProbabilityOfImprovement(x, y));
  EXPECT_EQ(a.ci.low, b.ci.low);  // same seed, same interval
  EXPECT_EQ(a.ci.high, b.ci.high);
  EXPECT_LE(a.ci.low, a.estimate);
  EXPECT_GE(a.ci.high, a.estimate);
  EXPECT_LT(a.ci.low, a.ci.high);
  EXPECT_GE(a.ci.low, 0.0);
  EXPECT_LE(a.ci.high, 1.0);
}

TEST(ProbabilityOfImprovementTest, BadInputThrows) {
  EXPECT_TRUE(ThrowsErrorWith(
      [] { ProbabilityOfImprovement(std::vector<double>{}, std::vector<double>{1}); },
      "ProbabilityOfImprovement: x has 0 values, expected at least 1"));
  const ScoreMatrix one_task = ScoreMatrix::FromRows({{1}});
  const ScoreMatrix two_tasks = ScoreMatrix::FromRows({{1, 2}});
  EXPECT_TRUE(ThrowsErrorWith([&] { ProbabilityOfImprovement(one_task, two_tasks); },
                              "ProbabilityOfImprovement: x has 1 tasks and y has 2"));
}

}  // namespace
}  // namespace ltt
