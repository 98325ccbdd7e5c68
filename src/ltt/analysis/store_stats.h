// What `ltt stats` reports about one result store, computed from the records' summary JSON
// so that a finished (or interrupted) run can be judged without re-running anything.
//
// The records are read through their typed summaries (ltt/store/summaries.h): student trials
// (TrialSummary), acting policies (ActingSummary; arm "acting/<group>", trial = instance
// index) and learned teachers (TeacherSummary; arm "teacher/<name>"). A failed record's
// summary may hold its kind only, so it is counted under its arm's prefix. Records of any
// other kind are counted in ignored_records, not guessed at.
//
// ToJson gives one object; every name is snake_case and a value that cannot be computed (too
// few trials, zero variance) is null rather than a made-up number:
//   store, metric, seed, resamples, level, alpha, records, ignored_records
//   arms[]: arm, panel, student, teacher, n, failed, mean, sd, cv, ci_low, ci_high, iqm,
//           iqm_ci_low, iqm_ci_high, auc_mean, advice_used_mean, budget_finish_episode_mean,
//           budget_finished, budget_unfinished
//   panels[]: panel, arms[], comparisons[]: first, second, n_pairs, mean_difference, paired_t,
//           paired_df, paired_p, p_adjusted, significant, welch_difference, welch_t, welch_df,
//           welch_p, welch_p_greater, welch_p_less, poi, poi_ci_low, poi_ci_high, notes[]
//   improvements[]: panel, baseline, arm, n_pairs, mean_difference, sd, ci_low, ci_high
//   acting[]: group, n, failed, mean, sd, cv, td_error_pct,
//           instances[]: arm, index, mean, sd, cv, td_error_pct
//   teachers[]: arm, name, teacher_kind, mean_session_episodes, failed, error
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ltt/store/records.h"

namespace ltt {

// The per-trial number that arms are compared on.
enum class StatsMetric {
  kAverageScore,       // summary.average_score: the trained student's evaluation score
  kMeanTrainingScore,  // summary.mean_training_score: the mean score while it learned
  kAuc,                // the sum of the curve's mean_score values (the reference harness's AUC)
};

// "average_score", "mean_training_score" or "auc"; throws ltt::Error naming the choices.
StatsMetric ParseStatsMetric(std::string_view name);
std::string StatsMetricName(StatsMetric metric);

struct StatsOptions {
  std::string store;  // the store's path: shown in the output and prefixed to data errors
  std::string metric = "average_score";
  std::string baseline;    // a student-trial arm; empty reports no improvements
  std::uint64_t seed = 1;  // root of the bootstrap streams (each arm and pair derives its own)
  int resamples = 2000;    // bootstrap replicates, >= 1
  double level = 0.95;     // coverage of every interval
  double alpha = 0.05;     // significance level of the Bonferroni-adjusted paired tests
};

// One student-trial arm. Failed trials count in `failed` and nowhere else.
struct ArmStats {
  std::string arm, panel, student, teacher;
  int n = 0;  // trials that did not fail
  int failed = 0;
  std::vector<std::pair<int, double>> values;           // (trial index, metric), by trial index
  std::optional<double> mean, sd, cv, ci_low, ci_high;  // of the metric; sd on needs n >= 2
  std::optional<double> iqm, iqm_ci_low, iqm_ci_high;   // stratified bootstrap, one task
  std::optional<double> auc_mean;                       // null unless every trial has a curve
  std::optional<double> advice_used_mean;
  std::optional<double> budget_finish_episode_mean;  // over the trials where it is not null
  int budget_finished = 0, budget_unfinished = 0;    // trials with it set / null
};

// Arm `first` against arm `second` (first < second by name) on the metric.
struct ArmComparison {
  std::string first, second;
  int n_pairs = 0;  // trial indices present in both arms; the paired test uses only these
  std::optional<double> mean_difference;  // mean(first - second) over the pairs
  std::optional<double> paired_t, paired_df, paired_p, p_adjusted;  // p two-sided
  bool significant = false;  // p_adjusted < alpha (Bonferroni over the panel's k(k-1)/2 pairs)
  // Welch on all trials of each arm; p_greater tests "first is larger"
  std::optional<double> welch_difference, welch_t, welch_df, welch_p, welch_p_greater, welch_p_less;
  std::optional<double> poi, poi_ci_low, poi_ci_high;  // P(first > second), bootstrap interval
  std::vector<std::string> notes;                      // why a value above is null
};

struct PanelStats {
  std::string panel;
  std::vector<std::string> arms;           // sorted
  std::vector<ArmComparison> comparisons;  // (0,1), (0,2), ..., (k-2,k-1)
};

// "Improvement over the same student without advice": arm minus baseline, paired by trial.
struct Improvement {
  std::string panel, baseline, arm;
  int n_pairs = 0;
  std::optional<double> mean_difference, sd, ci_low, ci_high;
};

struct ActingInstance {
  std::string arm;
  int index = 0;
  std::optional<double> mean, sd, cv, td_error_pct;  // null where the record holds null
};

struct ActingGroup {
  std::string group;
  int failed = 0;
  std::vector<ActingInstance> instances;             // by index
  std::optional<double> mean, sd, cv, td_error_pct;  // means over the instances that have one
};

struct TeacherStats {
  std::string arm, name, teacher_kind;
  std::optional<double> mean_session_episodes;
  bool failed = false;
  std::string error;
};

struct StoreStats {
  std::string store, metric, baseline;
  std::uint64_t seed = 1;
  int resamples = 0;
  double level = 0.95, alpha = 0.05;
  int records = 0;
  int ignored_records = 0;                // records of a kind this report does not know
  std::vector<ArmStats> arms;             // by arm name
  std::vector<PanelStats> panels;         // by panel name
  std::vector<Improvement> improvements;  // by arm name; empty without a baseline
  std::vector<ActingGroup> acting;        // by group name
  std::vector<TeacherStats> teachers;     // by arm name
};

// Throws ltt::Error for bad options (unknown metric, resamples < 1, level or alpha outside
// (0, 1)), no records, a baseline that is not a student-trial arm, and records that break
// the contract (the message names the record and the field).
StoreStats ComputeStoreStats(const std::vector<TrialRecord>& records, const StatsOptions& options);

// Opens `path` read-only, loads it and computes the above with options.store = path.
StoreStats StatsForStore(const std::string& path, StatsOptions options);

nlohmann::json ToJson(const StoreStats& stats);

}  // namespace ltt
