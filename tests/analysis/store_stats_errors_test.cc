// The bad inputs of `ltt stats`: each is one ltt::Error naming the thing and what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ltt/analysis/store_stats.h"
#include "ltt/core/error.h"
#include "test_store.h"

namespace ltt {
namespace {

template <typename F>
::testing::AssertionResult ThrowsWith(F&& call, std::initializer_list<std::string> words) {
  try {
    call();
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& word : words) {
      if (what.find(word) == std::string::npos) {
        return ::testing::AssertionFailure() << "\"" << what << "\" lacks \"" << word << "\"";
      }
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no ltt::Error";
}

TEST(StoreStatsErrorsTest, MissingFileAndNotAStore) {
  testing::TempDir dir;
  const std::string missing = dir.File("missing.db");
  EXPECT_TRUE(ThrowsWith([&] { StatsForStore(missing, {}); }, {missing, "no such store"}));
  const std::string text = dir.File("notes.txt");
  std::ofstream(text) << "this is not a database, just some words long enough to look at\n";
  EXPECT_TRUE(ThrowsWith([&] { StatsForStore(text, {}); }, {text, "not an ltt result store"}));
}

TEST(StoreStatsErrorsTest, EmptyStore) {
  testing::TempDir dir;
  const std::string path = dir.File("empty.db");
  testing::WriteStore(path, {});
  EXPECT_TRUE(ThrowsWith([&] { StatsForStore(path, {}); },
                         {path, "no records", "expected at least one trial"}));
}

TEST(StoreStatsErrorsTest, UnknownBaselineNamesTheArms) {
  StatsOptions o;
  o.store = "s.db";
  o.baseline = "nope";
  EXPECT_TRUE(ThrowsWith([&] { ComputeStoreStats(testing::ThreeArms(), o); },
                         {"s.db", "--baseline 'nope'", "expected one of: a, b, c"}));
}

TEST(StoreStatsErrorsTest, UnknownMetricAndBadResamples) {
  StatsOptions o;
  o.metric = "score";
  EXPECT_TRUE(ThrowsWith([&] { ComputeStoreStats(testing::ThreeArms(), o); },
                         {"unknown metric 'score'", "average_score, mean_training_score or auc"}));
  // a bad flag is reported before the store is even opened
  EXPECT_TRUE(ThrowsWith([&] { StatsForStore("/no/such/store.db", o); }, {"unknown metric"}));
  o.metric = "auc";
  o.resamples = 0;
  EXPECT_TRUE(ThrowsWith([&] { ComputeStoreStats(testing::ThreeArms(), o); },
                         {"--resamples is 0", "at least 1"}));
}

TEST(StoreStatsErrorsTest, RecordsThatBreakTheContractAreNamed) {
  std::vector<TrialRecord> records = testing::ThreeArms();
  records[4].summary.erase("average_score");  // b/1
  StatsOptions o;
  o.store = "s.db";
  EXPECT_TRUE(
      ThrowsWith([&] { ComputeStoreStats(records, o); },
                 {"s.db", "record b/1", "'average_score' is missing", "expected a number"}));
  records = testing::ThreeArms();
  records[0].summary["advice_used"] = "lots";
  EXPECT_TRUE(ThrowsWith([&] { ComputeStoreStats(records, o); },
                         {"record a/0", "'advice_used' is \"lots\""}));
  records = testing::ThreeArms();
  records[3].summary["panel"] = "other";  // a/1 in another panel than a/0
  EXPECT_TRUE(ThrowsWith([&] { ComputeStoreStats(records, o); },
                         {"record a/1", "'panel' is 'other'", "one value for arm a"}));
  records = testing::ThreeArms();
  records[0].curve.clear();
  o.metric = "auc";
  EXPECT_TRUE(
      ThrowsWith([&] { ComputeStoreStats(records, o); }, {"record a/0 has no learning curve"}));
}

}  // namespace
}  // namespace ltt
