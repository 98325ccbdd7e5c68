// The runners' order within a stage: the costliest jobs first, equal ones in plan order.
#include "ltt/run/job_cost.h"

#include <gtest/gtest.h>

#include <string>

#include "run_test_util.h"

namespace ltt {
namespace {

using testing::LoadText;
using testing::TempDir;

std::string CostText() {
  return "[experiment]\nname = \"cost\"\nseed = 3\ntrials = 2\n"
         "[protocol]\nepisodes = 20\neval_every = 10\neval_games = 3\n"
         "[[acting]]\nname = \"short\"\nepisodes = 10\n"
         "[[acting]]\nname = \"long\"\nepisodes = 40\n"
         "[[arm]]\nname = \"depth\"\nstudent = \"sarsa:depth\"\n"
         "[[arm]]\nname = \"custom\"\nstudent = \"sarsa:custom\"\n"
         "[[arm]]\nname = \"taught\"\nstudent = \"sarsa:custom\"\nteacher = \"early\"\n"
         "acting = \"short\"\n";
}

TEST(JobCostTest, CostliestJobsOfAStageComeFirstAndTiesKeepPlanOrder) {
  const TempDir dir;
  const ExperimentConfig config = LoadText(dir, CostText());
  const std::vector<Job> plan = PlanJobs(config);
  std::vector<std::size_t> acting, trials;
  for (std::size_t i = 0; i < plan.size(); ++i)
    (plan[i].kind == JobKind::kActing ? acting : trials).push_back(i);
  CostliestFirst(config, plan, acting);
  ASSERT_EQ(acting.size(), 2u);
  EXPECT_EQ(plan[acting[0]].arm, "acting/long");
  CostliestFirst(config, plan, trials);
  ASSERT_EQ(trials.size(), 6u);
  // a taught custom student, then the custom one, then the depth one; trials in index order
  const char* arms[] = {"taught", "taught", "custom", "custom", "depth", "depth"};
  for (std::size_t k = 0; k < trials.size(); ++k) {
    EXPECT_EQ(plan[trials[k]].arm, arms[k]) << k;
    EXPECT_EQ(plan[trials[k]].trial, static_cast<int>(k % 2)) << k;
  }
}

TEST(JobCostTest, AGivenPolicyCostsOnlyItsEvaluation) {
  const TempDir dir;
  ExperimentConfig config = LoadText(dir, CostText());
  config.acting[0].file = "given.policy";
  const Job trained{JobKind::kActing, "acting/long", 0, 0, 1};
  const Job given{JobKind::kActing, "acting/short", 0, 0, 0};
  EXPECT_GT(ExpectedCost(config, trained), ExpectedCost(config, given));
}

// A Q-Teaching session ends when the budget is spent, a Zimmer session spans the student's
// whole run: at the same sessions, horizon and span, Zimmer's training is the costlier job
// (measured at full size: 325-381 s against 5-22 s).
TEST(JobCostTest, AZimmerTeacherCostsMoreThanAQTeachingOneOfTheSameSize) {
  const TempDir dir;
  std::string text = CostText();
  for (const char* kind : {"qteach-off", "zimmer"})
    text += std::string("[[teacher]]\nname = \"") + kind + "\"\nkind = \"" + kind +
            "\"\nacting = \"short\"\nsessions = 10\nhorizon = 300\nspan = 300\n"
            "candidates = 1\nvalidation_trials = 1\nintention = \"known\"\n";
  const ExperimentConfig config = LoadText(dir, text);
  const Job qteach{JobKind::kTeacher, "teacher/qteach-off", 0, 0, 0};
  const Job zimmer{JobKind::kTeacher, "teacher/zimmer", 0, 0, 1};
  EXPECT_GT(ExpectedCost(config, zimmer), 10 * ExpectedCost(config, qteach));
}

}  // namespace
}  // namespace ltt
