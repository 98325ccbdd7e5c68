// The learning curve as train and teach write it: a header, then one exact row per point.
#include <gtest/gtest.h>

#include "ltt/learn/training.h"

namespace ltt {
namespace {

TEST(CurveCsvTest, HeaderAndExactRows) {
  EXPECT_EQ(CurveCsv({}), "episodes,mean_score,sd_score\n");
  const std::vector<EvaluationPoint> curve{{0, 260.0, 0.0}, {10, 1.0 / 3.0, 12.5}};
  EXPECT_EQ(CurveCsv(curve),
            "episodes,mean_score,sd_score\n"
            "0,260,0\n"
            "10,0.33333333333333331,12.5\n");
}

}  // namespace
}  // namespace ltt
