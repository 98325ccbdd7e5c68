// One game driven step by step, without a server: hints, budget, obey mode, the record, and
// the study store that keeps games as trials (read back as `ltt stats` reads them).
#include "play/play_session.h"

#include <gtest/gtest.h>

#include "ltt/domains/pacman/engine/state_string.h"
#include "play/study_store.h"
#include "play_test_config.h"
#include "temp_dir.h"

namespace ltt::play {
namespace {

using testing::TestConfig;

// A direction the player never takes on purpose: opposite to where the hint points, so a
// hint is never followed by chance.
Move Against(Move m) { return Opposite(m); }

TEST(PlaySession, EarlyAdvisingHintsAtOnceAndSpendsOnePerHint) {
  PlaySession s(TestConfig("early", 3), 1, "p");
  EXPECT_EQ(s.budget_left(), 3);
  ASSERT_TRUE(s.Step());
  ASSERT_TRUE(s.hint().has_value());
  EXPECT_EQ(s.hint()->step, 0);
  EXPECT_EQ(s.budget_left(), 2);
  for (int i = 0; i < 10; ++i) s.Step();
  EXPECT_EQ(s.budget_left(), 0);
  EXPECT_EQ(s.hints_used(), 3);
}

TEST(PlaySession, NoTeacherNoHintNoBudget) {
  PlaySession s(TestConfig("none"), 1, "p");
  for (int i = 0; i < 50 && s.Step();) ++i;
  EXPECT_FALSE(s.hint().has_value());
  EXPECT_FALSE(s.budget_left().has_value());
  EXPECT_EQ(s.hints_used(), 0);
}

TEST(PlaySession, BudgetFallsOnlyOnHints) {
  // importance with a threshold no state reaches: consulted every step, never a hint
  PlaySession quiet(TestConfig("importance:t=1000000000", 5), 1, "p");
  for (int i = 0; i < 100; ++i) quiet.Step();
  EXPECT_EQ(quiet.budget_left(), 5);
  EXPECT_EQ(quiet.hints_used(), 0);
  // importance at t=0: every state with any gap is a hint, and each one costs exactly one
  PlaySession eager(TestConfig("importance:t=0", 1000), 1, "p");
  int hints = 0;
  for (int i = 0; i < 100 && !eager.over(); ++i) {
    eager.Step();
    if (eager.hint() && eager.hint()->step == eager.state().total_time - 1) ++hints;
  }
  EXPECT_GT(hints, 0);
  EXPECT_EQ(eager.hints_used(), hints);
  EXPECT_EQ(*eager.budget_left(), 1000 - hints);
}

TEST(PlaySession, HintModeLeavesTheMoveToThePlayer) {
  PlaySession s(TestConfig("early", 1), 1, "p");
  s.SetKey(Move::kRight);
  s.Step();
  ASSERT_TRUE(s.hint());
  const Move hint = s.hint()->move;
  s.SetKey(Against(hint));
  for (int i = 0; i < 20; ++i) s.Step();
  const GameRecord r = s.TakeRecord();
  ASSERT_TRUE(r.steps[0].hint.has_value());
  EXPECT_EQ(r.steps[0].move, Move::kRight);  // the key, not the hint
}

TEST(PlaySession, ObeyModeGivesTheHintControl) {
  // the same game twice: with a key against the first hint, once as a hint, once obeyed
  auto run = [](HintMode mode) {
    PlaySession s(TestConfig("early", 1, mode), 1, "p");
    PlaySession probe(TestConfig("early", 1), 1, "p");
    probe.Step();
    s.SetKey(Against(probe.hint()->move));
    s.Step();
    return std::make_pair(s.TakeRecord().steps[0], probe.hint()->move);
  };
  const auto [hinted, hint] = run(HintMode::kHint);
  const auto [obeyed, same_hint] = run(HintMode::kObey);
  EXPECT_EQ(hint, same_hint);
  EXPECT_EQ(hinted.move, Against(hint));
  EXPECT_EQ(obeyed.move, hint);
}

TEST(PlaySession, FollowedMeansTheKeyWasTheHintWhileItWasShown) {
  PlaySession probe(TestConfig("early", 1), 1, "p");
  probe.Step();
  const Move hint = probe.hint()->move;
  PlaySession followed(TestConfig("early", 1), 1, "p");
  followed.SetKey(Against(hint));
  followed.Step();
  followed.SetKey(hint);  // pressed a few steps later, while the arrow is still drawn
  for (int i = 0; i < 3; ++i) followed.Step();
  PlaySession ignored(TestConfig("early", 1), 1, "p");
  ignored.SetKey(Against(hint));
  for (int i = 0; i < 30; ++i) ignored.Step();
  for (int i = 0; i < 30; ++i) followed.Step();
  const GameRecord a = followed.TakeRecord(), b = ignored.TakeRecord();
  EXPECT_TRUE(a.steps[0].followed);
  EXPECT_EQ(a.hints_followed, 1);
  EXPECT_FALSE(b.steps[0].followed);
  EXPECT_EQ(b.hints_followed, 0);
}

TEST(PlaySession, MistakeCorrectingTakesTheKeyAsTheIntention) {
  // a player holding one key: every hint corrects the move that key makes in its state
  PlaySession s(TestConfig("mistake:t=0", 1000), 1, "p");
  s.SetKey(Move::kUp);
  for (int i = 0; i < 300 && s.Step(); ++i) {
  }
  const GameRecord r = s.TakeRecord();
  const Game game(Maze::A());
  int hints = 0;
  for (const StepRecord& step : r.steps) {
    if (!step.hint) continue;
    ++hints;
    const GameState state = ParseState(game.maze(), step.state);
    EXPECT_NE(EffectiveMove(game, state, step.key), step.hint) << "step " << step.step;
  }
  EXPECT_GT(hints, 0);
  // the acting policy playing: it never errs by its own values, so it is never corrected
  auto c = TestConfig("mistake:t=0", 1000);
  c->agent = ReadPolicy(testing::ActingPolicyPath());
  PlaySession agent(c, 1, "p");
  for (int i = 0; i < 300 && agent.Step(); ++i) {
  }
  EXPECT_EQ(agent.hints_used(), 0);
}

TEST(PlaySession, GameEndsAndItsRecordHasEveryStep) {
  PlaySession s(TestConfig("early", 2), 3, "ann");
  int steps = 0;
  while (s.Step()) ++steps;
  ASSERT_TRUE(s.over());
  EXPECT_TRUE(s.complete());
  EXPECT_FALSE(s.Step());
  const GameRecord r = s.TakeRecord();
  EXPECT_EQ(r.length, steps);
  ASSERT_EQ(static_cast<int>(r.steps.size()), steps);
  EXPECT_EQ(r.hints, 2);
  EXPECT_EQ(r.player, "ann");
  EXPECT_EQ(r.condition, "early");
  EXPECT_FALSE(r.ending.empty());
  // the state strings are the engine's own: they parse back to the states played
  const GameState first = ParseState(*Maze::A(), r.steps[0].state);
  EXPECT_EQ(first.total_time, 0);
}

TEST(PlaySession, PausedGamesDoNotStep) {
  PlaySession s(TestConfig("none"), 1, "p");
  s.SetPaused(true);
  EXPECT_FALSE(s.Step());
  EXPECT_EQ(s.state().total_time, 0);
  s.SetPaused(false);
  EXPECT_TRUE(s.Step());
}

TEST(PlaySession, AnAgentPlaysItsOwnMoves) {
  auto c = TestConfig("early", 5, HintMode::kHint);
  c->agent = ReadPolicy(testing::ActingPolicyPath());
  c->agent_name = "acting";
  PlaySession s(c, 2, "p");
  s.SetKey(Move::kUp);
  int steps = 0;
  while (s.Step() && steps < 3000) ++steps;
  const GameRecord r = s.TakeRecord();
  EXPECT_EQ(r.condition, "agent/early");
  EXPECT_EQ(r.student, "agent:acting");
  // the agent is the acting policy itself: every hint is what it did anyway
  EXPECT_EQ(r.hints_followed, r.hints);
  EXPECT_GT(r.score, 200);
}

TEST(StepsText, RoundTrips) {
  GameRecord g;
  g.steps.push_back({0, "state-a", Move::kLeft, Move::kLeft, Move::kUp, true});
  g.steps.push_back({1, "state-b", Move::kLeft, Move::kLeft, std::nullopt, false});
  const std::vector<StepRecord> back = ParseStepsText(StepsText(g));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].hint, Move::kUp);
  EXPECT_TRUE(back[0].followed);
  EXPECT_FALSE(back[1].hint.has_value());
  EXPECT_EQ(back[1].state, "state-b");
}

