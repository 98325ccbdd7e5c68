// The typed record summaries: each kind reads back what it wrote, reads the records the runner
// stored before the types existed to the same text, and names the record and the key of a
// summary that breaks its kind's contract.
#include "ltt/store/summaries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "store_test_util.h"

namespace ltt {
namespace {

using testing::ThrowsErrorWith;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Summaries as stores written by the runner before these types hold them (the summary column,
// copied from stores of the experiments in tests/golden/pacman-mixed and pacman-small and of
// experiments/acting-selection.toml at tiny scale), a game as apps/play/game_record.cc wrote
// it, and the record of a job that threw.
// pacman-mixed, arm custom/early, trial 0
constexpr const char* kStoredTrial =
    R"({"acting_instance":0,"advice_used":50,"average_score":2131.6666666666665,"budget_finish_episode":1,"kind":"trial","mean_training_score":1277.375,"panel":"default","student":"sarsa:custom","teacher":"early"})";
// pacman-mixed, arm custom/none, trial 0: the budget lasted
constexpr const char* kStoredUnfinishedTrial =
    R"({"acting_instance":0,"advice_used":0,"average_score":2025.0,"budget_finish_episode":null,"kind":"trial","mean_training_score":1196.0,"panel":"default","student":"sarsa:custom","teacher":"none"})";
// pacman-mixed, arm acting/paper
constexpr const char* kStoredActing =
    R"({"algorithm":"q","cv":0.07748500913432624,"games":3,"gamma":0.999,"gap_p50":91.46051815805458,"gap_p90":177.455809993412,"gap_share_100":0.4387883133177989,"gap_share_200":0.055027782756766445,"group":"paper","index":0,"kind":"acting","mean":3805.0,"mean_length":1859.6666666666667,"median":3690.0,"sd":294.83045975611134,"td_error_pct":0.45609556328429135})";
// acting-selection at tiny scale, arm select/q-0.9
constexpr const char* kStoredSelection =
    R"({"chosen":0,"count":3,"games":2,"group":"q-0.9","kind":"selection","mean":2600.0,"means":[2600.0,2120.0,2015.0],"select":"best"})";
// pacman-small, arm teacher/qteach
constexpr const char* kStoredTeacher =
    R"({"intention":"unknown","kind":"teacher","mean_budget_finish":1.0,"mean_session_episodes":1.0,"name":"qteach","sessions":3,"teacher_kind":"qteach-off"})";
// a played game (its scores are integers), as the previous apps/play/game_record.cc wrote it
constexpr const char* kStoredGame =
    R"({"advice_used":4,"average_score":1230,"budget":4,"budget_finish_episode":0,"ending":"caught","hints_followed":3,"kind":"trial","length":812,"mean_training_score":1230,"mode":"hints","panel":"play","player":"p1","rules":"standard","score":1230,"step_ms":80,"student":"human","teacher":"importance:t=200"})";
// a job that threw before it had anything to report
constexpr const char* kStoredFailedJob = R"({"kind":"trial"})";

// Text as the store writes it: what a store of this build holds after a summary's ToJson().
template <typename Summary>
std::string Rewritten(const std::string& stored) {
  return Summary::FromJson(nlohmann::json::parse(stored), "record x/0").ToJson().dump();
}

TEST(StoreSummariesTest, TrialRoundTrip) {
  TrialSummary s;
  s.panel = "low";
  s.student = "sarsa:depth";
  s.teacher = "importance:t=200";
  s.average_score = 2131.6666666666665;
  s.mean_training_score = 1277.375;
  s.advice_used = 50;
  s.budget_finish_episode = 7;
  s.acting_instance = 2;
  const nlohmann::json j = s.ToJson();
  EXPECT_EQ(TrialSummary::FromJson(j, "record a/0"), s);
  EXPECT_EQ(TrialSummary::FromJson(nlohmann::json::parse(j.dump()), "record a/0"), s);
  s.budget_finish_episode.reset();  // the budget lasted: null
  EXPECT_TRUE(s.ToJson().at("budget_finish_episode").is_null());
  EXPECT_EQ(TrialSummary::FromJson(s.ToJson(), "record a/0"), s);
}

TEST(StoreSummariesTest, GameRoundTrip) {
  TrialSummary s;
  s.panel = "play";
  s.student = "human";
  s.teacher = "importance:t=200";
  s.average_score = s.mean_training_score = 1230;
  s.advice_used = 4;
  s.budget_finish_episode = 0;
  GameFields& g = s.game.emplace();
  g.mode = "hints";
  g.player = "p1";
  g.rules = "standard";
  g.score = 1230;
  g.length = 812;
  g.budget = 4;
  g.hints_followed = 3;
  g.ending = "caught";
  g.step_ms = 80;
  const nlohmann::json j = s.ToJson();
  EXPECT_FALSE(j.contains("acting_instance"));
  EXPECT_TRUE(j.at("average_score").is_number_integer());  // a game's score is an integer
  EXPECT_EQ(TrialSummary::FromJson(nlohmann::json::parse(j.dump()), "record p/0"), s);
}

TEST(StoreSummariesTest, ActingRoundTripKeepsNaNAsNull) {
  ActingSummary s;
  s.group = "paper";
  s.index = 1;
  s.mean = 3805;
  s.sd = 294.83045975611134;
  s.cv = 0.07748500913432624;
  s.median = 3690;
  s.td_error_pct = 0.45609556328429135;
  s.mean_length = 1859.6666666666667;
  s.games = 3;
  s.gamma = 0.999;
  s.algorithm = "q";
  s.gap_p50 = 91.46051815805458;
  s.gap_p90 = 177.455809993412;
  s.gap_share_100 = 0.4387883133177989;
  s.gap_share_200 = kNaN;  // the store keeps a NaN as null
  const std::string text = s.ToJson().dump();
  EXPECT_NE(text.find("\"gap_share_200\":null"), std::string::npos) << text;
  const ActingSummary back = ActingSummary::FromJson(nlohmann::json::parse(text), "record a/1");
  EXPECT_TRUE(std::isnan(back.gap_share_200));
  EXPECT_EQ(back.ToJson().dump(), text);
  s.gap_share_200 = 0.05;
  EXPECT_EQ(ActingSummary::FromJson(s.ToJson(), "record a/1"), s);
}

TEST(StoreSummariesTest, SelectionAndTeacherRoundTrip) {
  SelectionSummary sel;
  sel.group = "q-custom";
  sel.select = "best";
  sel.chosen = 1;
  sel.mean = 2072;
  sel.games = 5;
  sel.count = 2;
  sel.means = {1960, 2072};
  EXPECT_EQ(SelectionSummary::FromJson(nlohmann::json::parse(sel.ToJson().dump()), "r"), sel);
  TeacherSummary t;
  t.name = "qteach";
  t.teacher_kind = "qteach-off";
  t.intention = "unknown";
  t.sessions = 3;
  t.mean_session_episodes = 10.5;
  t.mean_budget_finish = 1;
  EXPECT_EQ(TeacherSummary::FromJson(nlohmann::json::parse(t.ToJson().dump()), "r"), t);
}

TEST(StoreSummariesTest, ThePreviousRunnersRecordsReadBackToTheSameText) {
  EXPECT_EQ(Rewritten<TrialSummary>(kStoredTrial), kStoredTrial);
  EXPECT_EQ(Rewritten<TrialSummary>(kStoredUnfinishedTrial), kStoredUnfinishedTrial);
  EXPECT_EQ(Rewritten<ActingSummary>(kStoredActing), kStoredActing);
  EXPECT_EQ(Rewritten<SelectionSummary>(kStoredSelection), kStoredSelection);
  EXPECT_EQ(Rewritten<TeacherSummary>(kStoredTeacher), kStoredTeacher);
  EXPECT_EQ(Rewritten<TrialSummary>(kStoredGame), kStoredGame);
  const TrialSummary trial = TrialSummary::FromJson(nlohmann::json::parse(kStoredTrial), "r");
  EXPECT_EQ(trial.teacher, "early");
  EXPECT_EQ(trial.advice_used, 50);
  EXPECT_EQ(trial.budget_finish_episode, 1);
  EXPECT_EQ(trial.acting_instance, 0);
  EXPECT_DOUBLE_EQ(trial.average_score, 2131.6666666666665);
  EXPECT_FALSE(TrialSummary::FromJson(nlohmann::json::parse(kStoredUnfinishedTrial), "r")
                   .budget_finish_episode.has_value());
  const ActingSummary acting = ActingSummary::FromJson(nlohmann::json::parse(kStoredActing), "r");
  EXPECT_EQ(acting.group, "paper");
  EXPECT_EQ(acting.games, 3);
  EXPECT_DOUBLE_EQ(acting.gamma, 0.999);
  EXPECT_DOUBLE_EQ(acting.gap_share_200, 0.055027782756766445);
  const SelectionSummary selection =
      SelectionSummary::FromJson(nlohmann::json::parse(kStoredSelection), "r");
  EXPECT_EQ(selection.chosen, 0);
  EXPECT_EQ(selection.means, (std::vector<double>{2600.0, 2120.0, 2015.0}));
  const TeacherSummary teacher =
      TeacherSummary::FromJson(nlohmann::json::parse(kStoredTeacher), "r");
  EXPECT_EQ(teacher.teacher_kind, "qteach-off");
  EXPECT_EQ(teacher.sessions, 3);
  const TrialSummary game = TrialSummary::FromJson(nlohmann::json::parse(kStoredGame), "r");
  ASSERT_TRUE(game.game.has_value());
  EXPECT_EQ(game.game->hints_followed, 3);
  EXPECT_FALSE(game.acting_instance.has_value());
}

TEST(StoreSummariesTest, AFailedJobStoresItsKindOnly) {
  EXPECT_EQ(KindOnlySummary(TrialSummary::kKind).dump(), kStoredFailedJob);
  const nlohmann::json failed = nlohmann::json::parse(kStoredFailedJob);
  EXPECT_TRUE(HoldsOnlyKind(failed));
  EXPECT_TRUE(HoldsOnlyKind(nlohmann::json::object()));
  EXPECT_FALSE(HoldsOnlyKind(nlohmann::json::parse(kStoredTrial)));
  EXPECT_EQ(SummaryKind(failed, "r"), "trial");
  EXPECT_EQ(SummaryKind(nlohmann::json::object(), "r"), "");
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        SummaryKind({{"kind", 3}}, "record a/0");
      },
      {"record a/0", "'kind'", "expected a string"}));
}

