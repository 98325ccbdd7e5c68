#include "ltt/stats/bootstrap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "error_matchers.h"
#include "ltt/core/rng.h"
#include "ltt/stats/aggregate.h"
#include "ltt/stats/descriptives.h"

namespace ltt {
namespace {

TEST(QuantileTest, LinearInterpolationLikeNumpy) {
  // numpy.percentile([4, 1, 3, 2], [25, 50, 2.5, 97.5, 0, 100])
  //   = [1.75, 2.5, 1.075, 3.925, 1, 4]
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.5);
  EXPECT_NEAR(Quantile(v, 0.025), 1.075, 1e-15);
  EXPECT_NEAR(Quantile(v, 0.975), 3.925, 1e-15);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Quantile(std::vector<double>{5}, 0.3), 5.0);
  EXPECT_TRUE(
      ThrowsErrorWith([&] { Quantile(v, 1.5); }, "Quantile: q is 1.5, expected a value in [0, 1]"));
}

TEST(StratifiedResampleTest, DrawsEachTaskFromItsOwnRuns) {
  // rows {0, 1} and {1, 0}: resampling whole rows would keep every row's sum at 1, but
  // drawing each task independently must sometimes pair 0 with 0 or 1 with 1
  const ScoreMatrix m = ScoreMatrix::FromRows({{0, 1}, {1, 0}});
  Rng rng(7);
  bool saw_unpaired_row = false;
  for (int i = 0; i < 100; ++i) {
    const ScoreMatrix r = StratifiedResample(m, rng);
    ASSERT_EQ(r.runs(), 2u);
    ASSERT_EQ(r.tasks(), 2u);
    for (std::size_t run = 0; run < 2; ++run) {
      if (r.at(run, 0) + r.at(run, 1) != 1.0) saw_unpaired_row = true;
    }
  }
  EXPECT_TRUE(saw_unpaired_row);
  // values never move between tasks: task 0 holds only values of task 0
  const ScoreMatrix tasks = ScoreMatrix::FromRows({{1, 100}, {2, 200}, {3, 300}});
  for (int i = 0; i < 50; ++i) {
    const ScoreMatrix r = StratifiedResample(tasks, rng);
    for (std::size_t run = 0; run < 3; ++run) {
      EXPECT_GE(r.at(run, 0), 1.0);
      EXPECT_LE(r.at(run, 0), 3.0);
      EXPECT_GE(r.at(run, 1), 100.0);
    }
  }
}

TEST(StratifiedBootstrapCiTest, FixedSeedIsDeterministic) {
  // 12 runs x 3 tasks of distinct values, so the replicates take many values and another
  // seed moves the percentiles
  std::vector<double> values;
  for (int i = 0; i < 36; ++i) values.push_back((i * 37) % 101 + 0.25 * (i % 3));
  const ScoreMatrix m(12, 3, values);
  const BootstrapInterval a = StratifiedBootstrapCi(m, AggregateIqm, 42);
  const BootstrapInterval b = StratifiedBootstrapCi(m, AggregateIqm, 42);
  EXPECT_EQ(a.ci.low, b.ci.low);
  EXPECT_EQ(a.ci.high, b.ci.high);
  EXPECT_EQ(a.resamples, 2000);
  const BootstrapInterval c = StratifiedBootstrapCi(m, AggregateIqm, 43);
  EXPECT_TRUE(c.ci.low != a.ci.low || c.ci.high != a.ci.high);
}

TEST(StratifiedBootstrapCiTest, ContainsThePointEstimateForEachAggregate) {
  const ScoreMatrix m = ScoreMatrix::FromRows(
      {{12, 40, 3}, {15, 42, 5}, {11, 39, 4}, {19, 47, 2}, {14, 41, 6}, {13, 44, 5}});
  for (const MatrixStatistic& statistic :
       {MatrixStatistic(AggregateMean), MatrixStatistic(AggregateMedian),
        MatrixStatistic(AggregateIqm)}) {
    const BootstrapInterval i = StratifiedBootstrapCi(m, statistic, 1);
    EXPECT_DOUBLE_EQ(i.estimate, statistic(m));
    EXPECT_LE(i.ci.low, i.estimate);
    EXPECT_GE(i.ci.high, i.estimate);
    EXPECT_LT(i.ci.low, i.ci.high);
  }
}

