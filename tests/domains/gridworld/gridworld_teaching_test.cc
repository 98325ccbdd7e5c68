// Teaching in the gridworld through the unchanged teaching layer: the exact acting policy
// advises a tabular Sarsa student through AdvisedStudent and RunTeachingTrial, the budget is
// spent exactly, and the advice map (AdviceMapTeacher) counts every piece of advice in the
// cell it was given in.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <unordered_set>

#include "advice_map_study/advice_map_output.h"
#include "advice_map_study/advice_map_study.h"
#include "ltt/core/error.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/domains/gridworld/value_iteration.h"
#include "ltt/domains/gridworld/visit_counting_environment.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/early_advising.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {
namespace {

using L = GridworldLayout;

long Sum(const AdviceCounts& c) { return std::accumulate(c.begin(), c.end(), 0L); }

// Q*'s gap max_a Q - min_a Q in every cell.
std::vector<double> Gaps(double slip) {
  const GridworldOptimum opt = SolveGridworld(slip, 0.95);
  std::vector<double> gaps(L::kCells, 0.0);
  for (int i = 0; i < L::kCells; ++i) {
    const auto b = opt.q.begin() + i * 4;
    gaps[static_cast<std::size_t>(i)] = *std::max_element(b, b + 4) - *std::min_element(b, b + 4);
  }
  return gaps;
}

struct Trial {
  TeachingTrialResult result;
  AdviceCounts counts{};
};

Trial TeachOnce(const std::string& spec, int budget, int episodes, double slip = 0.1) {
  GridworldEnvironment env(slip);
  ActingPolicy acting = MakeGridworldActingPolicy(slip, 0.95);
  auto student = MakeGridworldStudent(env);
  std::unique_ptr<Teacher> inner = MakeTeacher(ParseTeacherSpec(spec));
  AdviceMapTeacher teacher(*inner, env);
  TeachingSetup setup;
  setup.protocol.episodes = episodes;
  setup.protocol.eval_every = 0;
  setup.budget = budget;
  setup.intention_known = inner->needs_intention();
  Trial t;
  t.result = RunTeachingTrial(env, *student, GridworldEnvironment::kTableView, &acting, &teacher,
                              setup, RunSeeds{17});
  t.counts = teacher.counts();
  EXPECT_EQ(teacher.total(), Sum(t.counts));
  EXPECT_EQ(teacher.name(), inner->name());
  return t;
}

TEST(GridworldTeachingTest, EarlyAdvisingSpendsTheBudgetExactlyAndTheMapCountsIt) {
  const Trial t = TeachOnce("early", 50, 20);
  EXPECT_EQ(t.result.advice_used, 50);
  EXPECT_EQ(Sum(t.counts), 50);
  ASSERT_TRUE(t.result.budget_finish_episode.has_value());
  int advised_episodes = 0;
  for (const EpisodeStats& e : t.result.episodes) advised_episodes += e.advice > 0 ? 1 : 0;
  EXPECT_GE(advised_episodes, 2);  // an advised episode takes about 20 steps
  // advice happens where the robot decides: never in a wall, at the goal or the damage
  for (int i = 0; i < L::kCells; ++i) {
    const CellKind k = KindOf(CellAt(i));
    if (k == CellKind::kWall || k == CellKind::kGoal || k == CellKind::kDamage) {
      EXPECT_EQ(t.counts[static_cast<std::size_t>(i)], 0);
    }
  }
  // the first advice is given at the start, in every advised episode
  EXPECT_GE(t.counts[static_cast<std::size_t>(CellIndex(L::kStart))], advised_episodes);
}

// Without slip, advice is executed and the move is deterministic: 18 pieces of Early advice
// walk the optimal route once, one piece per cell, and the first episode scores 83.
TEST(GridworldTeachingTest, WithoutSlipEarlyAdviceTracesTheOptimalRoute) {
  const Trial t = TeachOnce("early", 18, 3, 0.0);
  EXPECT_EQ(t.result.episodes.front().score, 83.0);
  EXPECT_EQ(t.result.episodes.front().advice, 18);
  const ActingPolicy acting = MakeGridworldActingPolicy(0.0, 0.95);
  GridworldEnvironment env(0.0);
  env.Reset(0);
  Observation obs;
  AdviceCounts route{};
  while (!env.terminal()) {
    ++route[static_cast<std::size_t>(CellIndex(env.cell()))];
    env.Observe(0, obs);
    env.Step(acting.Evaluate(obs).best);
  }
  EXPECT_EQ(t.counts, route);
}

TEST(GridworldTeachingTest, ImportanceAdvisesOnlyWhereTheGapExceedsItsThreshold) {
  const Trial t = TeachOnce("importance:t=20", 50, 200);
  EXPECT_EQ(t.result.advice_used, Sum(t.counts));
  EXPECT_GT(t.result.advice_used, 0);
  const std::vector<double> gaps = Gaps(0.1);
  for (int i = 0; i < L::kCells; ++i)
    if (t.counts[static_cast<std::size_t>(i)] > 0) {
      EXPECT_GT(gaps[static_cast<std::size_t>(i)], 20.0) << "cell " << i;
    }
  // a threshold below every gap advises at every decision: the budget goes in full
  EXPECT_EQ(TeachOnce("importance:t=0", 50, 20).result.advice_used, 50);
  EXPECT_EQ(TeachOnce("importance:t=1000", 50, 20).result.advice_used, 0);
}

TEST(GridworldTeachingTest, MistakeCorrectingNeedsTheIntentionAndAdvisesWhereItMatters) {
  GridworldEnvironment env;
  ActingPolicy acting = MakeGridworldActingPolicy();
  auto student = MakeGridworldStudent(env);
  std::unique_ptr<Teacher> inner = MakeTeacher(ParseTeacherSpec("mistake:t=20"));
  AdviceMapTeacher teacher(*inner, env);
  EXPECT_TRUE(teacher.needs_intention());
  TeachingSetup setup;
  setup.protocol.episodes = 5;
  EXPECT_THROW(RunTeachingTrial(env, *student, 0, &acting, &teacher, setup, RunSeeds{1}), Error);

  const Trial t = TeachOnce("mistake:t=20", 50, 200);
  EXPECT_EQ(t.result.advice_used, Sum(t.counts));
  const std::vector<double> gaps = Gaps(0.1);
  for (int i = 0; i < L::kCells; ++i)
    if (t.counts[static_cast<std::size_t>(i)] > 0) {
      EXPECT_GT(gaps[static_cast<std::size_t>(i)], 20.0) << "cell " << i;
    }
}

AdviceMapSetup SmallStudy() {
  AdviceMapSetup s;
  s.trials = 3;
  s.protocol = {.episodes = 60, .eval_every = 20, .eval_games = 5};
  s.budget = 50;
  return s;
}

TEST(GridworldTeachingTest, TheStudySumsItsTrials) {
  const AdviceMapResult early = RunAdviceMap("early", SmallStudy());
  EXPECT_EQ(early.teacher, "early");
  EXPECT_EQ(early.trials, 3);
  EXPECT_EQ(early.advice_used, 150);
  EXPECT_EQ(Sum(early.counts), 150);
  ASSERT_EQ(early.mean_curve.size(), 4u);  // before training, after 20, 40 and 60 episodes
  EXPECT_EQ(early.mean_curve.back().episodes, 60);
  EXPECT_EQ(early.trial_scores.size(), 3u);
  EXPECT_EQ(early.trial_advice, (std::vector<int>{50, 50, 50}));
  ASSERT_EQ(early.trial_budget_finish.size(), 3u);
  for (int f : early.trial_budget_finish) EXPECT_TRUE(f >= 1 && f <= 5);  // about 20 steps each
  ASSERT_EQ(early.trial_damaged.size(), 3u);
  for (int d : early.trial_damaged) EXPECT_TRUE(d >= 0 && d <= 60);
  ASSERT_EQ(early.damaged_by_episode.size(), 60u);
  EXPECT_EQ(std::accumulate(early.damaged_by_episode.begin(), early.damaged_by_episode.end(), 0),
            std::accumulate(early.trial_damaged.begin(), early.trial_damaged.end(), 0));
  // every piece of advice was given at one of the student's training decisions
  for (std::size_t c = 0; c < early.visits.size(); ++c) EXPECT_GE(early.visits[c], early.counts[c]);
  EXPECT_GT(Sum(early.visits), 3 * 60 * 18 - 1);  // no episode is shorter than 18 steps
  // trial seeds are fixed: the same study gives the same numbers
  const AdviceMapResult again = RunAdviceMap("early", SmallStudy());
  EXPECT_EQ(again.counts, early.counts);
  EXPECT_EQ(again.trial_scores, early.trial_scores);
  // the same untrained student is evaluated first under every teacher
  const AdviceMapResult none = RunAdviceMap("none", SmallStudy());
  EXPECT_EQ(none.advice_used, 0);
  EXPECT_EQ(Sum(none.counts), 0);
  EXPECT_EQ(none.mean_curve.front().mean_score, early.mean_curve.front().mean_score);
  EXPECT_THROW(RunAdviceMap("nonsense", SmallStudy()), Error);
  AdviceMapSetup bad = SmallStudy();
  bad.trials = 0;
  EXPECT_THROW(RunAdviceMap("early", bad), Error);
}

// Only the episodes with the given seeds are counted: a trial's training decisions, not its
// evaluation games.
TEST(GridworldTeachingTest, VisitsCountTheTrainingDecisions) {
  GridworldEnvironment env;
  VisitCountingEnvironment counted(env);
  const RunSeeds seeds{23};
  std::unordered_set<std::uint64_t> training;
  for (int e = 0; e < 30; ++e) training.insert(seeds.TrainingEpisode(e));
  counted.CountOnlySeeds(training);
  EXPECT_EQ(counted.ViewSize(counted.ViewIndex("table")), 400);
  auto student = MakeGridworldStudent(env);
  TeachingSetup setup;
  setup.protocol = {.episodes = 30, .eval_every = 10, .eval_games = 5};
  const TeachingTrialResult r =
      RunTeachingTrial(counted, *student, 0, nullptr, nullptr, setup, seeds);
  long steps = 0;
  for (const EpisodeStats& e : r.episodes) steps += e.length;
  EXPECT_EQ(Sum(counted.visits()), steps);
  EXPECT_EQ(r.curve.size(), 4u);  // the evaluation games ran, uncounted
  EXPECT_GT(counted.visits()[static_cast<std::size_t>(CellIndex(L::kStart))], 0);
}

// The counting decorator is the gridworld in every other respect: its states save and load,
// and an episode it loads is counted by the same seed rule as one it resets.
TEST(GridworldTeachingTest, TheCountingEnvironmentPassesTheRestThrough) {
  GridworldEnvironment env;
  VisitCountingEnvironment counted(env);
  counted.CountOnlySeeds({7});
  counted.Reset(7);
  counted.Step(1);
  const std::string state = counted.SaveState();
  EXPECT_EQ(state, env.SaveState());
  EXPECT_EQ(counted.DescribeState(), env.DescribeState());
  EXPECT_EQ(counted.FeatureName(0, 3), env.FeatureName(0, 3));
  EXPECT_EQ(counted.truncated(), env.truncated());
  const long before = Sum(counted.visits());
  counted.LoadState(state, 8);  // not a counted seed
  counted.Step(1);
  EXPECT_EQ(Sum(counted.visits()), before);
  counted.LoadState(state, 7);
  EXPECT_EQ(counted.SaveState(), state);
  counted.Step(1);
  EXPECT_EQ(Sum(counted.visits()), before + 1);
}

// The returns of the three ways an episode ends never overlap.
TEST(GridworldTeachingTest, DamageIsToldByTheReturn) {
  GridworldEnvironment env;
  Rng actions(9);
  int damaged = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    env.Reset(seed);
    while (!env.terminal()) env.Step(static_cast<int>(actions.Below(4)));
    EXPECT_EQ(EndedInDamage(env.episode_return()), env.cell() == L::kDamage);
    damaged += env.cell() == L::kDamage ? 1 : 0;
  }
  EXPECT_GT(damaged, 0);
}

