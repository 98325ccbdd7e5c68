#include "ltt/analysis/store_stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ltt/stats/t_test.h"
#include "test_store.h"

namespace ltt {
namespace {

using testing::ActingRecord;
using testing::StudentTrial;
using testing::TeacherRecord;
using testing::ThreeArms;

constexpr double kT975Df4 = 2.7764451051977987;  // t quantile 0.975 with 4 df

const ArmStats& Arm(const StoreStats& s, const std::string& name) {
  const auto it =
      std::find_if(s.arms.begin(), s.arms.end(), [&](const ArmStats& a) { return a.arm == name; });
  if (it == s.arms.end()) throw std::runtime_error("no arm " + name);
  return *it;
}

TEST(StoreStatsTest, PerArmNumbersMatchHandComputedValues) {
  const StoreStats s = ComputeStoreStats(ThreeArms(), {});
  ASSERT_EQ(s.arms.size(), 3u);
  EXPECT_EQ(s.records, 16);
  EXPECT_EQ(s.metric, "average_score");
  const ArmStats& a = Arm(s, "a");
  EXPECT_EQ(a.panel, "p");
  EXPECT_EQ(a.student, "sarsa");
  EXPECT_EQ(a.n, 5);
  EXPECT_EQ(a.failed, 0);
  // {10, 12, 14, 16, 18}: mean 14, variance 40 / 4 = 10, se = sqrt(10 / 5) = sqrt(2)
  EXPECT_DOUBLE_EQ(*a.mean, 14.0);
  EXPECT_DOUBLE_EQ(*a.sd, std::sqrt(10.0));
  EXPECT_DOUBLE_EQ(*a.cv, std::sqrt(10.0) / 14.0);
  EXPECT_NEAR(*a.ci_low, 14.0 - kT975Df4 * std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(*a.ci_high, 14.0 + kT975Df4 * std::sqrt(2.0), 1e-10);
  // IQM of 5 values drops one from each end: mean(12, 14, 16)
  EXPECT_DOUBLE_EQ(*a.iqm, 14.0);
  EXPECT_LE(*a.iqm_ci_low, 14.0);
  EXPECT_GE(*a.iqm_ci_high, 14.0);
  EXPECT_GE(*a.iqm_ci_low, 10.0);
  EXPECT_LE(*a.iqm_ci_high, 18.0);
  EXPECT_DOUBLE_EQ(*a.auc_mean, 28.0);  // two curve points of mean_score = score each
  EXPECT_DOUBLE_EQ(*a.advice_used_mean, 0.0);
  EXPECT_FALSE(a.budget_finish_episode_mean.has_value());
  EXPECT_EQ(a.budget_finished, 0);
  EXPECT_EQ(a.budget_unfinished, 5);

  const ArmStats& b = Arm(s, "b");
  // {11, 14, 14.5, 17.5, 18}: mean 15, variance 32.5 / 4; IQM mean(14, 14.5, 17.5)
  EXPECT_DOUBLE_EQ(*b.mean, 15.0);
  EXPECT_DOUBLE_EQ(*b.sd, std::sqrt(8.125));
  EXPECT_DOUBLE_EQ(*b.iqm, 46.0 / 3.0);
  EXPECT_DOUBLE_EQ(*b.advice_used_mean, 102.0);
  EXPECT_DOUBLE_EQ(*b.budget_finish_episode_mean, 300.0);  // {200, 300, 400}; two were null
  EXPECT_EQ(b.budget_finished, 3);
  EXPECT_EQ(b.budget_unfinished, 2);
}

TEST(StoreStatsTest, FailedTrialsAreCountedAndExcluded) {
  std::vector<TrialRecord> records = ThreeArms();
  // a failed trial with a huge score stored anyway must not move the mean
  TrialRecord odd = StudentTrial("a", 7, 1e9, "p");
  odd.failed = true;
  records.push_back(odd);
  const StoreStats s = ComputeStoreStats(records, {});
  EXPECT_EQ(Arm(s, "b").n, 5);
  EXPECT_EQ(Arm(s, "b").failed, 1);
  EXPECT_EQ(Arm(s, "a").n, 5);
  EXPECT_EQ(Arm(s, "a").failed, 1);
  EXPECT_DOUBLE_EQ(*Arm(s, "a").mean, 14.0);
  // the failed trial 5 of b has no partner and trial 7 of a is not a trial: 5 pairs each
  for (const ArmComparison& c : s.panels.at(0).comparisons) EXPECT_EQ(c.n_pairs, 5);
}

TEST(StoreStatsTest, OtherMetrics) {
  StatsOptions o;
  o.metric = "mean_training_score";
  EXPECT_DOUBLE_EQ(*Arm(ComputeStoreStats(ThreeArms(), o), "a").mean, 7.0);
  o.metric = "auc";
  const StoreStats s = ComputeStoreStats(ThreeArms(), o);
  EXPECT_EQ(s.metric, "auc");
  EXPECT_DOUBLE_EQ(*Arm(s, "a").mean, 28.0);
  EXPECT_DOUBLE_EQ(*Arm(s, "a").sd, 2.0 * std::sqrt(10.0));
}

TEST(StoreStatsTest, PairwiseComparisonsWithBonferroniOverThree) {
  const StoreStats s = ComputeStoreStats(ThreeArms(), {});
  ASSERT_EQ(s.panels.size(), 1u);
  const PanelStats& p = s.panels[0];
  EXPECT_EQ(p.panel, "p");
  EXPECT_EQ(p.arms, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(p.comparisons.size(), 3u);
  EXPECT_EQ(p.comparisons[0].first, "a");
  EXPECT_EQ(p.comparisons[0].second, "b");
  EXPECT_EQ(p.comparisons[1].second, "c");
  EXPECT_EQ(p.comparisons[2].first, "b");

  // a - b = {-1, -2, -0.5, -1.5, 0}: mean -1, variance 0.625, se sqrt(0.125), t = -2 sqrt 2.
  // With 4 df, P(|T| < t) = sin(theta) (1 + cos^2(theta) / 2), tan(theta) = t / 2 = sqrt 2,
  // so p = 1 - sqrt(2/3) * 7/6 = 0.04742...: significant alone, not after x3.
  const ArmComparison& ab = p.comparisons[0];
  const double p_ab = 1.0 - std::sqrt(2.0 / 3.0) * 7.0 / 6.0;
  EXPECT_EQ(ab.n_pairs, 5);
  EXPECT_DOUBLE_EQ(*ab.mean_difference, -1.0);
  EXPECT_NEAR(*ab.paired_t, -2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(*ab.paired_df, 4.0);
  EXPECT_NEAR(*ab.paired_p, p_ab, 1e-12);
  EXPECT_LT(*ab.paired_p, 0.05);
  EXPECT_NEAR(*ab.p_adjusted, 3.0 * p_ab, 1e-12);
  EXPECT_FALSE(ab.significant);
  EXPECT_TRUE(ab.notes.empty());

  // a - c = {-20, -19, -15, -19, -15}: t = -17.6 / sqrt(5.8 / 5), p tiny even after x3
  const ArmComparison& ac = p.comparisons[1];
  EXPECT_NEAR(*ac.paired_t, -17.6 / std::sqrt(5.8 / 5.0), 1e-10);
  EXPECT_DOUBLE_EQ(*ac.p_adjusted, std::min(1.0, 3.0 * *ac.paired_p));
  EXPECT_TRUE(ac.significant);

  // Welch a vs b: var/n = 2 and 1.625
  EXPECT_DOUBLE_EQ(*ab.welch_difference, -1.0);
  EXPECT_NEAR(*ab.welch_t, -1.0 / std::sqrt(3.625), 1e-12);
  EXPECT_NEAR(*ab.welch_df, 3.625 * 3.625 / ((4.0 + 1.625 * 1.625) / 4.0), 1e-10);
  EXPECT_NEAR(*ab.welch_p_less, *ab.welch_p / 2.0, 1e-12);  // t < 0: "less" is the small tail
  EXPECT_NEAR(*ab.welch_p_greater, 1.0 - *ab.welch_p / 2.0, 1e-12);

  // P(a > b): 0 + 1 + 1.5 + 3 + 4.5 wins of 25 pairs; c beats a everywhere
  EXPECT_DOUBLE_EQ(*ab.poi, 0.4);
  EXPECT_LE(*ab.poi_ci_low, 0.4);
  EXPECT_GE(*ab.poi_ci_high, 0.4);
  EXPECT_DOUBLE_EQ(*ac.poi, 0.0);
  EXPECT_DOUBLE_EQ(*ac.poi_ci_low, 0.0);
  EXPECT_DOUBLE_EQ(*ac.poi_ci_high, 0.0);
}

TEST(StoreStatsTest, PairsOnlyTheTrialIndicesPresentInBothArms) {
  std::vector<TrialRecord> records = ThreeArms();
  std::erase_if(records, [](const TrialRecord& r) { return r.arm == "c" && r.trial == 2; });
  const StoreStats s = ComputeStoreStats(records, {});
  const ArmComparison& ac = s.panels.at(0).comparisons.at(1);
  ASSERT_EQ(ac.second, "c");
  EXPECT_EQ(ac.n_pairs, 4);
  // a {10, 12, 16, 18} against c {30, 31, 35, 33}
  const std::vector<double> a = {10, 12, 16, 18}, c = {30, 31, 35, 33};
  const TTest t = PairedTTest(a, c);
  EXPECT_DOUBLE_EQ(*ac.mean_difference, -18.25);
  EXPECT_DOUBLE_EQ(*ac.paired_t, t.t);
  EXPECT_DOUBLE_EQ(*ac.paired_df, 3.0);
  // Welch still uses every trial of each arm
  EXPECT_DOUBLE_EQ(*ac.welch_difference, 14.0 - (30 + 31 + 35 + 33) / 4.0);
  EXPECT_EQ(Arm(s, "c").n, 4);
}

TEST(StoreStatsTest, UntestablePairsGetNotesNotNumbers) {
  std::vector<TrialRecord> records;
  for (int t = 0; t < 3; ++t) {
    records.push_back(StudentTrial("x", t, 5.0 + t, ""));
    records.push_back(StudentTrial("y", t, 5.0 + t, ""));  // same scores: zero-variance pairs
  }
  records.push_back(StudentTrial("z", 0, 9.0, ""));  // a single trial
  const StoreStats s = ComputeStoreStats(records, {});
  ASSERT_EQ(s.panels.size(), 1u);
  EXPECT_EQ(s.panels[0].panel, "default");  // the runner's default
  const ArmComparison& xy = s.panels[0].comparisons.at(0);
  EXPECT_DOUBLE_EQ(*xy.mean_difference, 0.0);
  EXPECT_FALSE(xy.paired_p.has_value());
  EXPECT_FALSE(xy.p_adjusted.has_value());
  EXPECT_FALSE(xy.significant);
  ASSERT_EQ(xy.notes.size(), 1u);
  EXPECT_NE(xy.notes[0].find("zero variance"), std::string::npos);
  EXPECT_DOUBLE_EQ(*xy.poi, 0.5);
  const ArmComparison& xz = s.panels[0].comparisons.at(1);
  EXPECT_EQ(xz.n_pairs, 1);
  EXPECT_FALSE(xz.paired_t.has_value());
  EXPECT_FALSE(xz.welch_t.has_value());
  EXPECT_EQ(xz.notes.size(), 2u);
  const ArmStats& z = Arm(s, "z");
  EXPECT_DOUBLE_EQ(*z.mean, 9.0);
  EXPECT_FALSE(z.sd.has_value());
  EXPECT_FALSE(z.ci_low.has_value());
}

TEST(StoreStatsTest, BaselineImprovementsArePairedDifferencesWithTIntervals) {
  std::vector<TrialRecord> records = ThreeArms();
  records.push_back(StudentTrial("other", 0, 100, "q"));  // another panel: not compared
  StatsOptions o;
  o.baseline = "a";
  const StoreStats s = ComputeStoreStats(records, o);
  ASSERT_EQ(s.improvements.size(), 2u);
  const Improvement& b = s.improvements[0];
  EXPECT_EQ(b.arm, "b");
  EXPECT_EQ(b.baseline, "a");
  EXPECT_EQ(b.panel, "p");
  EXPECT_EQ(b.n_pairs, 5);
  // b - a = {1, 2, 0.5, 1.5, 0}: mean 1, variance 0.625
  EXPECT_DOUBLE_EQ(*b.mean_difference, 1.0);
  EXPECT_DOUBLE_EQ(*b.sd, std::sqrt(0.625));
  EXPECT_NEAR(*b.ci_low, 1.0 - kT975Df4 * std::sqrt(0.125), 1e-12);
  EXPECT_NEAR(*b.ci_high, 1.0 + kT975Df4 * std::sqrt(0.125), 1e-12);
  EXPECT_EQ(s.improvements[1].arm, "c");
  EXPECT_DOUBLE_EQ(*s.improvements[1].mean_difference, 17.6);
  EXPECT_EQ(s.panels.size(), 2u);
}

TEST(StoreStatsTest, ActingGroupsAndTeachers) {
  std::vector<TrialRecord> records = {
      ActingRecord("g1", 1, 200, 30, 0.15, 7),
      ActingRecord("g1", 0, 100, 10, 0.1, 5),
      ActingRecord("g2", 0, 50, 5, 0.1, std::numeric_limits<double>::quiet_NaN()),
      TeacherRecord("qt", "q-teaching", 12.5),
  };
  TrialRecord failed = testing::FailedTrial("acting/g2", 1);
  records.push_back(failed);
  TrialRecord other = StudentTrial("odd", 0, 1, "");
  other.summary["kind"] = "something-new";
  records.push_back(other);
  testing::TempDir dir;  // through a real store, so nulls are what the store gives back
  testing::WriteStore(dir.File("s.db"), records);
  const StoreStats s = StatsForStore(dir.File("s.db"), {});
  EXPECT_TRUE(s.arms.empty());
  EXPECT_EQ(s.ignored_records, 1);
  ASSERT_EQ(s.acting.size(), 2u);
  const ActingGroup& g1 = s.acting[0];
  EXPECT_EQ(g1.group, "g1");
  ASSERT_EQ(g1.instances.size(), 2u);
  EXPECT_EQ(g1.instances[0].index, 0);
  EXPECT_DOUBLE_EQ(*g1.instances[1].mean, 200.0);
  EXPECT_DOUBLE_EQ(*g1.mean, 150.0);
  EXPECT_DOUBLE_EQ(*g1.sd, 20.0);
  EXPECT_DOUBLE_EQ(*g1.cv, 0.125);
  EXPECT_DOUBLE_EQ(*g1.td_error_pct, 6.0);
  const ActingGroup& g2 = s.acting[1];
  EXPECT_EQ(g2.failed, 1);
  EXPECT_FALSE(g2.td_error_pct.has_value());
  EXPECT_DOUBLE_EQ(*g2.mean, 50.0);
  ASSERT_EQ(s.teachers.size(), 1u);
  EXPECT_EQ(s.teachers[0].name, "qt");
  EXPECT_EQ(s.teachers[0].teacher_kind, "q-teaching");
  EXPECT_DOUBLE_EQ(*s.teachers[0].mean_session_episodes, 12.5);
}

TEST(StoreStatsTest, BootstrapIntervalsAreReproducibleAndSeeded) {
  StatsOptions o;
  o.resamples = 300;
  const StoreStats s1 = ComputeStoreStats(ThreeArms(), o);
  const StoreStats s2 = ComputeStoreStats(ThreeArms(), o);
  EXPECT_EQ(*Arm(s1, "b").iqm_ci_low, *Arm(s2, "b").iqm_ci_low);
  EXPECT_EQ(*s1.panels[0].comparisons[0].poi_ci_high, *s2.panels[0].comparisons[0].poi_ci_high);
  // an arm's interval does not depend on which other arms are in the store
  std::vector<TrialRecord> only_b = ThreeArms();
  std::erase_if(only_b, [](const TrialRecord& r) { return r.arm != "b"; });
  EXPECT_EQ(*Arm(ComputeStoreStats(only_b, o), "b").iqm_ci_low, *Arm(s1, "b").iqm_ci_low);
}

TEST(StoreStatsTest, JsonHasTheDocumentedFields) {
  StatsOptions o;
  o.store = "s.db";
  o.baseline = "a";
  std::vector<TrialRecord> records = ThreeArms();
  records.push_back(ActingRecord("g", 0, 1, 2, 3, 4));
  records.push_back(TeacherRecord("t", "kind", 3));
  const nlohmann::json j = ToJson(ComputeStoreStats(records, o));
  EXPECT_EQ(j["store"], "s.db");
  EXPECT_EQ(j["metric"], "average_score");
  for (const char* key : {"arms", "panels", "improvements", "acting", "teachers"}) {
    EXPECT_TRUE(j[key].is_array()) << key;
  }
  const auto& a = j["arms"][0];
  for (const char* key : {"arm", "panel", "n", "failed", "mean", "sd", "cv", "ci_low", "ci_high",
                          "iqm", "iqm_ci_low", "iqm_ci_high", "auc_mean", "advice_used_mean",
                          "budget_finish_episode_mean", "budget_finished", "budget_unfinished"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_TRUE(a["budget_finish_episode_mean"].is_null());
  EXPECT_DOUBLE_EQ(a["mean"].get<double>(), 14.0);
  const auto& c = j["panels"][0]["comparisons"][0];
  for (const char* key : {"first", "second", "n_pairs", "mean_difference", "paired_t", "paired_p",
                          "p_adjusted", "significant", "welch_t", "welch_p", "welch_p_greater",
                          "welch_p_less", "poi", "poi_ci_low", "poi_ci_high", "notes"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_EQ(j["improvements"][0]["arm"], "b");
  EXPECT_EQ(j["acting"][0]["instances"][0]["td_error_pct"], 4.0);
  EXPECT_EQ(j["teachers"][0]["mean_session_episodes"], 3.0);
}

}  // namespace
}  // namespace ltt