TEST(StratifiedBootstrapCiTest, ConstantTasksGiveAZeroWidthInterval) {
  // each task is constant across runs, so every stratified resample equals the data; a
  // bootstrap that pooled tasks would mix 0s and 10s and give a wide interval
  const ScoreMatrix m = ScoreMatrix::FromRows({{0, 10}, {0, 10}, {0, 10}});
  const BootstrapInterval i = StratifiedBootstrapCi(m, AggregateMean, 3);
  EXPECT_DOUBLE_EQ(i.estimate, 5.0);
  EXPECT_DOUBLE_EQ(i.ci.low, 5.0);
  EXPECT_DOUBLE_EQ(i.ci.high, 5.0);
}

TEST(StratifiedBootstrapCiTest, MeanIntervalIsCloseToTheTInterval) {
  // one task of 40 runs: the percentile interval of the mean should be close to the
  // t interval (it is slightly narrower, by about sqrt((n - 1) / n) and t vs z)
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back((i * 37) % 101);
  const Descriptives d = Describe(v);
  const double half = d.ci.high - d.summary.mean;
  BootstrapOptions options;
  options.resamples = 4000;
  const BootstrapInterval b =
      StratifiedBootstrapCi(ScoreMatrix::SingleTask(v), AggregateMean, 11, options);
  EXPECT_NEAR(b.ci.low, d.ci.low, 0.15 * half);
  EXPECT_NEAR(b.ci.high, d.ci.high, 0.15 * half);
  EXPECT_EQ(b.resamples, 4000);
}

TEST(StratifiedBootstrapCiTest, LowerLevelGivesANarrowerInterval) {
  const ScoreMatrix m = ScoreMatrix::FromRows({{1, 5}, {2, 7}, {3, 6}, {0, 9}, {4, 4}});
  BootstrapOptions half;
  half.level = 0.5;
  const BootstrapInterval narrow = StratifiedBootstrapCi(m, AggregateMean, 5, half);
  const BootstrapInterval wide = StratifiedBootstrapCi(m, AggregateMean, 5);
  EXPECT_DOUBLE_EQ(narrow.ci.level, 0.5);
  EXPECT_GE(narrow.ci.low, wide.ci.low);
  EXPECT_LE(narrow.ci.high, wide.ci.high);
  EXPECT_LT(narrow.ci.high - narrow.ci.low, wide.ci.high - wide.ci.low);
}

TEST(StratifiedBootstrapCiTest, BadOptionsThrow) {
  const ScoreMatrix m = ScoreMatrix::FromRows({{1}, {2}});
  BootstrapOptions none;
  none.resamples = 0;
  EXPECT_TRUE(ThrowsErrorWith([&] { StratifiedBootstrapCi(m, AggregateMean, 1, none); },
                              "StratifiedBootstrapCi: resamples is 0, expected at least 1"));
  BootstrapOptions full;
  full.level = 1.0;
  EXPECT_TRUE(ThrowsErrorWith([&] { StratifiedBootstrapCi(m, AggregateMean, 1, full); },
                              "StratifiedBootstrapCi: confidence level is 1, expected a value"));
  const ScoreMatrix two_tasks = ScoreMatrix::FromRows({{1, 2}});
  const MatrixComparison difference = [](const ScoreMatrix& x, const ScoreMatrix& y) {
    return AggregateMean(x) - AggregateMean(y);
  };
  EXPECT_TRUE(ThrowsErrorWith([&] { StratifiedBootstrapCi(m, two_tasks, difference, 1); },
                              "StratifiedBootstrapCi: x has 1 tasks and y has 2"));
}

}  // namespace
}  // namespace ltt
