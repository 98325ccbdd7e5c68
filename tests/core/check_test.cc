#include "ltt/core/check.h"

#include <gtest/gtest.h>

namespace ltt {
namespace {

TEST(CheckTest, PassingChecksDoNothing) {
  EXPECT_NO_THROW(LTT_CHECK(1 + 1 == 2));
  EXPECT_NO_THROW(LTT_CHECK_EQ(3, 3));
  EXPECT_NO_THROW(LTT_CHECK_LT(2, 3));
}

TEST(CheckTest, FailingComparisonNamesBothOperands) {
  try {
    const int budget = 3;
    LTT_CHECK_EQ(budget, 4);
    FAIL() << "no throw";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("budget == 4"), std::string::npos) << what;
    EXPECT_NE(what.find("a = 3, b = 4"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cc:"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ltt
