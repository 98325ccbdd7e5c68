// Synthetic stores for the analysis tests: a scratch folder per test and records that follow
// the runner's record contract, with values small enough to check by hand.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ltt/store/records.h"
#include "temp_dir.h"

namespace ltt::testing {

// A student trial: average_score = score, mean_training_score = score / 2, a two-point curve
// with mean_score = score at both points (so auc = 2 * score), and the given advice and
// budget finish episode. An empty panel is the runner's default panel.
TrialRecord StudentTrial(const std::string& arm, int trial, double score, const std::string& panel,
                         int advice = 0, std::optional<int> budget_finish = std::nullopt);
TrialRecord FailedTrial(const std::string& arm, int trial);
// An acting-policy instance; a NaN td_error_pct is stored as null, as the store stores NaN.
TrialRecord ActingRecord(const std::string& group, int index, double mean, double sd, double cv,
                         double td_error_pct);
TrialRecord TeacherRecord(const std::string& name, const std::string& kind, double episodes);

// Arms a, b, c of panel "p", trials 0..4 with average scores
//   a {10, 12, 14, 16, 18}   b = a + {1, 2, 0.5, 1.5, 0}   c {30, 31, 29, 35, 33},
// a failed trial 5 of b, budget finish episodes of b {200, 300, null, 400, null}, advice
// used 0 (a), 100 + trial (b), 50 (c).
std::vector<TrialRecord> ThreeArms();

// Writes the records to a new store at `path`.
void WriteStore(const std::string& path, const std::vector<TrialRecord>& records);

}  // namespace ltt::testing
