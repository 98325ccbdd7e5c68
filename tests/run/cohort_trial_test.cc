// Several students taught side by side: a cohort of one is the single-student trial bit
// for bit; each student of a cohort learns from its own seeds; budgets per student or shared
// are never exceeded; the same seed gives the same cohort; bad configs are refused.
#include "ltt/run/cohort_trial.h"

#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "train_acting.h"

namespace ltt {
namespace {

TrialSpec Config(const std::shared_ptr<const Domain>& domain, const Policy& acting,
                 const std::string& teacher, int budget) {
  TrialSpec c;
  c.domain = domain;
  c.student = StudentSpec::Parse("sarsa:" + domain->default_view(), *domain);
  c.teacher = teacher;
  c.acting = &acting;
  c.budget = budget;
  c.protocol.episodes = 4;
  c.protocol.eval_every = 2;
  c.protocol.eval_games = 2;
  return c;
}

void ExpectSameStudent(const TeachingTrialResult& a, const TeachingTrialResult& b) {
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t i = 0; i < a.curve.size(); ++i) {
    EXPECT_EQ(a.curve[i].episodes, b.curve[i].episodes);
    EXPECT_EQ(a.curve[i].mean_score, b.curve[i].mean_score);
    EXPECT_EQ(a.curve[i].sd_score, b.curve[i].sd_score);
  }
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].score, b.episodes[i].score);
    EXPECT_EQ(a.episodes[i].length, b.episodes[i].length);
    EXPECT_EQ(a.episodes[i].advice, b.episodes[i].advice);
  }
  EXPECT_EQ(a.advice_used, b.advice_used);
  EXPECT_EQ(a.budget_finish_episode, b.budget_finish_episode);
  EXPECT_EQ(a.average_score, b.average_score);
  EXPECT_EQ(a.mean_training_score, b.mean_training_score);
}

TEST(CohortTrialTest, ACohortOfOneIsTheTrialBitForBit) {
  for (const char* name : {"pacman", "mountain-car", "gridworld"}) {
    const std::shared_ptr<const Domain> domain = MakeDomain(name);
    const Policy acting = examples::TrainActing(*domain, domain->default_view(), 5, 3);
    for (const char* teacher : {"none", "early", "importance:t=0.5"}) {
      SCOPED_TRACE(std::string(name) + " / " + teacher);
      const TrialSpec c = Config(domain, acting, teacher, 30);
      const TeachingTrialResult single = RunTrial(c, 17);
      for (BudgetSharing sharing : {BudgetSharing::kEach, BudgetSharing::kShared}) {
        const CohortResult cohort = RunCohortTrial(c, 1, sharing, 17);
        ASSERT_EQ(cohort.students.size(), 1u);
        ExpectSameStudent(cohort.students[0], single);
        EXPECT_EQ(cohort.advice_used, single.advice_used);
      }
    }
  }
}

TEST(CohortTrialTest, BudgetsPerStudentOrSharedAreNeverExceeded) {
  const std::shared_ptr<const Domain> domain = MakeDomain("mountain-car");
  const Policy acting = examples::TrainActing(*domain, domain->default_view(), 5, 3);
  const TrialSpec c = Config(domain, acting, "early", 25);
  const CohortResult each = RunCohortTrial(c, 4, BudgetSharing::kEach, 3);
  ASSERT_EQ(each.students.size(), 4u);
  for (const TeachingTrialResult& s : each.students) EXPECT_EQ(s.advice_used, 25);
  EXPECT_EQ(each.advice_used, 100);
  EXPECT_FALSE(each.shared_finish_episode);
  const CohortResult shared = RunCohortTrial(c, 4, BudgetSharing::kShared, 3);
  EXPECT_EQ(shared.advice_used, 25);
  // the students decide in turn, so Early Advising's shared budget goes to all four
  for (const TeachingTrialResult& s : shared.students) {
    EXPECT_GE(s.advice_used, 6);
    EXPECT_LE(s.advice_used, 7);
  }
  EXPECT_EQ(shared.shared_finish_episode, 1);
}

TEST(CohortTrialTest, StudentsHaveTheirOwnSeedsAndTheSameSeedGivesTheSameCohort) {
  const std::shared_ptr<const Domain> domain = MakeDomain("pacman");
  const Policy acting = examples::TrainActing(*domain, domain->default_view(), 5, 3);
  const TrialSpec c = Config(domain, acting, "importance:t=0.5", 200);
  const CohortResult a = RunCohortTrial(c, 3, BudgetSharing::kShared, 11);
  const CohortResult b = RunCohortTrial(c, 3, BudgetSharing::kShared, 11);
  for (std::size_t i = 0; i < 3; ++i) ExpectSameStudent(a.students[i], b.students[i]);
  EXPECT_NE(a.students[0].episodes[0].score + a.students[0].episodes[1].score,
            a.students[1].episodes[0].score + a.students[1].episodes[1].score);
  EXPECT_LE(a.advice_used, 200);
}

TEST(CohortTrialTest, RefusesBadCohorts) {
  const std::shared_ptr<const Domain> domain = MakeDomain("gridworld");
  const Policy acting = examples::TrainActing(*domain, domain->default_view(), 5, 3);
  TrialSpec c = Config(domain, acting, "early", 10);
  try {
    RunCohortTrial(c, 0, BudgetSharing::kEach, 1);
    ADD_FAILURE() << "a cohort of no students ran";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "students 0: expected 1..1024");
  }
  c.domain = nullptr;
  EXPECT_THROW(RunCohortTrial(c, 2, BudgetSharing::kEach, 1), Error);
  c.domain = domain;
  c.teacher = "mistake";
  try {
    RunCohortTrial(c, 2, BudgetSharing::kEach, 1);
    ADD_FAILURE() << "Mistake Correcting ran without the intention";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intended action"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ltt
