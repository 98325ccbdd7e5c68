#include "ltt/store/summaries.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "ltt/core/error.h"

namespace ltt {
namespace {

using Json = nlohmann::json;

// The keys of every kind, the one place they are written.
constexpr const char* kKindKey = "kind";
// trial
constexpr const char* kPanel = "panel";
constexpr const char* kStudent = "student";
constexpr const char* kTeacher = "teacher";
constexpr const char* kAverageScore = "average_score";
constexpr const char* kMeanTrainingScore = "mean_training_score";
constexpr const char* kAdviceUsed = "advice_used";
constexpr const char* kBudgetFinishEpisode = "budget_finish_episode";
constexpr const char* kActingInstance = "acting_instance";
// a played game's, beside the trial's
constexpr const char* kMode = "mode";
constexpr const char* kPlayer = "player";
constexpr const char* kRules = "rules";
constexpr const char* kScore = "score";
constexpr const char* kLength = "length";
constexpr const char* kBudget = "budget";
constexpr const char* kHintsFollowed = "hints_followed";
constexpr const char* kEnding = "ending";
constexpr const char* kStepMs = "step_ms";
// acting (and selection: group, mean, games)
constexpr const char* kGroup = "group";
constexpr const char* kIndex = "index";
constexpr const char* kMean = "mean";
constexpr const char* kSd = "sd";
constexpr const char* kCv = "cv";
constexpr const char* kMedian = "median";
constexpr const char* kTdErrorPct = "td_error_pct";
constexpr const char* kMeanLength = "mean_length";
constexpr const char* kGames = "games";
// the learner parameter's name as the acting record has always stored it; a store's key, so
// it stays even if the parameter schema renames the parameter
constexpr const char* kGamma = "gamma";
constexpr const char* kAlgorithm = "algorithm";
constexpr const char* kGapP50 = "gap_p50";
constexpr const char* kGapP90 = "gap_p90";
constexpr const char* kGapShare100 = "gap_share_100";
constexpr const char* kGapShare200 = "gap_share_200";
// selection
constexpr const char* kSelect = "select";
constexpr const char* kChosen = "chosen";
constexpr const char* kCount = "count";
constexpr const char* kMeans = "means";
// teacher
constexpr const char* kName = "name";
constexpr const char* kTeacherKind = "teacher_kind";
constexpr const char* kIntention = "intention";
constexpr const char* kSessions = "sessions";
constexpr const char* kMeanSessionEpisodes = "mean_session_episodes";
constexpr const char* kMeanBudgetFinish = "mean_budget_finish";

// Reads the fields of one summary, each error naming the record and the key.
class Reader {
 public:
  Reader(const Json& summary, const std::string& where, std::string_view kind)
      : summary_(summary), where_(where) {
    if (!summary.is_object())
      throw Error(where + ": summary is " + Shorten(summary.dump()) + ", expected a JSON object");
    const std::string stored = String(kKindKey);
    if (stored != kind)
      throw Error(where + ": summary field 'kind' is '" + Shorten(stored) + "', expected '" +
                  std::string(kind) + "'");
  }

  bool Has(const char* key) const { return summary_.contains(key); }

  // A number; null (a NaN the store could not keep as a number) comes back as NaN.
  double Number(const char* key) const { return NumberOf(At(key, "a number"), key); }

  int Int(const char* key) const { return IntOf(At(key, "an integer"), key); }

  std::optional<int> IntOrNull(const char* key) const {
    const Json& value = At(key, "an integer or null");
    if (value.is_null()) return std::nullopt;
    return IntOf(value, key);
  }

  std::string String(const char* key) const {
    const Json& value = At(key, "a string");
    if (!value.is_string()) Broken(key, "is " + Shorten(value.dump()), "a string");
    return value.get<std::string>();
  }

  std::vector<double> Numbers(const char* key) const {
    const Json& value = At(key, "an array of numbers");
    if (!value.is_array()) Broken(key, "is " + Shorten(value.dump()), "an array of numbers");
    std::vector<double> out;
    for (const Json& item : value) out.push_back(NumberOf(item, key));
    return out;
  }

 private:
  [[noreturn]] void Broken(const char* key, const std::string& what,
                           const std::string& expected) const {
    throw Error(where_ + ": summary field '" + key + "' " + what + ", expected " + expected);
  }

  const Json& At(const char* key, const char* expected) const {
    const auto it = summary_.find(key);
    if (it == summary_.end()) Broken(key, "is missing", expected);
    return *it;
  }

  double NumberOf(const Json& value, const char* key) const {
    if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!value.is_number()) Broken(key, "is " + Shorten(value.dump()), "a number");
    return value.get<double>();
  }

  int IntOf(const Json& value, const char* key) const {
    // the range check also keeps the narrowing below defined
    const bool fits = value.is_number_unsigned()
                          ? value.get<std::uint64_t>() <=
                                static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                          : value.is_number_integer() &&
                                value.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                value.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) Broken(key, "is " + Shorten(value.dump()), "an integer");
    return static_cast<int>(value.get<std::int64_t>());
  }

  const Json& summary_;
  const std::string& where_;
};

Json IntOrNull(const std::optional<int>& value) { return value ? Json(*value) : Json(nullptr); }

}  // namespace

std::string SummaryKind(const nlohmann::json& summary, const std::string& where) {
  const auto it = summary.find(kKindKey);
  if (it == summary.end()) return "";
  if (!it->is_string())
    throw Error(where + ": summary field 'kind' is " + Shorten(it->dump()) + ", expected a string");
  return it->get<std::string>();
}

nlohmann::json KindOnlySummary(std::string_view kind) { return {{kKindKey, std::string(kind)}}; }

