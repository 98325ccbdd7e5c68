#include "ltt/core/number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ltt/core/text_file.h"

namespace ltt {
namespace {

TEST(StrictNumber, TakesDecimalNumbers) {
  EXPECT_EQ(ParseStrictNumber("5"), 5.0);
  EXPECT_EQ(ParseStrictNumber("-0.25"), -0.25);
  EXPECT_EQ(ParseStrictNumber("+3"), 3.0);
  EXPECT_EQ(ParseStrictNumber("1e-4"), 1e-4);
  EXPECT_EQ(ParseStrictNumber("1E+3"), 1000.0);
  EXPECT_EQ(ParseStrictNumber(".5"), 0.5);
  EXPECT_EQ(ParseStrictNumber("5."), 5.0);
  EXPECT_EQ(ParseStrictNumber("1e308"), 1e308);
  EXPECT_EQ(ParseStrictNumber("4.9406564584124654e-324"), 4.9406564584124654e-324);
  EXPECT_TRUE(std::signbit(*ParseStrictNumber("-0")));
  // what ExactNumber writes reads back to the same double
  for (const double v : {1.0 / 3.0, -1e-300, 123456789.125, 2.5e200})
    EXPECT_EQ(ParseStrictNumber(ExactNumber(v)), v) << ExactNumber(v);
}

TEST(StrictNumber, RefusesEverythingElse) {
  for (const char* bad :
       {"",         " 5",     "5 ",     "t= 5", "0x1p3", "0x10",  "inf", "-inf", "nan", "NaN",
        "infinity", "1e",     "1e+",    "e5",   ".",     "-",     "+",   "1.5x", "1,5", "5..",
        "1e309",    "-1e309", "1e-400", "++1",  "--1",   "1e5.5", "\t1", "1\n"})
    EXPECT_FALSE(ParseStrictNumber(bad)) << "'" << bad << "'";
}

TEST(StrictNumber, SaysWhy) {
  EXPECT_EQ(StrictNumberProblem("2"), "");
  EXPECT_EQ(StrictNumberProblem("nan"), "is not finite");
  EXPECT_EQ(StrictNumberProblem("-Inf"), "is not finite");
  EXPECT_NE(StrictNumberProblem("1e999").find("out of range"), std::string::npos);
  EXPECT_NE(StrictNumberProblem("0x1p3").find("is not a number (expected a decimal number"),
            std::string::npos);
}

TEST(StrictNumber, Integers) {
  EXPECT_TRUE(IsStrictInteger("12"));
  EXPECT_TRUE(IsStrictInteger("-12"));
  EXPECT_FALSE(IsStrictInteger("-12", false));
  for (const char* bad : {"", "+", "1.0", "1e3", " 1", "0x1", "1 "})
    EXPECT_FALSE(IsStrictInteger(bad)) << "'" << bad << "'";
}

}  // namespace
}  // namespace ltt
