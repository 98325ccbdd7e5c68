// What a store refuses: files that are not stores, missing folders, bad records; and that a
// write that fails part-way leaves nothing of itself behind.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "ltt/store/result_store.h"
#include "store_test_util.h"

namespace ltt {
namespace {

using testing::FailedTrial;
using testing::SampleManifest;
using testing::SampleTrial;
using testing::TempDir;
using testing::ThrowsErrorWith;

TEST(StoreErrorsTest, AGarbageFileIsNotAStore) {
  TempDir tmp;
  const std::string path = tmp.File("garbage.db");
  std::string garbage = "this is not a database\n";
  for (int i = 0; i < 200; ++i) garbage += static_cast<char>(i * 37 % 256);
  testing::WriteBytes(path, garbage);
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); }, {path, "not an ltt result store"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "not an ltt result store"}));
  EXPECT_EQ(testing::ReadBytes(path), garbage);
}

TEST(StoreErrorsTest, ATinyGarbageFileIsNotAStore) {
  TempDir tmp;
  const std::string path = tmp.File("tiny.db");
  testing::WriteBytes(path, "hi");
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); }, {path, "not an ltt result store"}));
}

TEST(StoreErrorsTest, AnotherSqliteDatabaseIsNotAStore) {
  TempDir tmp;
  const std::string path = tmp.File("other.db");
  testing::RawExec(path, "CREATE TABLE notes (text TEXT); INSERT INTO notes VALUES ('keep me')");
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); },
                              {path, "not an ltt result store", "no table"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "not an ltt result store"}));
  EXPECT_EQ(testing::RawText(path, "SELECT text FROM notes"), "keep me");
  EXPECT_EQ(testing::RawText(path, "PRAGMA journal_mode"), "delete") << "left as it was";
}

TEST(StoreErrorsTest, AnEmptyFileIsNoStoreToReadButBecomesOneWhenOpenedToWrite) {
  TempDir tmp;
  const std::string path = tmp.File("empty.db");
  testing::WriteBytes(path, "");
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); }, {path, "not an ltt result store"}));
  ResultStore::Open(path, SampleManifest()).Put(SampleTrial("arm", 0));
  EXPECT_TRUE(ResultStore::OpenReadOnly(path).Has("arm", 0));
}

TEST(StoreErrorsTest, ANewerSchemaVersionIsRefused) {
  TempDir tmp;
  const std::string path = tmp.File("future.db");
  ResultStore::Open(path, SampleManifest());
  testing::RawExec(path, "PRAGMA user_version = 2");
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); },
                              {path, "schema version 2", "newer"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); }, {"newer"}));
}

TEST(StoreErrorsTest, AStoreWithATableMissingIsRefused) {
  TempDir tmp;
  const std::string path = tmp.File("broken.db");
  ResultStore::Open(path, SampleManifest());
  testing::RawExec(path, "DROP TABLE artifacts");
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); },
                              {path, "not an ltt result store", "artifacts"}));
}

TEST(StoreErrorsTest, AMissingDirectoryIsAClearError) {
  TempDir tmp;
  const std::string path = (tmp.path() / "no" / "such" / "run.db").string();
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "directory", "does not exist"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); }, {path, "no such store"}));
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "no"));
}

TEST(StoreErrorsTest, ADirectoryIsNotAStore) {
  TempDir tmp;
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(tmp.path().string(), SampleManifest()); },
                              {"is a directory"}));
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::OpenReadOnly(tmp.path().string()); }, {"is a directory"}));
}

TEST(StoreErrorsTest, BadRecordsAndManifestsAreRefused) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest("")); }, {path, "config_hash"}));
  Manifest bad_shard = SampleManifest();
  bad_shard.shard_index = 2;
  bad_shard.shard_count = 2;
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, bad_shard); }, {"shard 2 of 2"}));
  EXPECT_FALSE(std::filesystem::exists(path)) << "nothing is created for a refused manifest";

  ResultStore store = ResultStore::Open(path, SampleManifest());
  TrialRecord no_arm = SampleTrial("", 0);
  EXPECT_TRUE(ThrowsErrorWith([&] { store.Put(no_arm); }, {"no arm name"}));
  TrialRecord array_summary = SampleTrial("arm", 0);
  array_summary.summary = nlohmann::json::array({1, 2});
  EXPECT_TRUE(ThrowsErrorWith([&] { store.Put(array_summary); }, {"arm/0", "JSON object"}));
  TrialRecord bad_utf8 = SampleTrial("arm", 0);
  bad_utf8.summary["note"] = std::string("\xff\xfe");
  EXPECT_TRUE(ThrowsErrorWith([&] { store.Put(bad_utf8); }, {"arm/0"}));
  EXPECT_TRUE(store.Load().empty());
}

