#include "store_test_util.h"

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "ltt/core/error.h"

namespace ltt::testing {
namespace {

// Keeps a database handle closed on every path out of the raw helpers.
struct RawDb {
  explicit RawDb(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) ADD_FAILURE() << "cannot open " << path;
  }
  ~RawDb() { sqlite3_close(db); }
  sqlite3* db = nullptr;
};

}  // namespace

Manifest SampleManifest(const std::string& config_hash) {
  Manifest m;
  m.config_text = "[experiment]\nname = \"demo\"\ntrials = 3\n";
  m.config_hash = config_hash;
  m.ltt_version = "0.1.0";
  m.git_commit = "9b736a4";
  m.created_at = "2024-01-02T03:04:05Z";
  return m;
}

TrialRecord SampleTrial(const std::string& arm, int trial, std::uint64_t seed) {
  TrialRecord r;
  r.arm = arm;
  r.trial = trial;
  r.seed = seed;
  for (int i = 0; i < 3; ++i)
    r.curve.push_back({100 * i, 200.5 + trial + 0.1 * i, 30.25 / (i + 1), 10 * i + trial});
  for (int i = 0; i < 5; ++i)
    r.episodes.push_back({i, 150.0 + 0.3 * i * trial, 400 + i, i % 2 == 0 ? i : 0});
  r.summary = {{"average_score", 210.125 + trial},
               {"budget_finish_episode", 40 + trial},
               {"teacher", {{"updates", 12}, {"converged", true}}}};
  r.seconds = 1.5 + trial;
  return r;
}

TrialRecord FailedTrial(const std::string& arm, int trial, const std::string& error) {
  TrialRecord r;
  r.arm = arm;
  r.trial = trial;
  r.seed = 99;
  r.failed = true;
  r.error = error;
  r.episodes.push_back({0, 12.0, 30, 1});  // what ran before the failure
  r.seconds = 0.25;
  return r;
}

void RawExec(const std::string& path, const std::string& sql) {
  RawDb raw(path);
  char* message = nullptr;
  if (sqlite3_exec(raw.db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
    ADD_FAILURE() << sql << ": " << (message != nullptr ? message : "?");
  sqlite3_free(message);
}

std::string RawText(const std::string& path, const std::string& sql) {
  RawDb raw(path);
  sqlite3_stmt* stmt = nullptr;
  std::string value;
  if (sqlite3_prepare_v2(raw.db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW) {
    const unsigned char* text = sqlite3_column_text(stmt, 0);
    if (text != nullptr) value = reinterpret_cast<const char*>(text);
  } else {
    ADD_FAILURE() << sql << ": " << sqlite3_errmsg(raw.db);
  }
  sqlite3_finalize(stmt);
  return value;
}

long RawCount(const std::string& path, const std::string& table) {
  return std::stol(RawText(path, "SELECT count(*) FROM " + table));
}

::testing::AssertionResult ThrowsErrorWith(const std::function<void()>& f,
                                           std::initializer_list<std::string> words) {
  try {
    f();
  } catch (const Error& e) {
    const std::string message = e.what();
    for (const std::string& word : words) {
      if (message.find(word) == std::string::npos)
        return ::testing::AssertionFailure()
               << "message \"" << message << "\" lacks \"" << word << "\"";
    }
    return ::testing::AssertionSuccess() << message;
  }
  return ::testing::AssertionFailure() << "no ltt::Error was thrown";
}

}  // namespace ltt::testing
