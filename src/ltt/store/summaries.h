// The summaries a store's records carry, typed: one struct per kind of job. The runner and the
// play study build one and store its ToJson(); `ltt stats`, `ltt report` and the progress line
// read a record back with FromJson(). The key names live in summaries.cc only, so writers and
// readers cannot drift apart.
//
// The JSON is the stored format and stays as it was: an object (so its keys sorted), a NaN
// written as the number it is (the store keeps it as null) and read back as NaN, and
// budget_finish_episode null while the budget lasted. FromJson throws an ltt::Error naming the
// record (`where`, e.g. "record arm/3") and the missing or mistyped key.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ltt {

// The kind a summary names ("trial", "acting", "selection", "teacher", or a kind this build
// does not know), or "" when it names none; throws when its kind is not a string.
std::string SummaryKind(const nlohmann::json& summary, const std::string& where);

// What a job that threw before it had anything to report stores: its kind only.
nlohmann::json KindOnlySummary(std::string_view kind);

// True for a summary with nothing but (at most) its kind, as a job that threw stores it.
bool HoldsOnlyKind(const nlohmann::json& summary);

// A game of the play study, stored as a trial: its own fields beside the trial's.
struct GameFields {
  std::string mode, player, rules;
  std::string ending;  // caught, level cleared, time limit, or why it was abandoned
  int score = 0, length = 0, budget = 0, hints_followed = 0;
  int step_ms = 0;

  bool operator==(const GameFields&) const = default;
};

// A student trial: one arm's student taught by its teacher.
struct TrialSummary {
  static constexpr std::string_view kKind = "trial";

  std::string panel, student, teacher;
  double average_score = 0.0;        // the trained student's evaluation score
  double mean_training_score = 0.0;  // the mean score while it learned
  int advice_used = 0;
  std::optional<int> budget_finish_episode;  // the episode the budget ran out in; null if not
  std::optional<int> acting_instance;        // a runner's trial; a played game has none
  // a played game; it stores its score as both average_score and mean_training_score
  std::optional<GameFields> game;

  nlohmann::json ToJson() const;
  static TrialSummary FromJson(const nlohmann::json& summary, const std::string& where);

  bool operator==(const TrialSummary&) const = default;  // a NaN field never compares equal
};

// One trained (or read) acting policy, evaluated greedily.
struct ActingSummary {
  static constexpr std::string_view kKind = "acting";

  std::string group;  // its [[acting]] block
  int index = 0;      // its instance
  double mean = 0.0, sd = 0.0, cv = 0.0, median = 0.0;
  double td_error_pct = 0.0;
  double mean_length = 0.0;
  int games = 0;  // the greedy games behind the numbers
  double gamma = 0.0;
  std::string algorithm;
  // the importance gaps of the states its own games visit: quantiles and shares above 100, 200
  double gap_p50 = 0.0, gap_p90 = 0.0, gap_share_100 = 0.0, gap_share_200 = 0.0;

  nlohmann::json ToJson() const;
  static ActingSummary FromJson(const nlohmann::json& summary, const std::string& where);

  bool operator==(const ActingSummary&) const = default;  // a NaN field never compares equal
};

// Which instance of an [[acting]] block with select = "best" was chosen.
struct SelectionSummary {
  static constexpr std::string_view kKind = "selection";

  std::string group, select;
  int chosen = 0;
  double mean = 0.0;  // the chosen instance's
  int games = 0, count = 0;
  std::vector<double> means;  // every instance's, in index order

  nlohmann::json ToJson() const;
  static SelectionSummary FromJson(const nlohmann::json& summary, const std::string& where);

  bool operator==(const SelectionSummary&) const = default;  // a NaN field never compares equal
};

// One learned teacher's training.
struct TeacherSummary {
  static constexpr std::string_view kKind = "teacher";

  std::string name, teacher_kind, intention;
  int sessions = 0;
  double mean_session_episodes = 0.0;  // the paper's "session time"
  double mean_budget_finish = 0.0;

  nlohmann::json ToJson() const;
  static TeacherSummary FromJson(const nlohmann::json& summary, const std::string& where);

  bool operator==(const TeacherSummary&) const = default;  // a NaN field never compares equal
};

}  // namespace ltt
