// Runs the real `ltt` binary on a synthetic store: stats --json, export --csv, merge, and
// the one-line error of a missing store.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "ltt/store/records.h"
#include "test_store.h"

namespace ltt {
namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result Ltt(const testing::TempDir& dir, const std::string& args) {
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  const std::string command =
      std::string("'") + LTT_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

TEST(CliTest, StatsJsonParses) {
  testing::TempDir dir;
  const std::string store = dir.File("s.db");
  testing::WriteStore(store, testing::ThreeArms());
  const Result r = Ltt(dir, "stats '" + store + "' --json --baseline a --resamples 200");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["store"], store);
  EXPECT_EQ(j["arms"].size(), 3u);
  EXPECT_EQ(j["panels"][0]["comparisons"].size(), 3u);
  EXPECT_EQ(j["improvements"].size(), 2u);
  EXPECT_EQ(j["resamples"], 200);
  const Result text = Ltt(dir, "stats '" + store + "'");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("student arms"), std::string::npos);
}

TEST(CliTest, ExportWritesTheCsvFiles) {
  testing::TempDir dir;
  const std::string store = dir.File("s.db");
  testing::WriteStore(store, testing::ThreeArms());
  const std::string csv = dir.File("csv");
  const Result r = Ltt(dir, "export '" + store + "' --csv '" + csv + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"trials.csv", "curves.csv", "episodes.csv"}) {
    const std::string path = (std::filesystem::path(csv) / name).string();
    EXPECT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
  }
}

TEST(CliTest, MergeReportsWhatTheOutputHolds) {
  testing::TempDir dir;
  std::vector<TrialRecord> all = testing::ThreeArms(), first, second;
  for (const TrialRecord& rec : all) (rec.arm == "a" ? first : second).push_back(rec);
  testing::WriteStore(dir.File("s0.db"), first);
  testing::WriteStore(dir.File("s1.db"), second);
  const std::string out = dir.File("merged.db");
  const Result r =
      Ltt(dir, "merge '" + out + "' '" + dir.File("s0.db") + "' '" + dir.File("s1.db") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("16 trials (1 failed), 0 artifacts"), std::string::npos) << r.out;
}

TEST(CliTest, BadInputIsOneErrorLine) {
  testing::TempDir dir;
  const Result missing = Ltt(dir, "stats '" + dir.File("missing.db") + "'");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "ltt: error: " + dir.File("missing.db") + ": no such store\n");
  const std::string store = dir.File("s.db");
  testing::WriteStore(store, testing::ThreeArms());
  const Result metric = Ltt(dir, "stats '" + store + "' --metric nope");
  EXPECT_EQ(metric.code, 2);
  EXPECT_NE(metric.err.find("ltt: error: unknown metric 'nope'"), std::string::npos) << metric.err;
}

}  // namespace
}  // namespace ltt
