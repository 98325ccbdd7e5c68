// One writer per store: a second ResultStore::Open for writing is refused at once while the
// first holds the store (by any name: the lock is the file's), readers still read, and a writer
// that dies (even by SIGKILL) leaves no lock behind. The lock is per open file, so two opens in
// this one process conflict too; a child process shows that the lock goes with its process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "ltt/store/merge.h"
#include "ltt/store/result_store.h"
#include "store_test_util.h"

namespace ltt {
namespace {

using testing::SampleManifest;
using testing::SampleTrial;
using testing::TempDir;
using testing::ThrowsErrorWith;

// The store's bytes with its -wal, which is where an open writer's commits are.
std::string StoreBytes(const std::string& path) {
  return testing::ReadBytes(path) + "|" + testing::ReadBytes(path + "-wal");
}

TEST(StoreLockTest, ASecondWriterIsRefusedAtOnceAndChangesNothing) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore first = ResultStore::Open(path, SampleManifest());
  first.Put(SampleTrial("arm", 0));
  const std::string before = StoreBytes(path);
  EXPECT_TRUE(ThrowsErrorWith(
      [&] { ResultStore::Open(path, SampleManifest()); },
      {path, "in use by another ltt process", "(pid " + std::to_string(getpid()) + ")"}));
  EXPECT_EQ(StoreBytes(path), before);
  first.Put(SampleTrial("arm", 1));  // the holder is unaffected by the refusal
  EXPECT_TRUE(first.Has("arm", 1));
}

TEST(StoreLockTest, ReadersReadWhileAWriterHoldsTheStore) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore writer = ResultStore::Open(path, SampleManifest());
  writer.Put(SampleTrial("arm", 0));
  EXPECT_TRUE(ResultStore::OpenReadOnly(path).Has("arm", 0));
  writer.Put(SampleTrial("arm", 1));
  EXPECT_EQ(ResultStore::OpenReadOnly(path).Finished().size(), 2u);
}

TEST(StoreLockTest, ClosingTheWriterFreesTheStoreAndLeavesNoLockFile) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore::Open(path, SampleManifest()).Put(SampleTrial("arm", 0));
  EXPECT_FALSE(std::filesystem::exists(path + ".lock"));
  ResultStore again = ResultStore::Open(path, SampleManifest());
  EXPECT_TRUE(again.Has("arm", 0));
  ResultStore moved = std::move(again);  // the lock moves with the store
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); }, {"in use"}));
}

TEST(StoreLockTest, AKilledWriterLeavesNoStaleLock) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // the child only opens, reports and waits to be killed; it never returns into gtest
    close(ready[0]);
    try {
      ResultStore store = ResultStore::Open(path, SampleManifest());
      store.Put(SampleTrial("arm", 0));
      const char ok = 'y';
      if (write(ready[1], &ok, 1) != 1) _exit(1);
      for (;;) pause();
    } catch (...) {
      _exit(1);
    }
  }
  close(ready[1]);
  char got = 0;
  ASSERT_EQ(read(ready[0], &got, 1), 1) << "the child could not open the store";
  close(ready[0]);
  EXPECT_TRUE(ThrowsErrorWith(
      [&] { ResultStore::Open(path, SampleManifest()); },
      {path, "in use by another ltt process", "(pid " + std::to_string(child) + ")"}));
  kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  // the lock file may still be there, but nothing holds it: the next run takes the store over
  ResultStore next = ResultStore::Open(path, SampleManifest());
  EXPECT_TRUE(next.Has("arm", 0));
  next.Put(SampleTrial("arm", 1));
}

// The lock is the file's, not its name's: through a symbolic link both runs started, through
// a hard link both ran to the end.
TEST(StoreLockTest, AStoreReachedByAnotherNameIsTheSameStore) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore writer = ResultStore::Open(path, SampleManifest());
  writer.Put(SampleTrial("arm", 0));
  std::filesystem::create_symlink(path, tmp.File("symlink.db"));
  std::filesystem::create_hard_link(path, tmp.File("hardlink.db"));
  const std::string dotted = (tmp.path() / "." / "run.db").string();
  for (const std::string& other : {tmp.File("symlink.db"), tmp.File("hardlink.db"), dotted})
    EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(other, SampleManifest()); },
                                {other, "in use by another ltt process"}))
        << other;
  writer.Put(SampleTrial("arm", 1));
}

// STORE.lock is a name like any other: a user's file of that name was overwritten with a pid
// and deleted. Now it is never written or removed (nor read as a lock: it holds no pid).
TEST(StoreLockTest, AUsersFileNamedLikeALockIsLeftAlone) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  testing::WriteBytes(path + ".lock", "my notes\n");
  ResultStore::Open(path, SampleManifest()).Put(SampleTrial("arm", 0));
  EXPECT_EQ(testing::ReadBytes(path + ".lock"), "my notes\n");
  EXPECT_TRUE(ResultStore::OpenReadOnly(path).Has("arm", 0));
}

// An older ltt locked STORE.lock beside the store and wrote its pid in it: while such a lock
// is held, the store is in use; left by a killed one, it goes.
TEST(StoreLockTest, AnOlderLttsLockFileThatIsHeldIsRespected) {
  TempDir tmp;
  const std::string path = tmp.File("run.db");
  ResultStore::Open(path, SampleManifest()).Put(SampleTrial("arm", 0));
  const std::string before = testing::ReadBytes(path);
  testing::WriteBytes(path + ".lock", "4242\n");
  const int fd = open((path + ".lock").c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  EXPECT_TRUE(ThrowsErrorWith([&] { ResultStore::Open(path, SampleManifest()); },
                              {path, "in use by another ltt process", "(pid 4242)"}));
  EXPECT_EQ(testing::ReadBytes(path), before);
  close(fd);
  // no longer held: an older ltt's stale lock file, removed as that ltt would have removed it
  EXPECT_TRUE(ResultStore::Open(path, SampleManifest()).Has("arm", 0));
  EXPECT_FALSE(std::filesystem::exists(path + ".lock"));
}

TEST(StoreLockTest, AMergeRefusesAnOutputAnotherProcessWrites) {
  TempDir tmp;
  const std::string input = tmp.File("shard.db");
  ResultStore::Open(input, SampleManifest()).Put(SampleTrial("arm", 0));
  const std::string out = tmp.File("merged.db");
  {
    // a run writing the same name holds it; the merge must not build a store beside it
    ResultStore writer = ResultStore::Open(out, SampleManifest());
    EXPECT_TRUE(ThrowsErrorWith([&] { MergeStores(out, {input}); },
                                {out, "in use by another ltt process"}));
  }
  std::filesystem::remove(out);
  MergeStores(out, {input});
  EXPECT_TRUE(ResultStore::OpenReadOnly(out).Has("arm", 0));
  EXPECT_FALSE(std::filesystem::exists(out + ".lock"));
}

}  // namespace
}  // namespace ltt