TEST(StoreSummariesTest, ErrorsNameTheRecordAndTheKey) {
  nlohmann::json trial = nlohmann::json::parse(kStoredTrial);
  trial.erase("advice_used");
  EXPECT_TRUE(
      ThrowsErrorWith([&] { TrialSummary::FromJson(trial, "record early/3"); },
                      {"record early/3", "'advice_used' is missing", "expected an integer"}));
  trial = nlohmann::json::parse(kStoredTrial);
  trial["advice_used"] = 2.5;
  EXPECT_TRUE(ThrowsErrorWith([&] { TrialSummary::FromJson(trial, "record early/3"); },
                              {"record early/3", "'advice_used' is 2.5", "expected an integer"}));
  trial = nlohmann::json::parse(kStoredTrial);
  trial["panel"] = 7;
  EXPECT_TRUE(ThrowsErrorWith([&] { TrialSummary::FromJson(trial, "record early/3"); },
                              {"'panel' is 7", "expected a string"}));
  trial = nlohmann::json::parse(kStoredTrial);
  trial.erase("acting_instance");  // only a played game has none
  EXPECT_TRUE(ThrowsErrorWith([&] { TrialSummary::FromJson(trial, "record early/3"); },
                              {"'acting_instance' is missing"}));
  nlohmann::json acting = nlohmann::json::parse(kStoredActing);
  acting["mean"] = "high";
  EXPECT_TRUE(ThrowsErrorWith([&] { ActingSummary::FromJson(acting, "record acting/q/0"); },
                              {"record acting/q/0", "'mean' is \"high\"", "expected a number"}));
  nlohmann::json selection = nlohmann::json::parse(kStoredSelection);
  selection["means"] = {1.0, "x"};
  EXPECT_TRUE(ThrowsErrorWith([&] { SelectionSummary::FromJson(selection, "record s/0"); },
                              {"'means' is \"x\"", "expected a number"}));
  nlohmann::json teacher = nlohmann::json::parse(kStoredTeacher);
  teacher.erase("sessions");
  EXPECT_TRUE(ThrowsErrorWith([&] { TeacherSummary::FromJson(teacher, "record teacher/t/0"); },
                              {"record teacher/t/0", "'sessions' is missing"}));
  // a record of another kind is not read as this one
  EXPECT_TRUE(ThrowsErrorWith(
      [&] { TeacherSummary::FromJson(nlohmann::json::parse(kStoredTrial), "record early/3"); },
      {"record early/3", "'kind' is 'trial'", "expected 'teacher'"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { TrialSummary::FromJson(nlohmann::json::array(), "r/0"); },
                              {"r/0", "expected a JSON object"}));
}

}  // namespace
}  // namespace ltt
