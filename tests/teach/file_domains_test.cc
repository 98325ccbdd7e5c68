// Policy and teacher files and their domains: the readers know no domain; Pac-Man's rules
// (its views and their sizes, the view of a plain reference file) come from the Pac-Man
// domain, as the file is read when the commands' FileDomains find it, and where the file is
// used otherwise. A file without a domain line is Pac-Man's. What ltt writes is unchanged.
#include <gtest/gtest.h>

#include <string>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "ltt/teach/teacher_file.h"

// its own namespace: a unity build compiles this file with the other tests of its folder
namespace ltt::file_domains_test {
namespace {

const std::string kShipped = std::string(LTT_SOURCE_DIR) + "/data/policies/";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  return s;
}

template <typename Call>
std::string ErrorOf(Call call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FileDomainsTest, FindsTheDomainsWhoseViewsAreFixed) {
  const FileDomainLookup domains = FileDomains();
  ASSERT_NE(domains("pacman"), nullptr);
  EXPECT_EQ(domains("pacman")->name(), "pacman");
  // their views depend on their parameters: checked where the file is used
  EXPECT_EQ(domains("mountain-car"), nullptr);
  EXPECT_EQ(domains("gridworld"), nullptr);
  EXPECT_EQ(domains("no-such-domain"), nullptr);
}

TEST(FileDomainsTest, PacmanNamesThePlainFilesViews) {
  const auto pacman = MakeDomain("pacman");
  EXPECT_EQ(pacman->PlainFileView(7), "custom");
  EXPECT_EQ(pacman->PlainFileView(16), "depth");
  EXPECT_EQ(pacman->PlainFileView(8), "");
  EXPECT_EQ(MakeDomain("gridworld")->PlainFileView(400), "");  // no plain files there
  const std::string plain = "1.5\n0.1\n0.2\n0.3\n0.4\n0.5\n0.6\n0.7\n";
  EXPECT_EQ(ParsePolicy(plain, "plain", {}, FileDomains()).features, "custom");
  EXPECT_EQ(ParsePolicy(plain, "plain", {}, FileDomains()).domain, "pacman");
  // only the domain knows a plain file's view
  EXPECT_EQ(ErrorOf([&] { ParsePolicy(plain, "plain"); }),
            "plain:8: a plain policy file names no view, and the pacman domain that would name "
            "it from the weight count is not known here");
  EXPECT_EQ(ErrorOf([&] { ParsePolicy("1\n2\n", "p.policy", {}, FileDomains()); }),
            "p.policy:2: 1 weights after the bias: expected 7 (custom) or 16 (depth)");
}

TEST(FileDomainsTest, PacmansViewsAndSizesAreTheDomainsToCheck) {
  const std::string good = ReadTextFile(kShipped + "acting-custom-q.policy", "policy");
  const std::string pixels = Replace(good, "features custom", "features pixels");
  // the reader alone reads the format; the file has no domain line, so it is Pac-Man's
  const Policy read = ParsePolicy(pixels, "x.policy");
  EXPECT_EQ(read.domain, "pacman");
  const auto pacman = MakeDomain("pacman");
  EXPECT_EQ(ErrorOf([&] { CheckPolicyFits(*pacman, read, "x.policy"); }),
            "x.policy: its feature view 'pixels' is not one of pacman's (depth or custom)");
  // with the domain at hand, as the commands read, the error names the line
  EXPECT_EQ(ErrorOf([&] { ParsePolicy(pixels, "x.policy", {}, FileDomains()); }),
            "x.policy:2: features 'pixels': expected depth or custom");
  const std::string depth = Replace(good, "features custom", "features depth");
  EXPECT_NE(ErrorOf([&] {
              ParsePolicy(depth, "x.policy", {}, FileDomains());
            }).find("7 weights for feature set 'depth', expected 16"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { CheckPolicyFits(*pacman, ParsePolicy(depth, "x.policy"), "x.policy"); }),
            "x.policy: 7 weights, view depth of pacman has 16 features");
  // a domain whose views wait for its parameters is checked where the policy is used
  const std::string grid = Replace(depth, "ltt-policy 1\n", "ltt-policy 1\ndomain gridworld\n");
  EXPECT_EQ(ParsePolicy(grid, "g.policy", {}, FileDomains()).weights.size(), 7u);
  EXPECT_NE(ErrorOf([&] {
              CheckPolicyFits(*MakeDomain("gridworld"), ParsePolicy(grid, "g.policy"), "g.policy");
            }).find("g.policy: its feature view 'depth' is not one of gridworld's"),
            std::string::npos);
}

TEST(FileDomainsTest, TeacherFilesActingSizeIsCheckedAgainstTheDomainsView) {
  const std::string good = ReadTextFile(
      std::string(LTT_SOURCE_DIR) + "/fuzz/corpus/fuzz_teacher_file/qteach-off.teacher",
      "teacher file");
  const std::string depth = Replace(good, "acting-features custom", "acting-features depth");
  const TeacherFile file = ParseTeacherFile(depth, "t.teacher");  // the reader knows no views
  EXPECT_EQ(file.domain, "pacman");
  const Policy acting = ReadPolicy(kShipped + "acting-custom-q.policy");
  EXPECT_EQ(
      ErrorOf([&] { CheckTeacherFileFits(*MakeDomain("pacman"), file, acting, "t.teacher"); }),
      "t.teacher: acting-size 7 does not match acting-features depth (16 features)");
  EXPECT_EQ(ErrorOf([&] {
              CheckTeacherFileFits(*MakeDomain("pacman"), ParseTeacherFile(good, "t"), acting, "t");
            }),
            "no error");
}

TEST(FileDomainsTest, WhatLttWroteIsWrittenByteForByte) {
  // the acting policy ltt trained (the paper's carries the reference's weights as printed)
  const std::string policy = ReadTextFile(kShipped + "acting-custom-q.policy", "policy");
  EXPECT_EQ(FormatPolicy(ParsePolicy(policy, "acting", {}, FileDomains())), policy);
  for (const char* name : {"qteach-off", "qteach-on-known", "zimmer-known"}) {
    const std::string text = ReadTextFile(
        std::string(LTT_SOURCE_DIR) + "/fuzz/corpus/fuzz_teacher_file/" + name + ".teacher",
        "teacher file");
    // these files predate the budget-finish line, which is written since
    const std::string now = Replace(text, "seed 1\n", "budget-finish 0\nseed 1\n");
    EXPECT_EQ(FormatTeacherFile(ParseTeacherFile(text, name)), now) << name;
  }
}

}  // namespace
}  // namespace ltt::file_domains_test
