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
  EXPECT_EQ(ErrorOf("t=nan"), "thing: t=nan: expected a number in 0..1000");
  EXPECT_EQ(ErrorOf("n=1.5"), "thing: n=1.5: expected a whole number in 1..10");
  EXPECT_EQ(ErrorOf("mode=c"), "thing: mode=c: expected a or b");
  EXPECT_EQ(ErrorOf("mod=a"),
            "thing: unknown parameter 'mod' (expected t, n, mode); did you mean 'mode'?");
  EXPECT_EQ(ErrorOf("t=1,t=2"), "thing: parameter 't' given twice");
  EXPECT_EQ(ErrorOf("t"), "thing: 't': expected key=value");
  EXPECT_EQ(ErrorOf("=3"), "thing: '=3': expected key=value");
}

TEST(ParamSchemaTest, TheDescriptionListsEveryKeyWithItsDefault) {
  const std::string d = DescribeParams(Schema());
  EXPECT_NE(d.find("t=200 (0..1000): threshold"), std::string::npos) << d;
  EXPECT_NE(d.find("n=4 (whole, 1..10): period"), std::string::npos) << d;
  EXPECT_NE(d.find("mode=a (a or b): mode"), std::string::npos) << d;
}

}  // namespace
}  // namespace ltt
