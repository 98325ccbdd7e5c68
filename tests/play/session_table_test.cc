// The session table alone: limits, idle expiry, and that every game that ends is stored once.
#include "play/session_table.h"

#include <gtest/gtest.h>

#include "play_test_config.h"
#include "temp_dir.h"

namespace ltt::play {
namespace {

TEST(SessionTable, IdleGamesAreEndedAndStoredAsAbandoned) {
  ltt::testing::TempDir dir;
  const std::string path = dir.File("idle.db");
  {
    StudyStore store(path, "test", "test");
    TableOptions o;
    o.idle_seconds = 30;
    SessionTable table(testing::TestConfig("none"), o, &store);
    const std::string id = *table.Create("");
    table.With(id, [](PlaySession& s) { s.Step(); });
    EXPECT_EQ(table.ExpireIdle(SessionTable::Clock::now() + std::chrono::seconds(10)), 0);
    EXPECT_EQ(table.ExpireIdle(SessionTable::Clock::now() + std::chrono::seconds(31)), 1);
    EXPECT_EQ(table.size(), 0);
    EXPECT_FALSE(table.With(id, [](PlaySession&) {}));
    store.Flush();
    EXPECT_EQ(store.written(), 1);
  }
  const std::vector<TrialRecord> trials = ResultStore::OpenReadOnly(path).Load();
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_TRUE(trials[0].failed);
  EXPECT_NE(trials[0].error.find("idle"), std::string::npos);
  EXPECT_EQ(trials[0].summary["player"], "tester");
}

TEST(SessionTable, TickStepsEveryRunningGameAndStoresEachEndOnce) {
  ltt::testing::TempDir dir;
  StudyStore store(dir.File("tick.db"), "test", "test");
  SessionTable table(testing::TestConfig("none"), {}, &store);
  const std::string a = *table.Create("a"), b = *table.Create("b");
  table.With(b, [](PlaySession& s) { s.SetPaused(true); });
  EXPECT_EQ(table.Tick(), 1);
  int stepped = 0;
  while (table.Tick() > 0) ++stepped;  // until a's game is over
  EXPECT_GT(stepped, 10);
  for (int i = 0; i < 5; ++i) table.Tick();
  table.Remove(b, "left");
  store.Flush();
  EXPECT_EQ(store.written(), 2);
  EXPECT_EQ(table.games_ended(), 2);
}

TEST(SessionTable, GameSeedsFollowTheRootSeed) {
  SessionTable one(testing::TestConfig("none"), {}, nullptr);
  SessionTable two(testing::TestConfig("none"), {}, nullptr);
  std::uint64_t s1 = 0, s2 = 0, s3 = 0;
  one.With(*one.Create(""), [&](PlaySession& s) { s1 = s.seed(); });
  one.With(*one.Create(""), [&](PlaySession& s) { s2 = s.seed(); });
  two.With(*two.Create(""), [&](PlaySession& s) { s3 = s.seed(); });
  EXPECT_EQ(s1, s3);  // game k of every run has the same seed
  EXPECT_NE(s1, s2);
}

}  // namespace
}  // namespace ltt::play
