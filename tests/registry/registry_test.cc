#include "ltt/registry/registry.h"

#include <gtest/gtest.h>

#include <set>

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/registry/student_spec.h"
#include "ltt/registry/teacher_spec.h"

namespace ltt {
namespace {

std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RegistryTest, NamesAreUniqueAndEveryEntryIsComplete) {
  std::set<std::string> seen;
  for (const auto& d : DomainEntries()) {
    EXPECT_TRUE(seen.insert("domain/" + d.name).second) << d.name;
    EXPECT_FALSE(d.summary.empty());
    ASSERT_TRUE(d.make) << d.name;
    const auto domain = d.make(ParamValues(&d.params, {}));
    EXPECT_EQ(domain->name(), d.name);
    EXPECT_NE(domain->FindView(domain->default_view()), nullptr) << d.name;
    EXPECT_GT(domain->episode_limit(), 0);
    for (const ViewInfo& v : domain->views()) EXPECT_GT(v.features, 0) << d.name << "/" << v.name;
  }
  for (const auto& t : TeacherEntries()) {
    EXPECT_TRUE(seen.insert("teacher/" + t.name).second) << t.name;
    EXPECT_FALSE(t.summary.empty());
    EXPECT_TRUE(t.make) << t.name;
    for (const ParamSpec& p : t.params)
      if (p.kind != ParamSpec::Kind::kText) {
        EXPECT_GE(p.fallback, p.lo) << t.name << "." << p.key;
        EXPECT_LE(p.fallback, p.hi) << t.name << "." << p.key;
      }
  }
  for (const auto& l : LearnerEntries()) EXPECT_TRUE(seen.insert("learner/" + l.name).second);
}

TEST(RegistryTest, TheListNamesEverythingRegistered) {
  const std::string list = DescribeRegistry();
  for (const auto& n : DomainNames()) EXPECT_NE(list.find("  " + n + ": "), std::string::npos);
  for (const auto& n : TeacherNames()) EXPECT_NE(list.find("  " + n + ": "), std::string::npos);
  for (const auto& n : LearnerNames()) EXPECT_NE(list.find("  " + n + ": "), std::string::npos);
  EXPECT_NE(list.find("view tiles (6936 sparse features"), std::string::npos);
}

// A learning algorithm's entry is the one place of its name, factory and defaults: what
// MakeLearner builds, LearnerParams::Defaults returns and `ltt list` prints.
TEST(RegistryTest, LearnerEntriesCarryTheirFactoryAndDefaults) {
  EXPECT_EQ(LearnerNames(), (std::vector<std::string>{"sarsa", "q", "r"}));
  EXPECT_EQ(LearnerParams::Defaults("sarsa").lambda, 0.9);
  EXPECT_EQ(LearnerParams::Defaults("q").lambda, 0.7);
  EXPECT_EQ(LearnerParams::Defaults("r").lambda, 0.0);
  for (const LearnerEntry& l : LearnerEntries()) {
    EXPECT_FALSE(l.summary.empty()) << l.name;
    const auto learner = MakeLearner(l.name, 3, l.defaults);
    EXPECT_EQ(learner->algorithm(), l.name);
    EXPECT_EQ(learner->params().lambda, l.defaults.lambda) << l.name;
  }
  EXPECT_NE(DescribeRegistry().find("  q: Watkins Q(lambda), linear: traces cut after "
                                    "exploratory moves\n      defaults alpha=0.001 "
                                    "epsilon=0.05 gamma=0.999 lambda=0.7 beta=0.0001\n"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([] { MakeLearner("sarsaa", 3, LearnerParams{}); }),
            "learner: unknown learner 'sarsaa' (expected one of sarsa, q or r); did you mean "
            "'sarsa'?");
  EXPECT_EQ(ErrorOf([] { LearnerParams::Defaults("td"); }),
            "learner: unknown learner 'td' (expected one of sarsa, q or r)");
}

TEST(RegistryTest, BadDomainsNameTheKnownOnes) {
  EXPECT_EQ(ErrorOf([] { MakeDomain("mountian-car"); }),
            "domain 'mountian-car': unknown domain 'mountian-car' (expected one of " +
                NameList(DomainNames()) + "); did you mean 'mountain-car'?");
  EXPECT_EQ(ErrorOf([] { MakeDomain("pacman:rules=easy"); }),
            "domain 'pacman:rules=easy': rules=easy: expected paper or human-study");
  EXPECT_EQ(ErrorOf([] { MakeDomain("mountain-car:tiling_seed=-1"); }),
            "domain 'mountain-car:tiling_seed=-1': tiling_seed=-1: expected a whole number in "
            "0..1e+15");
  EXPECT_EQ(MakeDomain("mountain-car:tiling_seed=4")->name(), "mountain-car");
}

TEST(RegistryTest, StudentsTakeTheDomainsViewsAndDefaults) {
  const auto mc = MakeDomain("mountain-car");
  const StudentSpec s = StudentSpec::Parse("sarsa:tiles", *mc);
  EXPECT_DOUBLE_EQ(s.params.alpha, 0.01);  // 0.08 over 8 tilings
  EXPECT_DOUBLE_EQ(s.params.gamma, 1.0);
  EXPECT_FALSE(s.form.bias);
  EXPECT_DOUBLE_EQ(s.form.initial_weight, -250.0 / 8);
  EXPECT_EQ(ErrorOf([&] { StudentSpec::Parse("sarsa:depth", *mc); }),
            "student 'sarsa:depth': features 'depth': expected tiles (the views of "
            "mountain-car)");
  const StudentSpec pacman = StudentSpec::Parse("q:custom", *MakeDomain("pacman"));
  EXPECT_DOUBLE_EQ(pacman.params.alpha, 0.001);
  EXPECT_TRUE(pacman.form.bias);
}

TEST(RegistryTest, TeacherSpecsCarryTheirEntry) {
  const TeacherSpec s = ParseTeacherSpec("mistake:t=20");
  ASSERT_NE(s.entry, nullptr);
  EXPECT_TRUE(s.needs_intention());
  EXPECT_FALSE(s.learned());
  EXPECT_DOUBLE_EQ(s.values.Number("t"), 20);
  EXPECT_DOUBLE_EQ(s.values.Number("decay_gamma"), 0.9);  // the default
  EXPECT_TRUE(ParseTeacherSpec("zimmer").learned());
  EXPECT_TRUE(ParseTeacherSpec("joint:ask=5,t=10").entry != nullptr);
}

}  // namespace
}  // namespace ltt