GameRecord PlayedGame(const std::string& teacher, std::uint64_t seed, bool abandon = false) {
  PlaySession s(TestConfig(teacher, 4), seed, "p1");
  if (abandon) {
    for (int i = 0; i < 30; ++i) s.Step();
    s.Abandon("idle");
  } else {
    while (s.Step()) {
    }
  }
  return s.TakeRecord();
}

TEST(StudyStore, KeepsGamesAsTrialsOfTheirConditionWithTheirSteps) {
  ltt::testing::TempDir dir;
  const std::string path = dir.File("study.db");
  const GameRecord a = PlayedGame("early", 1), b = PlayedGame("early", 2);
  const GameRecord c = PlayedGame("none", 3), d = PlayedGame("none", 4, /*abandon=*/true);
  {
    StudyStore store(path, "test", "test");
    for (const GameRecord* g : {&a, &b, &c, &d}) store.Add(*g);
    store.Flush();
    EXPECT_EQ(store.written(), 4);
    EXPECT_EQ(store.errors(), 0);
  }
  const ResultStore read = ResultStore::OpenReadOnly(path);
  const std::vector<TrialRecord> trials = read.Load();
  ASSERT_EQ(trials.size(), 4u);
  EXPECT_EQ(trials[0].arm, "early");
  EXPECT_EQ(trials[0].trial, 0);
  EXPECT_EQ(trials[1].trial, 1);
  EXPECT_EQ(trials[0].summary["average_score"], a.score);
  EXPECT_EQ(trials[0].summary["advice_used"], a.hints);
  EXPECT_EQ(trials[0].summary["player"], "p1");
  EXPECT_FALSE(trials[2].failed);
  EXPECT_TRUE(trials[3].failed);  // abandoned: kept, but out of the means
  const auto steps = read.GetArtifact(StepsArtifactName("early", 1));
  ASSERT_TRUE(steps.has_value());
  EXPECT_EQ(ParseStepsText(*steps).size(), b.steps.size());
}

