// The line-file layer on its own: the framing every policy and teacher file shares, the typed
// getters' errors naming file, line and key, the weights block, and the writer reading back.
#include "ltt/core/line_file.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// The keys of `text` after its first line, each with its value and line; throws as the reader.
std::map<std::string, std::pair<std::string, int>> Keys(const std::string& text,
                                                        bool* ended = nullptr) {
  LineFileReader file(text, "f.txt");
  std::map<std::string, std::pair<std::string, int>> keys;
  const bool end = file.ReadKeys(1, [&](const LineField& f) {
    keys[f.key()] = {f.value(), f.line()};
  });
  if (ended) *ended = end;
  return keys;
}

template <typename Read>
std::string ErrorOf(const std::string& value, Read read) {
  LineFileReader file("magic 1\nkey " + value + "\n", "f.txt");
  try {
    file.ReadKeys(1, [&](const LineField& f) { read(f); });
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(LineFileTest, KeysCommentsBlankLinesAndEnd) {
  bool ended = false;
  const auto keys =
      Keys("magic 1\n# a comment\n\nalpha  0.5 \ncommand ltt train --x 1\nend\n# after\n", &ended);
  EXPECT_TRUE(ended);
  EXPECT_EQ(keys.at("alpha"), (std::pair<std::string, int>{"0.5", 4}));
  EXPECT_EQ(keys.at("command").first, "ltt train --x 1");
  Keys("magic 1\nalpha 1\n", &ended);
  EXPECT_FALSE(ended);  // a truncated file: the caller says what is missing
}

TEST(LineFileTest, FramingErrorsNameFileAndLine) {
  auto error = [](const std::string& text) {
    try {
      Keys(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("m 1\nalpha 1\n\nalpha 2\n"),
            "f.txt:4: 'alpha' given twice (first on line 2): expected each key once");
  EXPECT_EQ(error("m 1\nend\nalpha 2\n"), "f.txt:3: text after 'end'");
}

TEST(LineFileTest, TypedGettersReportFileLineAndKey) {
  EXPECT_EQ(ErrorOf("abc", [](const LineField& f) { f.Number(); }),
            "f.txt:2: key 'abc' is not a number (expected a decimal number (such as 5, -0.25 or "
            "1e-4))");
  EXPECT_EQ(ErrorOf("1e200", [](const LineField& f) { f.Weight(); }),
            "f.txt:2: key '1e200' is out of range: expected a magnitude of at most 1e100 (larger "
            "ones overflow the Q-values)");
  EXPECT_EQ(ErrorOf("2.5", [](const LineField& f) { f.Whole(0, 10, "a whole number in 0..10"); }),
            "f.txt:2: key '2.5': expected a whole number in 0..10");
  EXPECT_EQ(ErrorOf("11", [](const LineField& f) { f.Whole(0, 10, "a whole number in 0..10"); }),
            "f.txt:2: key '11': expected a whole number in 0..10");
  EXPECT_EQ(ErrorOf("+5", [](const LineField& f) { f.Seed(); }),
            "f.txt:2: key '+5': expected a whole number in 0..2^64-1");
  EXPECT_EQ(ErrorOf("18446744073709551616", [](const LineField& f) { f.Seed(); }),
            "f.txt:2: key '18446744073709551616': expected a whole number in 0..2^64-1");
  EXPECT_EQ(ErrorOf("maybe", [](const LineField& f) { f.YesNo(); }),
            "f.txt:2: key 'maybe': expected yes or no");
  EXPECT_EQ(ErrorOf("x", [](const LineField& f) { f.Fail("what the caller says"); }),
            "f.txt:2: what the caller says");
}

TEST(LineFileTest, WeightsBlock) {
  LineFileReader file("m 1\nweights 3\n0.5\n  -2 \n1e-3\nbias 1\nend\n", "w.txt");
  std::vector<double> weights;
  std::vector<std::string> keys;
  EXPECT_TRUE(file.ReadKeys(1, [&](const LineField& f) {
    keys.push_back(f.key());
    if (f.key() == "weights") weights = f.Weights(f.Whole(0, 10, "a count"));
  }));
  EXPECT_EQ(weights, (std::vector<double>{0.5, -2, 1e-3}));
  EXPECT_EQ(keys, (std::vector<std::string>{"weights", "bias"}));  // the reader went on after them
  LineFileReader truncated("m 1\nweights 3\n0.5\n", "w.txt");
  try {
    truncated.ReadKeys(1, [&](const LineField& f) { f.Weights(3); });
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "w.txt:3: file ends after 1 of 3 weights (truncated?)");
  }
  // a huge count in a short file fails on its missing lines (the fuzzer once found it asking
  // for 4 GB first): the reader makes room only for the lines there are
  LineFileReader huge("m 1\nweights 528502314\n0.5\n", "w.txt");
  try {
    huge.ReadKeys(1, [&](const LineField& f) { f.Weights(528502314); });
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "w.txt:3: file ends after 1 of 528502314 weights (truncated?)");
  }
  LineFileReader bad("m 1\nweights 2\n0.5\nnan\n", "w.txt");
  try {
    bad.ReadKeys(1, [&](const LineField& f) { f.Weights(2); });
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "w.txt:4: weight 2 'nan' is not finite");
  }
}

TEST(LineFileTest, WriterReadsBackExactly) {
  const std::vector<double> weights{0.1, -1e-300, 1.0 / 3.0};
  const std::string text = LineFileWriter("ltt-thing", 1)
                               .Text("name", "a b")
                               .Number("x", 0.1)
                               .Whole("n", -7)
                               .Seed("seed", 18446744073709551615ULL)
                               .YesNo("flag", true)
                               .Weights(weights)
                               .End();
  EXPECT_EQ(text,
            "ltt-thing 1\nname a b\nx 0.10000000000000001\nn -7\nseed 18446744073709551615\n"
            "flag yes\nweights 3\n0.10000000000000001\n-1e-300\n"
            "0.33333333333333331\nend\n");
  LineFileReader file(text, "back");
  EXPECT_EQ(file.first_nonblank_line(), 1);
  EXPECT_EQ(file.TrimmedLine(1), "ltt-thing 1");
  std::vector<double> back;
  double x = 0;
  std::uint64_t seed = 0;
  bool flag = false;
  EXPECT_TRUE(file.ReadKeys(1, [&](const LineField& f) {
    if (f.key() == "x") x = f.Number();
    if (f.key() == "seed") seed = f.Seed();
    if (f.key() == "flag") flag = f.YesNo();
    if (f.key() == "weights") back = f.Weights(f.Whole(0, 3, "a count"));
  }));
  EXPECT_EQ(x, 0.1);
  EXPECT_EQ(seed, 18446744073709551615ULL);
  EXPECT_TRUE(flag);
  EXPECT_EQ(back, weights);
}

}  // namespace
}  // namespace ltt
