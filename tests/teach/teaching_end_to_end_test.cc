// Short end-to-end checks with the shipped acting policy: advice raises a depth-feature
// student's early score, runs are deterministic, and heuristics spend as expected.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"

namespace ltt {
namespace {

const Policy& Acting() {
  static const Policy p =
      ReadPolicy(std::string(LTT_SOURCE_DIR) + "/data/policies/acting-custom-q.policy", "custom");
  return p;
}

TrialSpec Config(const std::string& teacher, int episodes) {
  TrialSpec c;
  c.domain = MakeDomain("pacman");
  c.student = StudentSpec::Parse("sarsa:depth", *c.domain);
  c.teacher = teacher;
  c.acting = &Acting();
  c.protocol.episodes = episodes;
  c.protocol.eval_every = 0;
  return c;
}

TEST(TeachingEndToEndTest, ImportanceAdvisingRaisesEarlyScores) {
  double advised = 0, alone = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    // t = 100: with the shipped acting policy, gaps above 200 are rare in the first episodes
    advised += RunTrial(Config("importance:t=100", 20), seed).mean_training_score;
    alone += RunTrial(Config("none", 20), seed).mean_training_score;
  }
  EXPECT_GT(advised, alone * 1.5) << "advised " << advised / 3 << " alone " << alone / 3;
}

TEST(TeachingEndToEndTest, SameSeedSameRun) {
  const TeachingTrialResult a = RunTrial(Config("every:n=4", 15), 9);
  const TeachingTrialResult b = RunTrial(Config("every:n=4", 15), 9);
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].score, b.episodes[i].score);
    EXPECT_EQ(a.episodes[i].advice, b.episodes[i].advice);
  }
  EXPECT_EQ(a.advice_used, b.advice_used);
}

TEST(TeachingEndToEndTest, EarlyAdvisingSpendsTheBudgetFirst) {
  TrialSpec c = Config("early", 10);
  c.budget = 300;
  const TeachingTrialResult r = RunTrial(c, 4);
  EXPECT_EQ(r.advice_used, 300);
  ASSERT_TRUE(r.budget_finish_episode.has_value());
  int seen = 0;
  for (const EpisodeStats& e : r.episodes) {
    if (seen < 300) {
      EXPECT_EQ(e.advice, std::min(e.length, 300 - seen));
    }
    seen += e.advice;
  }
}

TEST(TeachingEndToEndTest, CurveAndAverageScore) {
  TrialSpec c = Config("none", 20);
  c.protocol.eval_every = 10;
  c.protocol.eval_games = 5;
  const TeachingTrialResult r = RunTrial(c, 2);
  ASSERT_EQ(r.curve.size(), 3u);
  EXPECT_EQ(r.curve[2].episodes, 20);
  EXPECT_DOUBLE_EQ(r.average_score, (r.curve[1].mean_score + r.curve[2].mean_score) / 2);
}

TEST(TeachingEndToEndTest, RefusesBadConfigurations) {
  TrialSpec c = Config("mistake:t=100", 2);
  EXPECT_THROW(RunTrial(c, 1), Error);  // intention unknown
  c.intention = Intention::kKnown;
  EXPECT_NO_THROW(RunTrial(c, 1));
  TrialSpec no_policy = Config("early", 2);
  no_policy.acting = nullptr;
  EXPECT_THROW(RunTrial(no_policy, 1), Error);
}

// `ltt gaps`: recording the acting policy's gaps changes nothing about the run, and records
// one gap per training decision, also without a teacher and once the budget is spent.
TEST(TeachingEndToEndTest, GapsAreRecordedAtEveryTrainingDecisionWithoutChangingTheRun) {
  for (const std::string teacher : {"none", "early", "importance:t=100"}) {
    TrialSpec c = Config(teacher, 6);
    c.budget = 150;
    c.protocol.eval_every = 3;  // test episodes record nothing
    c.protocol.eval_games = 2;
    const TeachingTrialResult plain = RunTrial(c, 5);
    std::vector<double> gaps;
    c.gaps = &gaps;
    const TeachingTrialResult recorded = RunTrial(c, 5);
    ASSERT_EQ(plain.episodes.size(), recorded.episodes.size()) << teacher;
    long decisions = 0;
    for (std::size_t e = 0; e < plain.episodes.size(); ++e) {
      EXPECT_EQ(plain.episodes[e].score, recorded.episodes[e].score) << teacher << " " << e;
      EXPECT_EQ(plain.episodes[e].advice, recorded.episodes[e].advice) << teacher << " " << e;
      decisions += plain.episodes[e].length;
    }
    EXPECT_EQ(plain.curve.size(), recorded.curve.size());
    EXPECT_EQ(static_cast<long>(gaps.size()), decisions) << teacher;
    for (double g : gaps) EXPECT_GE(g, 0.0);
  }
  TrialSpec no_policy = Config("none", 1);
  no_policy.acting = nullptr;
  std::vector<double> gaps;
  no_policy.gaps = &gaps;
  EXPECT_THROW(RunTrial(no_policy, 1), Error);
}

}  // namespace
}  // namespace ltt