TEST(StudyStore, ReopeningAddsAfterWhatIsStoredAndSkipsLeftoverSteps) {
  ltt::testing::TempDir dir;
  const std::string path = dir.File("study.db");
  {
    StudyStore store(path, "test", "test");
    store.Add(PlayedGame("none", 1));
    store.Add(PlayedGame("none", 2, true));  // a failed trial Put() would replace
  }
  {
    // steps written by a process that crashed before writing their trial
    ResultStore raw = ResultStore::Open(path, [&] {
      ResultStore probe = ResultStore::OpenReadOnly(path);
      return probe.manifest();
    }());
    raw.PutArtifact(StepsArtifactName("none", 2), "step\tkey\tmove\thint\tfollowed\tstate\n");
  }
  {
    StudyStore store(path, "test", "test");
    store.Add(PlayedGame("none", 3));
  }
  const std::vector<TrialRecord> trials = ResultStore::OpenReadOnly(path).Load();
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].trial, 0);
  EXPECT_EQ(trials[1].trial, 1);
  EXPECT_TRUE(trials[1].failed);
  EXPECT_EQ(trials[2].trial, 3);
  EXPECT_EQ(trials[2].seed, 3u);
}

TEST(StudyStore, RefusesAnExperimentsStore) {
  ltt::testing::TempDir dir;
  const std::string path = dir.File("run.db");
  Manifest m;
  m.config_text = "something else";
  m.config_hash = "0123";
  { ResultStore::Open(path, m); }
  EXPECT_THROW(StudyStore(path, "test", "test"), Error);
}

}  // namespace
}  // namespace ltt::play
