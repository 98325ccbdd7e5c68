#include "ltt/core/param_schema.h"

#include <gtest/gtest.h>

#include "ltt/core/error.h"

namespace ltt {
namespace {

const ParamSchema& Schema() {
  static const ParamSchema s = {ParamSpec::Number("t", 200, 0, 1000, "threshold"),
                                ParamSpec::Whole("n", 4, 1, 10, "period"),
                                ParamSpec::Text("mode", "a", {"a", "b"}, "mode")};
  return s;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseParams("thing", text, Schema());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParamSchemaTest, DefaultsAndGivenValues) {
  const ParamValues none = ParseParams("thing", "", Schema());
  EXPECT_DOUBLE_EQ(none.Number("t"), 200);
  EXPECT_EQ(none.Whole("n"), 4);
  EXPECT_EQ(none.Text("mode"), "a");
  const ParamValues some = ParseParams("thing", "t=2.5,mode=b", Schema());
  EXPECT_DOUBLE_EQ(some.Number("t"), 2.5);
  EXPECT_EQ(some.Text("mode"), "b");
  EXPECT_TRUE(some.Given("t"));
  EXPECT_FALSE(some.Given("n"));
}

TEST(ParamSchemaTest, BadValuesNameTheKeyAndWhatItTakes) {
  EXPECT_EQ(ErrorOf("t=2000"), "thing: t=2000: expected a number in 0..1000");
  EXPECT_EQ(ErrorOf("t=nan"),
            "thing: t=nan: expected a number in 0..1000, written as a decimal number (such as 5, "
            "-0.25 or 1e-4)");
  EXPECT_EQ(ErrorOf("n=1.5"), "thing: n=1.5: expected a whole number in 1..10");
  EXPECT_EQ(ErrorOf("mode=c"), "thing: mode=c: expected a or b");
  EXPECT_EQ(ErrorOf("mod=a"),
            "thing: unknown parameter 'mod' (expected t, n, mode); did you mean 'mode'?");
  EXPECT_EQ(ErrorOf("t=1,t=2"), "thing: parameter 't' given twice");
  EXPECT_EQ(ErrorOf("t"), "thing: 't': expected key=value");
  EXPECT_EQ(ErrorOf("=3"), "thing: '=3': expected key=value");
}

TEST(ParamSchemaTest, OneStrictNumberGrammarAndNoStrayCommas) {
  // hex, spaces, inf and overflow are not numbers here, however strtod would read them
  for (const char* bad : {"t=0x1p3", "t= 5", "t=5 ", "t=inf", "t=1e999", "n=0x4", "n= 4"})
    EXPECT_NE(ErrorOf(bad).find("written as a decimal number"), std::string::npos) << bad;
  EXPECT_EQ(ErrorOf("t=1,"),
            "thing: an empty parameter (a stray ','): expected key=value[,key=value...]");
  EXPECT_EQ(ErrorOf(",t=1"),
            "thing: an empty parameter (a stray ','): expected key=value[,key=value...]");
  EXPECT_EQ(ErrorOf("t=1,,n=2"),
            "thing: an empty parameter (a stray ','): expected key=value[,key=value...]");
  EXPECT_DOUBLE_EQ(ParseParams("thing", "t=+1e2", Schema()).Number("t"), 100);
  EXPECT_EQ(SplitNameAndParams("thing", "importance"),
            (std::pair<std::string, std::string>{"importance", ""}));
  EXPECT_EQ(SplitNameAndParams("thing", "importance:t=1"),
            (std::pair<std::string, std::string>{"importance", "t=1"}));
  EXPECT_THROW(SplitNameAndParams("thing", "importance:"), Error);
}

TEST(ParamSchemaTest, TheDescriptionListsEveryKeyWithItsDefault) {
  const std::string d = DescribeParams(Schema());
  EXPECT_NE(d.find("t=200 (0..1000): threshold"), std::string::npos) << d;
  EXPECT_NE(d.find("n=4 (whole, 1..10): period"), std::string::npos) << d;
  EXPECT_NE(d.find("mode=a (a or b): mode"), std::string::npos) << d;
}

}  // namespace
}  // namespace ltt
