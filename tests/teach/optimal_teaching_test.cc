// The optimal-teaching oracle against cases solved by hand, and learned teachers on the
// teaching-only task it is the yardstick of.
#include "ltt/teach/optimal_teaching.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/teach/gap_file.h"
#include "ltt/teach/gap_stream_task.h"

namespace ltt {
namespace {

// One gap value g: advising always is optimal, V(B) = g (1 - gamma^B) / (1 - gamma), and
// c_b = gamma (V(b) - V(b-1)) = g gamma^b.
TEST(OptimalTeachingTest, OneGapValueAdvisesAlways) {
  const std::vector<double> gaps(3, 50.0);
  const double gamma = 0.9;
  const OptimalTeaching r = SolveOptimalTeaching(gaps, 4, gamma);
  const double v = 50.0 * (1 - std::pow(gamma, 4)) / (1 - gamma);
  EXPECT_NEAR(r.optimal_return, v, 1e-9);
  EXPECT_NEAR(r.early_return, v, 1e-9);
  EXPECT_NEAR(r.early_share, 1.0, 1e-12);
  EXPECT_NEAR(r.finish_decisions, 4.0, 1e-12);
  ASSERT_EQ(r.thresholds.size(), 4u);
  for (int b = 4; b >= 1; --b)
    EXPECT_NEAR(r.thresholds[static_cast<std::size_t>(4 - b)], 50.0 * std::pow(gamma, b), 1e-9);
  EXPECT_NEAR(r.best_constant.share, 1.0, 1e-12);
}

// Gaps {0, 10}, gamma 1/2, B = 1: V = E[max(g, gamma V)] = (gamma V + 10) / 2, so
// V = 10 / (2 - gamma) = 20/3 and c_1 = gamma V = 10/3; it advises only on 10, after two
// decisions on average. Early Advising earns E[g] = 5.
TEST(OptimalTeachingTest, TwoValuesBudgetOne) {
  const std::vector<double> gaps = {0.0, 10.0};
  const OptimalTeaching r = SolveOptimalTeaching(gaps, 1, 0.5);
  EXPECT_NEAR(r.optimal_return, 20.0 / 3, 1e-12);
  ASSERT_EQ(r.thresholds.size(), 1u);
  EXPECT_NEAR(r.thresholds[0], 10.0 / 3, 1e-12);
  EXPECT_NEAR(r.finish_decisions, 2.0, 1e-12);
  EXPECT_NEAR(r.early_return, 5.0, 1e-12);
  EXPECT_NEAR(r.early_share, 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(r.best_constant.threshold, 10.0);
  EXPECT_NEAR(r.best_constant.share, 1.0, 1e-12);
}

// The same gaps with B = 2: c_2 solves 0.75 c - 2.5 + 0.25 V(1) = 0, so c_2 = 10/9 and
// V(2) = (c_2 + 10) / 2 + V(1) / 2 = 80/9. Early Advising: 5 + 5/2.
TEST(OptimalTeachingTest, TwoValuesBudgetTwo) {
  const std::vector<double> gaps = {10.0, 0.0};
  const OptimalTeaching r = SolveOptimalTeaching(gaps, 2, 0.5);
  EXPECT_NEAR(r.optimal_return, 80.0 / 9, 1e-12);
  ASSERT_EQ(r.thresholds.size(), 2u);
  EXPECT_NEAR(r.thresholds[0], 10.0 / 9, 1e-12);  // b = 2
  EXPECT_NEAR(r.thresholds[1], 10.0 / 3, 1e-12);  // b = 1
  EXPECT_NEAR(r.finish_decisions, 4.0, 1e-12);
  EXPECT_NEAR(r.early_return, 7.5, 1e-12);
  // a constant threshold 10 is the optimal policy here; always advising (0) earns 7.5
  EXPECT_NEAR(r.best_constant.value, 80.0 / 9, 1e-12);
  EXPECT_NEAR(ConstantThresholdValue(gaps, 2, 0.5, 0.0).value, 7.5, 1e-12);
}

// Thresholds fall as the budget grows (advice is cheaper when there is more of it), and the
// optimal return is never below Early Advising's or the best constant threshold's.
TEST(OptimalTeachingTest, ThresholdsRiseAsTheBudgetRunsOut) {
  std::vector<double> gaps;
  for (int i = 0; i < 200; ++i) gaps.push_back(std::fmod(i * 37.0, 211.0));
  const OptimalTeaching r = SolveOptimalTeaching(gaps, 100, 0.999);
  for (std::size_t i = 1; i < r.thresholds.size(); ++i)
    EXPECT_LE(r.thresholds[i - 1], r.thresholds[i] + 1e-9);
  EXPECT_GE(r.optimal_return, r.early_return);
  EXPECT_GE(r.optimal_return + 1e-9, r.best_constant.value);
  EXPECT_GT(r.finish_decisions, 100.0);
}

TEST(OptimalTeachingTest, RefusesBadInputs) {
  const std::vector<double> gaps = {1.0};
  EXPECT_THROW(SolveOptimalTeaching({}, 1, 0.9), Error);
  EXPECT_THROW(SolveOptimalTeaching(std::vector<double>{-1.0}, 1, 0.9), Error);
  EXPECT_THROW(SolveOptimalTeaching(gaps, 0, 0.9), Error);
  EXPECT_THROW(SolveOptimalTeaching(gaps, 1, 0.0), Error);
  EXPECT_THROW(SolveOptimalTeaching(gaps, 1, 1.5), Error);
}

TEST(GapFileTest, ReadsOneGapPerLineAndNamesTheBadLine) {
  EXPECT_EQ(ParseGapFile("# gaps\n1.5\n\n 2\n", "g.txt"), (std::vector<double>{1.5, 2.0}));
  try {
    ParseGapFile("1\nx\n", "g.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("g.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseGapFile("1\n-2\n", "g.txt"), Error);
  EXPECT_THROW(ParseGapFile("# none\n", "g.txt"), Error);
}

}  // namespace
}  // namespace ltt
