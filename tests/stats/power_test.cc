#include "ltt/stats/power.h"

#include <gtest/gtest.h>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// R: power.t.test(n = 34, delta = 0.5, sd = 1, type = "paired") gives 0.8077775 (and scipy's
// noncentral t agrees to 1e-12).
TEST(PowerTest, PairedTMatchesR) {
  EXPECT_NEAR(PairedTPower(0.5, 1.0, 34, 0.05), 0.8077775012792737, 1e-9);
  // the sign of the effect does not matter for a two-sided test
  EXPECT_NEAR(PairedTPower(-0.5, 1.0, 34, 0.05), 0.8077775012792737, 1e-9);
  // a Bonferroni level over 20 pairs: 100 points with differences of SD 250 over 30 trials
  EXPECT_NEAR(PairedTPower(100, 250, 30, 0.05 / 20), 0.15836420486733435, 1e-9);
}

TEST(PowerTest, PairedTGrowsWithTrials) {
  EXPECT_LT(PairedTPower(50, 200, 10, 0.05), PairedTPower(50, 200, 30, 0.05));
  EXPECT_NEAR(PairedTPower(0, 200, 30, 0.05), 0.05, 1e-9);  // no effect: the level itself
}

// Fisher z with variance 1.06 / (n - 3): r = 0.3 over 30 teachers
TEST(PowerTest, SpearmanFisherZ) {
  EXPECT_NEAR(SpearmanPower(0.3, 30, 0.05, true), 0.46704, 1e-4);
  EXPECT_NEAR(SpearmanPower(-0.3, 30, 0.05, true), 0.46704, 1e-4);
  EXPECT_NEAR(SpearmanPower(0.3, 30, 0.05, false), 0.34559, 1e-4);
  EXPECT_GT(SpearmanPower(0.3, 90, 0.05, true), 0.8);
}

TEST(PowerTest, BadArguments) {
  EXPECT_THROW(PairedTPower(1, 0, 30, 0.05), Error);
  EXPECT_THROW(PairedTPower(1, 1, 1, 0.05), Error);
  EXPECT_THROW(PairedTPower(1, 1, 30, 1.5), Error);
  EXPECT_THROW(SpearmanPower(0.3, 3, 0.05, true), Error);
  EXPECT_THROW(SpearmanPower(1.0, 30, 0.05, true), Error);
}

}  // namespace
}  // namespace ltt