TEST(GridworldTeachingTest, TheOutputs) {
  AdviceMapResult r;
  r.teacher = "importance:t=20,spacing=2";
  r.trials = 2;
  r.counts[static_cast<std::size_t>(CellIndex({5, 5}))] = 7;
  r.counts[static_cast<std::size_t>(CellIndex(L::kStart))] = 3;
  r.advice_used = 10;
  r.visits[static_cast<std::size_t>(CellIndex({5, 5}))] = 12;
  r.mean_curve = {{0, -50.0, 1.5}, {10, 20.0, 0.0}};
  const std::string csv = AdviceMapCsv({r, r});
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 100);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "teacher,row,col,kind,count,visits");
  EXPECT_NE(csv.find("\"importance:t=20,spacing=2\",5,5,open,7,12\n"), std::string::npos);
  EXPECT_NE(csv.find(",9,0,start,3,0\n"), std::string::npos);
  EXPECT_NE(csv.find(",4,5,damage,0,0\n"), std::string::npos);
  EXPECT_NE(csv.find(",2,4,wall,0,0\n"), std::string::npos);
  EXPECT_NE(csv.find(",0,9,goal,0,0\n"), std::string::npos);
  const std::string curves = AdviceCurvesCsv({r});
  EXPECT_EQ(curves,
            "teacher,trials,episodes,mean_score,sd_over_trials\n"
            "\"importance:t=20,spacing=2\",2,0,-50,1.5\n"
            "\"importance:t=20,spacing=2\",2,10,20,0\n");
  const std::string text = AdviceMapText(r);
  EXPECT_NE(text.find("10 pieces of advice over 2 trials"), std::string::npos);
  EXPECT_NE(text.find("S3"), std::string::npos);
  EXPECT_NE(text.find('#'), std::string::npos);
  EXPECT_NE(text.find('G'), std::string::npos);
  EXPECT_NE(text.find('X'), std::string::npos);
  EXPECT_NE(text.find('7'), std::string::npos);
  EXPECT_NE(VisitMapText(r).find("12 training decisions of the student over 2 trials"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(ShareNear(r.counts, L::kDamage, 1), 0.7);
  EXPECT_DOUBLE_EQ(ShareNear(AdviceCounts{}, L::kDamage, 1), 0.0);
}

}  // namespace
}  // namespace ltt
