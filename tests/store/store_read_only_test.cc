// Reading a store never writes beside it: stats, export and report leave no -wal or -shm file
// next to a store they only read, and read a store in a folder they may not write to. Tests
// often run as root, for whom permissions are not enforced; there a child process gives up
// root (becomes "nobody") so that the read-only folder is read-only for it too.
#include <grp.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "ltt/store/result_store.h"
#include "store_test_util.h"

namespace ltt {
namespace {

namespace fs = std::filesystem;
using testing::SampleManifest;
using testing::SampleTrial;
using testing::TempDir;

constexpr uid_t kNobody = 65534;

bool HasWalOrShm(const std::string& path) {
  return fs::exists(path + "-wal") || fs::exists(path + "-shm");
}

// A store of three trials, closed, so it rests on disk as a writer leaves it.
void WriteStore(const std::string& path) {
  ResultStore store = ResultStore::Open(path, SampleManifest());
  for (int t = 0; t < 3; ++t) store.Put(SampleTrial("arm", t));
}

// What `body` returns, run in a child process without root's rights when this is root.
// Returns "" when the child could not give up root (then the caller skips).
std::string AsUnprivileged(const std::function<std::string()>& body) {
  int out[2];
  if (pipe(out) != 0) return "pipe failed";
  const pid_t child = fork();
  if (child < 0) return "fork failed";
  if (child == 0) {
    close(out[0]);
    std::string result;
    if (geteuid() == 0 &&
        (setgroups(0, nullptr) != 0 || setgid(kNobody) != 0 || setuid(kNobody) != 0)) {
      result = "";
    } else {
      try {
        result = body();
      } catch (const std::exception& e) {
        result = std::string("error: ") + e.what();
      }
      if (result.empty()) result = "(empty)";
    }
    const auto n = write(out[1], result.data(), result.size());
    _exit(n == static_cast<ssize_t>(result.size()) ? 0 : 1);
  }
  close(out[1]);
  std::string result;
  char buf[256];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;)
    result.append(buf, static_cast<std::size_t>(n));
  close(out[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return result;
}

// A folder the unprivileged child can enter and read but not write, holding a copy of `store`.
std::string ReadOnlyCopy(const TempDir& tmp, const std::string& store) {
  const fs::path dir = tmp.path() / "read-only";
  fs::create_directory(dir);
  const std::string copy = (dir / "run.db").string();
  fs::copy_file(store, copy);
  chmod(copy.c_str(), 0444);
  chmod(dir.c_str(), 0555);
  chmod(tmp.path().c_str(), 0755);  // so "nobody" may pass through the test's folder
  return copy;
}

std::string ReadSummary(const std::string& path) {
  const ResultStore store = ResultStore::OpenReadOnly(path);
  return std::to_string(store.Load().size()) + " trials, " + store.manifest().config_hash +
         (HasWalOrShm(path) ? ", -wal or -shm beside it" : "");
}

TEST(ReadOnlyStoreTest, ReadingLeavesNoWalOrShmFiles) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  WriteStore(path);
  ASSERT_FALSE(HasWalOrShm(path)) << "a closed writer leaves its store in one file";
  const std::string before = testing::ReadBytes(path);
  {
    const ResultStore store = ResultStore::OpenReadOnly(path);
    EXPECT_EQ(store.Load().size(), 3u);
    EXPECT_FALSE(HasWalOrShm(path)) << "not even while the reader is open";
  }
  EXPECT_FALSE(HasWalOrShm(path));
  EXPECT_EQ(testing::ReadBytes(path), before);
}

// A store in WAL mode copied without its -wal (or left so by an older ltt): reading it in a
// writable folder created empty -wal and -shm files beside it and left them there.
TEST(ReadOnlyStoreTest, AStoreInWalModeWithoutItsWalIsReadLeavingNothingBesideIt) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  WriteStore(path);
  testing::RawExec(path, "PRAGMA journal_mode = WAL");
  ASSERT_EQ(testing::RawText(path, "PRAGMA journal_mode"), "wal");
  ASSERT_FALSE(HasWalOrShm(path));
  const std::string before = testing::ReadBytes(path);
  EXPECT_EQ(ReadSummary(path), "3 trials, abc123");
  EXPECT_FALSE(HasWalOrShm(path));
  EXPECT_EQ(testing::ReadBytes(path), before);
}

TEST(ReadOnlyStoreTest, AStoreInAReadOnlyFolderIsRead) {
  TempDir tmp;
  WriteStore(tmp.File("run.db"));
  const std::string copy = ReadOnlyCopy(tmp, tmp.File("run.db"));
  const std::string result = AsUnprivileged([&] { return ReadSummary(copy); });
  if (result.empty()) GTEST_SKIP() << "running as root and cannot give up root to test this";
  EXPECT_EQ(result, "3 trials, abc123");
  chmod(fs::path(copy).parent_path().c_str(), 0755);  // so the TempDir can be removed
}

// A store left in WAL mode (as every ltt before this one left its stores, and as a writer
// leaves it while a reader kept it open) needs -shm and -wal files to be read normally, which
// a read-only folder cannot hold: such a store is read as an immutable file there.
TEST(ReadOnlyStoreTest, AStoreLeftInWalModeInAReadOnlyFolderIsRead) {
  TempDir tmp;
  WriteStore(tmp.File("run.db"));
  testing::RawExec(tmp.File("run.db"), "PRAGMA journal_mode = WAL");
  ASSERT_EQ(testing::RawText(tmp.File("run.db"), "PRAGMA journal_mode"), "wal");
  ASSERT_FALSE(HasWalOrShm(tmp.File("run.db")));
  const std::string copy = ReadOnlyCopy(tmp, tmp.File("run.db"));
  const std::string result = AsUnprivileged([&] { return ReadSummary(copy); });
  if (result.empty()) GTEST_SKIP() << "running as root and cannot give up root to test this";
  EXPECT_EQ(result, "3 trials, abc123");
  chmod(fs::path(copy).parent_path().c_str(), 0755);
}

// The immutable read is built as a URI from the path; a path with URI characters in it still
// names the file it names.
TEST(ReadOnlyStoreTest, AnOddlyNamedStoreInAReadOnlyFolderIsRead) {
  TempDir tmp;
  const std::string odd = tmp.File("file:a b?c=1#d%20.db");
  WriteStore(odd);
  testing::RawExec(odd, "PRAGMA journal_mode = WAL");
  const fs::path dir = tmp.path() / "read-only";
  fs::create_directory(dir);
  const std::string copy = (dir / "file:a b?c=1#d%20.db").string();
  fs::copy_file(odd, copy);
  chmod(dir.c_str(), 0555);
  chmod(tmp.path().c_str(), 0755);
  const std::string result = AsUnprivileged([&] { return ReadSummary(copy); });
  if (result.empty()) GTEST_SKIP() << "running as root and cannot give up root to test this";
  EXPECT_EQ(result, "3 trials, abc123");
  chmod(dir.c_str(), 0755);
}

}  // namespace
}  // namespace ltt