// A trigger makes the fourth episode row fail, as a crash or a full disk would mid-trial.
TEST(StoreErrorsTest, APutThatFailsPartWayLeavesNothingOfItself) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore::Open(path, SampleManifest()).Put(FailedTrial("arm", 0, "first try"));
  testing::RawExec(path,
                   "CREATE TRIGGER fail_midway BEFORE INSERT ON episodes WHEN NEW.idx = 3 "
                   "BEGIN SELECT RAISE(ABORT, 'injected failure'); END");
  ResultStore store = ResultStore::Open(path, SampleManifest());
  EXPECT_TRUE(ThrowsErrorWith([&] { store.Put(SampleTrial("arm", 0)); }, {"injected failure"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { store.Put(SampleTrial("arm", 1)); }, {"injected failure"}));
  // the failed trial it was replacing is still there, whole; the new one left no rows
  EXPECT_EQ(store.Get("arm", 0), FailedTrial("arm", 0, "first try"));
  EXPECT_FALSE(store.Get("arm", 1).has_value());
  EXPECT_EQ(testing::RawCount(path, "trials"), 1);
  EXPECT_EQ(testing::RawCount(path, "curve_points"), 0);
  EXPECT_EQ(testing::RawCount(path, "episodes"), 1);
  // and the connection is usable afterwards: no transaction was left open
  TrialRecord short_trial = SampleTrial("arm", 2);
  short_trial.episodes.resize(2);
  store.Put(short_trial);
  EXPECT_EQ(store.Get("arm", 2), short_trial);
}

// A bit flipped on disk in a table a resumed run never looks at (it only asks which trials
// are stored) must still stop the run: it would add trials to a store stats cannot read.
TEST(StoreErrorsTest, ACorruptStoreIsRefusedWhenOpenedToWrite) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  {
    ResultStore store = ResultStore::Open(path, SampleManifest());
    for (int t = 0; t < 20; ++t) store.Put(SampleTrial("arm", t));
  }
  const long page_size = std::stol(testing::RawText(path, "PRAGMA page_size"));
  const long root = std::stol(
      testing::RawText(path, "SELECT rootpage FROM sqlite_master WHERE name = 'episodes'"));
  std::string bytes = testing::ReadBytes(path);
  ASSERT_GT(bytes.size(), static_cast<std::size_t>(root * page_size));
  bytes[static_cast<std::size_t>((root - 1) * page_size)] ^= 0x40;  // the page's type byte
  testing::WriteBytes(path, bytes);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "corrupt store: "}));
  try {
    ResultStore::Open(path, SampleManifest());
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
  EXPECT_EQ(testing::ReadBytes(path), bytes);
}

// head -c -1 of a store: SQLite reads the missing byte as a zero and quick_check does not see
// it, so export printed a changed value and run went on adding to it. Every reader and the
// writer refuse a file that is not exactly its pages.
TEST(StoreErrorsTest, AStoreCutShortIsRefusedByReadersAndWriters) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  {
    ResultStore store = ResultStore::Open(path, SampleManifest());
    for (int t = 0; t < 5; ++t) store.Put(SampleTrial("arm", t));
  }
  std::string bytes = testing::ReadBytes(path);
  bytes.pop_back();
  testing::WriteBytes(path, bytes);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); },
                              {path, "corrupt store", "cut short"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "corrupt store", "cut short"}));
  EXPECT_EQ(testing::ReadBytes(path), bytes);
}

// A byte flipped in a trial's JSON: stats, export and merge refused the store, but run, which
// only asks which trials are stored, took the trial as done. Now every opener checks every
// record the same way.
TEST(StoreErrorsTest, ATrialWhoseRecordDoesNotReadIsRefusedByEveryOpener) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  {
    ResultStore store = ResultStore::Open(path, SampleManifest());
    for (int t = 0; t < 3; ++t) store.Put(SampleTrial("arm", t));
  }
  testing::RawExec(path, "UPDATE trials SET summary = replace(summary, ':', ';') WHERE trial = 1");
  const std::string bytes = testing::ReadBytes(path);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(path); },
                              {path, "corrupt store", "arm/1", "unreadable summary"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "corrupt store", "arm/1", "unreadable summary"}));
  testing::RawExec(path, "UPDATE trials SET summary = '[1, 2]' WHERE trial = 1");
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "corrupt store", "arm/1", "not a JSON object"}));
}

// A FIFO given as a store hung stats and export for ever; /dev/null given to run got a
// /dev/null-journal beside it. Neither is opened now.
TEST(StoreErrorsTest, AStorePathThatIsNotARegularFileIsRefusedUnopened) {
  TempDir tmp;
  const std::string fifo = tmp.File("store.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::OpenReadOnly(fifo); }, {fifo, "it is a FIFO"}));
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ResultStore::Open(fifo, SampleManifest()); }, {fifo, "it is a FIFO"}));
  std::filesystem::create_symlink(tmp.File("nowhere.db"), tmp.File("dangling.db"));
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(tmp.File("dangling.db"), SampleManifest()); },
                              {tmp.File("dangling.db"), "symbolic link to nothing"}));
  EXPECT_FALSE(std::filesystem::exists(tmp.File("nowhere.db")));
  const std::string device = tmp.File("null.db");
  std::filesystem::create_symlink("/dev/null", device);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(device, SampleManifest()); },
                              {device, "it is a character device"}));
  EXPECT_FALSE(std::filesystem::exists(device + "-journal"));
}

// A new store that could not be made (here: a file-size limit of 0 bytes, as a full disk)
// used to stay behind as an empty file. What the failed Open made goes again; a store that
// was there is kept.
TEST(StoreErrorsTest, ANewStoreThatCannotBeWrittenLeavesNothingBehind) {
  TempDir tmp;
  const std::string path = tmp.File("new.db");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit none = old_limit;
  none.rlim_cur = 0;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &none), 0);
  const bool threw = ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); }, {path});
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path()))
    left.push_back(entry.path().filename().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

}  // namespace
}  // namespace ltt