bool HoldsOnlyKind(const nlohmann::json& summary) {
  return summary.empty() || (summary.size() == 1 && summary.contains(kKindKey));
}

nlohmann::json TrialSummary::ToJson() const {
  Json j = {{kKindKey, std::string(kKind)},
            {kPanel, panel},
            {kStudent, student},
            {kTeacher, teacher},
            {kAverageScore, average_score},
            {kMeanTrainingScore, mean_training_score},
            {kAdviceUsed, advice_used},
            {kBudgetFinishEpisode, IntOrNull(budget_finish_episode)}};
  if (acting_instance) j[kActingInstance] = *acting_instance;
  if (game) {
    // a game is its own evaluation and training: both scores are its score, stored as the
    // integer it is, as the play study has always stored them
    j[kAverageScore] = game->score;
    j[kMeanTrainingScore] = game->score;
    j[kMode] = game->mode;
    j[kPlayer] = game->player;
    j[kRules] = game->rules;
    j[kScore] = game->score;
    j[kLength] = game->length;
    j[kBudget] = game->budget;
    j[kHintsFollowed] = game->hints_followed;
    j[kEnding] = game->ending;
    j[kStepMs] = game->step_ms;
  }
  return j;
}

TrialSummary TrialSummary::FromJson(const nlohmann::json& summary, const std::string& where) {
  const Reader r(summary, where, kKind);
  TrialSummary s;
  s.panel = r.String(kPanel);
  s.student = r.String(kStudent);
  s.teacher = r.String(kTeacher);
  s.average_score = r.Number(kAverageScore);
  s.mean_training_score = r.Number(kMeanTrainingScore);
  s.advice_used = r.Int(kAdviceUsed);
  s.budget_finish_episode = r.IntOrNull(kBudgetFinishEpisode);
  // a played game is told by its mode; every other trial came from the runner, with its
  // acting instance
  if (r.Has(kMode)) {
    GameFields g;
    g.mode = r.String(kMode);
    g.player = r.String(kPlayer);
    g.rules = r.String(kRules);
    g.score = r.Int(kScore);
    g.length = r.Int(kLength);
    g.budget = r.Int(kBudget);
    g.hints_followed = r.Int(kHintsFollowed);
    g.ending = r.String(kEnding);
    g.step_ms = r.Int(kStepMs);
    s.game = g;
    if (r.Has(kActingInstance)) s.acting_instance = r.Int(kActingInstance);
  } else {
    s.acting_instance = r.Int(kActingInstance);
  }
  return s;
}

nlohmann::json ActingSummary::ToJson() const {
  return {{kKindKey, std::string(kKind)},
          {kGroup, group},
          {kIndex, index},
          {kMean, mean},
          {kSd, sd},
          {kCv, cv},
          {kMedian, median},
          {kTdErrorPct, td_error_pct},
          {kMeanLength, mean_length},
          {kGames, games},
          {kGamma, gamma},
          {kAlgorithm, algorithm},
          {kGapP50, gap_p50},
          {kGapP90, gap_p90},
          {kGapShare100, gap_share_100},
          {kGapShare200, gap_share_200}};
}

ActingSummary ActingSummary::FromJson(const nlohmann::json& summary, const std::string& where) {
  const Reader r(summary, where, kKind);
  ActingSummary s;
  s.group = r.String(kGroup);
  s.index = r.Int(kIndex);
  s.mean = r.Number(kMean);
  s.sd = r.Number(kSd);
  s.cv = r.Number(kCv);
  s.median = r.Number(kMedian);
  s.td_error_pct = r.Number(kTdErrorPct);
  s.mean_length = r.Number(kMeanLength);
  s.games = r.Int(kGames);
  s.gamma = r.Number(kGamma);
  s.algorithm = r.String(kAlgorithm);
  s.gap_p50 = r.Number(kGapP50);
  s.gap_p90 = r.Number(kGapP90);
  s.gap_share_100 = r.Number(kGapShare100);
  s.gap_share_200 = r.Number(kGapShare200);
  return s;
}

nlohmann::json SelectionSummary::ToJson() const {
  Json all = Json::array();
  for (const double m : means) all.push_back(m);
  return {{kKindKey, std::string(kKind)},
          {kGroup, group},
          {kSelect, select},
          {kChosen, chosen},
          {kMean, mean},
          {kGames, games},
          {kCount, count},
          {kMeans, all}};
}

SelectionSummary SelectionSummary::FromJson(const nlohmann::json& summary,
                                            const std::string& where) {
  const Reader r(summary, where, kKind);
  SelectionSummary s;
  s.group = r.String(kGroup);
  s.select = r.String(kSelect);
  s.chosen = r.Int(kChosen);
  s.mean = r.Number(kMean);
  s.games = r.Int(kGames);
  s.count = r.Int(kCount);
  s.means = r.Numbers(kMeans);
  return s;
}

nlohmann::json TeacherSummary::ToJson() const {
  return {{kKindKey, std::string(kKind)},
          {kName, name},
          {kTeacherKind, teacher_kind},
          {kIntention, intention},
          {kSessions, sessions},
          {kMeanSessionEpisodes, mean_session_episodes},
          {kMeanBudgetFinish, mean_budget_finish}};
}

TeacherSummary TeacherSummary::FromJson(const nlohmann::json& summary, const std::string& where) {
  const Reader r(summary, where, kKind);
  TeacherSummary s;
  s.name = r.String(kName);
  s.teacher_kind = r.String(kTeacherKind);
  s.intention = r.String(kIntention);
  s.sessions = r.Int(kSessions);
  s.mean_session_episodes = r.Number(kMeanSessionEpisodes);
  s.mean_budget_finish = r.Number(kMeanBudgetFinish);
  return s;
}

}  // namespace ltt
