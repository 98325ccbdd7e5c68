#include "ltt/stats/aggregate.h"

#include <gtest/gtest.h>

#include <vector>

#include "error_matchers.h"
#include "ltt/stats/score_matrix.h"

namespace ltt {
namespace {

TEST(InterquartileMeanTest, OneToEightDropsTwoFromEachEnd) {
  // int(0.25 * 8) = 2 cut from each end: mean of 3, 4, 5, 6
  const std::vector<double> v = {8, 1, 7, 2, 6, 3, 5, 4};
  EXPECT_DOUBLE_EQ(InterquartileMean(v), 4.5);
}

TEST(InterquartileMeanTest, FractionalCutPointsRoundDown) {
  // skewed data, so a different cut would give a different mean.
  // n = 11: int(2.75) = 2 from each end -> mean(0, 1, 2, 4, 8, 16, 32) = 63 / 7 = 9
  // (rounding 2.75 up to 3 would give mean(1, 2, 4, 8, 16) = 6.2)
  const std::vector<double> eleven = {128, 0, 64, 1, 0, 32, 2, 0, 16, 4, 8};
  EXPECT_DOUBLE_EQ(InterquartileMean(eleven), 9.0);
  // n = 10: int(2.5) = 2 -> mean(1, 2, 4, 8, 16, 32) = 10.5 (a cut of 3 would give 7.5)
  const std::vector<double> ten = {0, 0, 1, 2, 4, 8, 16, 32, 64, 1000};
  EXPECT_DOUBLE_EQ(InterquartileMean(ten), 10.5);
  // n = 3: int(0.75) = 0, nothing is cut
  EXPECT_DOUBLE_EQ(InterquartileMean(std::vector<double>{1, 2, 9}), 4.0);
  EXPECT_DOUBLE_EQ(InterquartileMean(std::vector<double>{7}), 7.0);
}

TEST(AggregateTest, RliableDefinitionsOnASmallMatrix) {
  // 2 runs x 3 tasks; task means {2, 15, 200}
  const ScoreMatrix m = ScoreMatrix::FromRows({{1, 10, 100}, {3, 20, 300}});
  EXPECT_DOUBLE_EQ(AggregateMean(m), 217.0 / 3.0);
  EXPECT_DOUBLE_EQ(AggregateMedian(m), 15.0);
  // pooled {1, 3, 10, 20, 100, 300}: int(1.5) = 1 cut each end -> mean(3, 10, 20, 100)
  EXPECT_DOUBLE_EQ(AggregateIqm(m), 33.25);
  // even task count: the median is the mean of the middle two task means
  const ScoreMatrix even = ScoreMatrix::FromRows({{1, 2, 3, 10}});
  EXPECT_DOUBLE_EQ(AggregateMedian(even), 2.5);
}

TEST(ScoreMatrixTest, LayoutAndColumns) {
  const ScoreMatrix m = ScoreMatrix::FromRows({{1, 2, 3}, {4, 5, 6}});
  EXPECT_EQ(m.runs(), 2u);
  EXPECT_EQ(m.tasks(), 3u);
  EXPECT_DOUBLE_EQ(m.at(1, 0), 4.0);
  EXPECT_EQ(m.Task(2), (std::vector<double>{3, 6}));
  const ScoreMatrix single = ScoreMatrix::SingleTask(std::vector<double>{7, 8, 9});
  EXPECT_EQ(single.runs(), 3u);
  EXPECT_EQ(single.tasks(), 1u);
  EXPECT_EQ(single.Task(0), (std::vector<double>{7, 8, 9}));
}

TEST(ScoreMatrixTest, BadShapesThrow) {
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        ScoreMatrix(2, 2, {1, 2, 3});
      },
      "ScoreMatrix: 3 values for 2 runs x 2 tasks, expected 4"));
  EXPECT_TRUE(ThrowsErrorWith([] { ScoreMatrix(0, 2, {}); },
                              "ScoreMatrix: 0 runs x 2 tasks, expected at least 1 of each"));
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        ScoreMatrix::FromRows({{1, 2}, {3}});
      },
      "ScoreMatrix::FromRows: row 1 has 1 tasks and row 0 has 2"));
  EXPECT_TRUE(ThrowsErrorWith([] { ScoreMatrix::FromRows({}); }, "no rows"));
  EXPECT_TRUE(ThrowsErrorWith(
      [] {
        ScoreMatrix::FromRows({{1, 2}}).Task(2);
      },
      "ScoreMatrix::Task: task 2, expected below 2"));
  EXPECT_TRUE(ThrowsErrorWith([] { InterquartileMean(std::vector<double>{}); },
                              "InterquartileMean: sample has 0 values, expected at least 1"));
}

}  // namespace
}  // namespace ltt
