#include "ltt/stats/learning_curve.h"

#include <gtest/gtest.h>

#include <vector>

#include "error_matchers.h"

namespace ltt {
namespace {

TEST(LearningCurveTest, SumIsThePlainSumOfPoints) {
  const std::vector<double> curve = {100, 250, 400, 420};
  EXPECT_DOUBLE_EQ(CurveAreaSum(curve), 1170.0);
  EXPECT_DOUBLE_EQ(CurveAreaSum(std::vector<double>{-3.5}), -3.5);
}

TEST(LearningCurveTest, TrapezoidByHand) {
  // (0,0)-(1,2): 1 * (0 + 2) / 2 = 1; (1,2)-(3,2): 2 * (2 + 2) / 2 = 4; total 5
  const std::vector<double> x = {0, 1, 3};
  const std::vector<double> y = {0, 2, 2};
  EXPECT_DOUBLE_EQ(CurveAreaTrapezoid(x, y), 5.0);
}

TEST(LearningCurveTest, UnitSpacingTrapezoidIsSumMinusHalfTheEnds) {
  // with x = 0, 1, 2, ... the trapezoid rule counts the two end points half
  const std::vector<double> x = {0, 1, 2, 3};
  const std::vector<double> y = {100, 250, 400, 420};
  EXPECT_DOUBLE_EQ(CurveAreaTrapezoid(x, y), CurveAreaSum(y) - (100 + 420) / 2.0);
}

TEST(LearningCurveTest, BadInputThrows) {
  EXPECT_TRUE(ThrowsErrorWith([] { CurveAreaSum(std::vector<double>{}); },
                              "CurveAreaSum: curve has 0 values, expected at least 1"));
  const std::vector<double> x = {0, 2, 1};
  const std::vector<double> y = {1, 1, 1};
  EXPECT_TRUE(ThrowsErrorWith([&] { CurveAreaTrapezoid(x, y); },
                              "CurveAreaTrapezoid: x[2] = 1 after x[1] = 2, expected strictly"));
  const std::vector<double> one = {0};
  EXPECT_TRUE(ThrowsErrorWith([&] { CurveAreaTrapezoid(one, one); },
                              "CurveAreaTrapezoid: x has 1 values, expected at least 2"));
  EXPECT_TRUE(ThrowsErrorWith([&] { CurveAreaTrapezoid(x, one); }, "samples have 3 and 1 values"));
}

}  // namespace
}  // namespace ltt
