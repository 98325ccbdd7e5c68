// Policy files: exact round trip, the reference's plain format, and malformed files. Files
// that name Pac-Man (or nothing) are read with the Pac-Man domain at hand, as the commands
// read them (FileDomains), so its views and sizes are checked as the file is read.
#include "ltt/learn/policy_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/pacman_domain.h"
#include "reference.h"

namespace ltt {
namespace {

std::shared_ptr<const Domain> PacmanOnly(const std::string& name) {
  return name == "pacman" ? std::make_shared<PacmanDomain>() : nullptr;
}

Policy ParsePolicy(const std::string& text, const std::string& source,
                   const std::optional<std::string>& features = {}) {
  return ltt::ParsePolicy(text, source, features, PacmanOnly);
}

Policy ReadPolicy(const std::string& path, const std::optional<std::string>& features = {}) {
  return ltt::ReadPolicy(path, features, PacmanOnly);
}

Policy Example() {
  Policy p;
  p.features = "custom";
  p.algorithm = "q";
  p.params.lambda = 0.0;
  p.params.gamma = 0.6;
  p.rho = 0.125;
  p.episodes = 1000;
  p.seed = 18446744073709551615ULL;
  p.command = "ltt train --learner q --features custom --episodes 1000";
  p.bias = 2088.218137510959;
  p.weights = {0.1, -1e-300, 3.0000000000000004, 12345.678, 0.0, 1.0 / 3.0, -7.5};
  return p;
}

std::string ErrorOf(const std::string& text, const std::optional<std::string>& features = {}) {
  try {
    ParsePolicy(text, "p.policy", features);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PolicyFileTest, RoundTripIsExact) {
  const Policy p = Example();
  const Policy back = ParsePolicy(FormatPolicy(p), "mem");
  EXPECT_EQ(back.features, p.features);
  EXPECT_EQ(back.algorithm, p.algorithm);
  EXPECT_EQ(back.params.gamma, p.params.gamma);
  EXPECT_EQ(back.params.lambda, p.params.lambda);
  EXPECT_EQ(back.rho, p.rho);
  EXPECT_EQ(back.episodes, p.episodes);
  EXPECT_EQ(back.seed, p.seed);
  EXPECT_EQ(back.command, p.command);
  EXPECT_EQ(back.bias, p.bias);
  EXPECT_EQ(back.weights, p.weights);
  EXPECT_FALSE(back.plain_format);
  EXPECT_EQ(FormatPolicy(back), FormatPolicy(p));
}

TEST(PolicyFileTest, WriteLeavesNoTemporaryAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "ltt_policy_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.policy").string();
  WritePolicy(path, Example());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(ReadPolicy(path, "custom").weights, Example().weights);
  EXPECT_THROW(WritePolicy((dir / "missing" / "b.policy").string(), Example()), Error);
  std::filesystem::remove_all(dir);
}

TEST(PolicyFileTest, PlainReferenceFormat) {
  const Policy p = ParsePolicy("1.5\n0.1\n0.2\n0.3\n0.4\n0.5\n0.6\n0.7\n", "plain");
  EXPECT_TRUE(p.plain_format);
  EXPECT_EQ(p.features, "custom");
  EXPECT_EQ(p.bias, 1.5);
  EXPECT_EQ(p.weights.size(), 7u);
  EXPECT_EQ(ErrorOf("1\n2\n3\n"),
            "p.policy:3: 2 weights after the bias: expected 7 (custom) or 16 (depth)");
  EXPECT_EQ(ErrorOf("1\n2\nnan\n"), "p.policy:3: weight 'nan' is not finite");
  EXPECT_EQ(ErrorOf("1\n2\nabc\n"),
            "p.policy:3: weight 'abc' is not a number (expected a decimal number (such as 5, "
            "-0.25 or 1e-4))");
  EXPECT_NE(ErrorOf("1\n2\n0x1p3\n").find("p.policy:3: weight '0x1p3' is not a number"),
            std::string::npos);
}

TEST(PolicyFileTest, ReferenceTeacherPolicies) {
  EXPECT_EQ(ReadPolicy(testing::ReferenceFile("teacher-policies/customQ.txt")).features, "custom");
  EXPECT_EQ(ReadPolicy(testing::ReferenceFile("teacher-policies/customS.txt")).features, "custom");
  EXPECT_EQ(ReadPolicy(testing::ReferenceFile("teacher-policies/depthQ.txt")).features, "depth");
  EXPECT_EQ(ReadPolicy(testing::ReferenceFile("teacher-policies/depthS.txt")).weights.size(), 16u);
  EXPECT_THROW(ReadPolicy(testing::ReferenceFile("teacher-policies/depthQ.txt"), "custom"), Error);
}

TEST(PolicyFileTest, MalformedFiles) {
  const std::string good = FormatPolicy(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // truncated: the last weights and the end line are missing
  EXPECT_NE(ErrorOf(good.substr(0, good.find("12345.678"))).find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf(good.substr(0, good.rfind("end"))).find("no 'end' line"), std::string::npos);
  EXPECT_EQ(ErrorOf(replace("12345.678", "inf")), "p.policy:18: weight 4 'inf' is not finite");
  EXPECT_EQ(ErrorOf(replace("features custom", "features pixels")),
            "p.policy:2: features 'pixels': expected depth or custom");
  EXPECT_NE(ErrorOf(replace("weights 7", "weights 6")).find("unknown key '-7.5'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("ltt-policy 1", "ltt-policy 9")).find("expected 'ltt-policy 1'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("seed 18446744073709551615", "seed -4")).find("seed '-4'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("rho 0.125", "colour blue")).find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(good, std::string("depth")),
            "p.policy:1: policy is for feature set 'custom', expected 'depth'");
  EXPECT_NE(ErrorOf(replace("alpha 0.001", "alpha 7")).find("alpha"), std::string::npos);
  EXPECT_EQ(ErrorOf(""), "p.policy:1: empty policy file");
}

TEST(PolicyFileTest, DuplicateKeysAndHugeOrLooseNumbersAreRefused) {
  const std::string good = FormatPolicy(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // a key given twice: the second line is named, with the first
  EXPECT_EQ(ErrorOf(replace("rho 0.125\n", "rho 0.125\nalpha 0.5\n")),
            "p.policy:10: 'alpha' given twice (first on line 4): expected each key once");
  EXPECT_NE(ErrorOf(replace("bias ", "bias 1\nbias ")).find("'bias' given twice"),
            std::string::npos);
  // 1e308 reads as a double, but any Q-value over it is inf or nan
  EXPECT_EQ(ErrorOf(replace("12345.678", "1e308")),
            "p.policy:18: weight 4 '1e308' is out of range: expected a magnitude of at most 1e100 "
            "(larger ones overflow the Q-values)");
  EXPECT_NE(ErrorOf(replace("bias 2088.218137510959", "bias -1e200"))
                .find("bias '-1e200' is out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("12345.678", "1e999")).find("weight 4 '1e999' is out of range"),
            std::string::npos);
  EXPECT_NE(ErrorOf("1e308\n0\n0\n0\n0\n0\n0\n0\n").find("p.policy:1: weight '1e308'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("12345.678", "0x1p3")).find("weight 4 '0x1p3' is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("gamma 0.59999999999999998", "gamma 0x1p-1"))
                .find("gamma '0x1p-1' is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(replace("seed 18446744073709551615", "seed +5")).find("seed '+5'"),
            std::string::npos);
  EXPECT_EQ(ParsePolicy(replace("12345.678", "1e100"), "p").weights[3], 1e100);
}

}  // namespace
}  // namespace ltt
