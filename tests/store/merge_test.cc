// Merging shard stores: the merge of shards equals one store with every trial, and every
// refusal leaves no output behind.
#include "ltt/store/merge.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <optional>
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

std::vector<TrialRecord> AllTrials() {
  std::vector<TrialRecord> trials;
  for (const char* arm : {"teacher", "baseline"})
    for (int t = 0; t < 4; ++t) trials.push_back(SampleTrial(arm, t, 500u + trials.size()));
  trials.push_back(FailedTrial("teacher", 4, "out of memory"));
  return trials;
}

Manifest Shard(int index, int count, const std::string& hash = "abc123") {
  Manifest m = SampleManifest(hash);
  m.shard_index = index;
  m.shard_count = count;
  return m;
}

// Shard i of n holds the trials whose position % n == i, plus the shared teacher artifact.
void WriteShards(const TempDir& tmp, int count) {
  const std::vector<TrialRecord> trials = AllTrials();
  for (int i = 0; i < count; ++i) {
    ResultStore shard =
        ResultStore::Open(tmp.File("shard" + std::to_string(i) + ".db"), Shard(i, count));
    for (std::size_t j = 0; j < trials.size(); ++j)
      if (static_cast<int>(j) % count == i) shard.Put(trials[j]);
    shard.PutArtifact("teacher", "trained teacher");
    shard.PutArtifact("acting-" + std::to_string(i), "policy " + std::to_string(i));
  }
}

// Neither the output nor any file of its temporary store.
bool NoOutput(const std::string& out) {
  for (const char* suffix : {"", ".tmp", ".tmp-wal", ".tmp-shm"})
    if (std::filesystem::exists(out + suffix)) return false;
  return true;
}

TEST(MergeTest, MergedShardsEqualOneStoreWithEveryTrial) {
  TempDir tmp;
  WriteShards(tmp, 3);
  ResultStore single = ResultStore::Open(tmp.File("single.db"), SampleManifest());
  const std::vector<TrialRecord> trials = AllTrials();
  for (auto it = trials.rbegin(); it != trials.rend(); ++it) single.Put(*it);

  const std::string out = tmp.File("merged.db");
  MergeStores(out, {tmp.File("shard2.db"), tmp.File("shard0.db"), tmp.File("shard1.db")});
  // one self-contained file: renaming the store alone must not have left data in a -wal
  EXPECT_FALSE(std::filesystem::exists(out + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp-wal"));
  const ResultStore merged = ResultStore::OpenReadOnly(out);
  EXPECT_EQ(merged.Load(), single.Load());
  EXPECT_EQ(merged.Load().size(), trials.size());
  EXPECT_EQ(merged.Finished(), single.Finished());
  EXPECT_EQ(merged.ArtifactNames(),
            (std::vector<std::string>{"acting-0", "acting-1", "acting-2", "teacher"}));
  EXPECT_EQ(merged.GetArtifact("acting-1"), "policy 1");
  Manifest expected = SampleManifest();
  expected.merged_shards = "0/3,1/3,2/3";
  EXPECT_EQ(merged.manifest(), expected) << "the first input's manifest, as shard 0 of 1";
}

TEST(MergeTest, IdenticalDuplicatesAreKeptOnce) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string once = tmp.File("once.db");
  MergeStores(once, {tmp.File("shard0.db"), tmp.File("shard1.db")});
  const std::string twice = tmp.File("twice.db");
  MergeStores(twice, {tmp.File("shard0.db"), once, tmp.File("shard1.db"), tmp.File("shard0.db")});
  EXPECT_EQ(ResultStore::OpenReadOnly(twice).Load(), ResultStore::OpenReadOnly(once).Load());
  EXPECT_EQ(ResultStore::OpenReadOnly(twice).Load().size(), AllTrials().size());
}

TEST(MergeTest, ADifferentConfigIsRefusedAndNothingIsWritten) {
  TempDir tmp;
  WriteShards(tmp, 2);
  ResultStore::Open(tmp.File("other.db"), Shard(0, 1, "ffff")).Put(SampleTrial("x", 0));
  const std::string out = tmp.File("merged.db");
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(out, {tmp.File("shard0.db"), tmp.File("other.db")});
      },
      {tmp.File("other.db"), "different config", "ffff", "abc123"}));
  EXPECT_TRUE(NoOutput(out));
}

TEST(MergeTest, ConflictingDuplicatesAreRefusedAndNothingIsWritten) {
  TempDir tmp;
  WriteShards(tmp, 2);
  TrialRecord changed = AllTrials()[0];
  changed.episodes[1].score += 1.0;
  ResultStore::Open(tmp.File("rerun.db"), Shard(0, 2)).Put(changed);
  const std::string out = tmp.File("merged.db");
  const std::vector<std::string> inputs = {tmp.File("shard0.db"), tmp.File("shard1.db"),
                                           tmp.File("rerun.db")};
  EXPECT_TRUE(
      ThrowsErrorWith([&] { MergeStores(out, inputs); },
                      {tmp.File("rerun.db"), tmp.File("shard0.db"), "teacher/0", "differs"}));
  EXPECT_TRUE(NoOutput(out));
}

// Overlapping shards of separate runs hold the same trials with other wall times: the
// results are the same, so the merge keeps one (the first input's) instead of refusing.
TEST(MergeTest, DuplicatesThatDifferOnlyInTheirWallTimeAreKeptOnce) {
  TempDir tmp;
  WriteShards(tmp, 2);
  TrialRecord rerun = AllTrials()[0];
  rerun.seconds += 12.5;
  ResultStore::Open(tmp.File("rerun.db"), Shard(0, 2)).Put(rerun);
  const std::string out = tmp.File("merged.db");
  MergeStores(out, {tmp.File("shard0.db"), tmp.File("shard1.db"), tmp.File("rerun.db")});
  const std::optional<TrialRecord> kept =
      ResultStore::OpenReadOnly(out).Get(rerun.arm, rerun.trial);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(*kept, AllTrials()[0]);
  EXPECT_EQ(ResultStore::OpenReadOnly(out).Load().size(), AllTrials().size());
}

// A FIFO given as an input blocked the merge for ever, with the output's lock taken.
TEST(MergeTest, AnInputThatIsNotARegularFileIsRefusedBeforeAnythingIsOpened) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string fifo = tmp.File("shard.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const std::string out = tmp.File("merged.db");
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(out, {tmp.File("shard0.db"), fifo});
      },
      {fifo, "it is a FIFO"}));
  EXPECT_TRUE(NoOutput(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".lock"));
}

TEST(MergeTest, ConflictingArtifactsAreRefusedAndNothingIsWritten) {
  TempDir tmp;
  WriteShards(tmp, 2);
  ResultStore::Open(tmp.File("odd.db"), Shard(0, 2)).PutArtifact("teacher", "another teacher");
  const std::string out = tmp.File("merged.db");
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(out, {tmp.File("shard0.db"), tmp.File("odd.db")});
      },
      {tmp.File("odd.db"), "artifact 'teacher'", "differs"}));
  EXPECT_TRUE(NoOutput(out));
}

TEST(MergeTest, AnExistingOutputIsNeverOverwritten) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string out = tmp.File("merged.db");
  testing::WriteBytes(out, "precious");
  EXPECT_TRUE(
      ThrowsErrorWith([&] { MergeStores(out, {tmp.File("shard0.db")}); }, {out, "already exists"}));
  EXPECT_EQ(testing::ReadBytes(out), "precious");
}

TEST(MergeTest, BadInputsAreRefusedAndNothingIsWritten) {
  TempDir tmp;
  WriteShards(tmp, 2);
  testing::WriteBytes(tmp.File("junk.db"), std::string(4096, 'j'));
  const std::string out = tmp.File("merged.db");
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(out, {tmp.File("shard0.db"), tmp.File("junk.db")});
      },
      {tmp.File("junk.db"), "not an ltt result store"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { MergeStores(out, {tmp.File("missing.db")}); },
                              {tmp.File("missing.db"), "no such store"}));
  EXPECT_TRUE(ThrowsErrorWith([&] { MergeStores(out, {}); }, {"no input"}));
  EXPECT_TRUE(NoOutput(out));
}

// Files beside the output that the merge did not create are never touched, whatever their
// names: the merge writes through a temporary of its own (a unique name) and removes only it.
TEST(MergeTest, FilesBesideTheOutputAreNeverTouched) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string out = tmp.File("merged.db");
  for (const char* suffix : {".tmp", ".tmp-wal", ".tmp-shm", ".tmp-journal"})
    testing::WriteBytes(out + suffix, std::string("notes ") + suffix);
  MergeStores(out, {tmp.File("shard0.db"), tmp.File("shard1.db")});
  for (const char* suffix : {".tmp", ".tmp-wal", ".tmp-shm", ".tmp-journal"})
    EXPECT_EQ(testing::ReadBytes(out + suffix), std::string("notes ") + suffix) << suffix;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path()))
    if (entry.path().filename().string().rfind("shard", 0) != 0)
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"merged.db", "merged.db.tmp", "merged.db.tmp-journal",
                                             "merged.db.tmp-shm", "merged.db.tmp-wal"}));
  EXPECT_EQ(ResultStore::OpenReadOnly(out).Load().size(), AllTrials().size());
}

// An input is never the output, also when reached by another path (compared by device and
// inode): a hard link and a path with a "./" in it.
TEST(MergeTest, TheOutputMayNotBeAnInput) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string shard0 = tmp.File("shard0.db"), shard1 = tmp.File("shard1.db");
  const std::string before = testing::ReadBytes(shard0);
  std::filesystem::create_hard_link(shard0, tmp.File("alias.db"));
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(tmp.File("alias.db"), {shard0, shard1});
      },
      {tmp.File("alias.db"), "it is the same file as the input " + shard0}));
  const std::string dotted = (tmp.path() / "." / "shard1.db").string();
  EXPECT_TRUE(ThrowsErrorWith(
      [&] {
        MergeStores(dotted, {shard0, shard1});
      },
      {"it is the same file as the input " + shard1}));
  EXPECT_EQ(testing::ReadBytes(shard0), before);
}

// A -wal or -journal beside the output would be read by SQLite as part of the new store: the
// merge refuses, and leaves the file alone.
TEST(MergeTest, ALeftoverLogBesideTheOutputIsRefusedAndKept) {
  TempDir tmp;
  WriteShards(tmp, 2);
  const std::string out = tmp.File("merged.db");
  for (const char* suffix : {"-wal", "-journal"}) {
    testing::WriteBytes(out + suffix, "someone's log");
    EXPECT_TRUE(ThrowsErrorWith(
        [&] {
          MergeStores(out, {tmp.File("shard0.db"), tmp.File("shard1.db")});
        },
        {out + suffix, "would be read as part of the merged store"}));
    EXPECT_EQ(testing::ReadBytes(out + suffix), "someone's log");
    EXPECT_FALSE(std::filesystem::exists(out));
    std::filesystem::remove(out + suffix);
  }
}

// A merge of some of the shards must not pass for the whole experiment: its manifest lists
// the shards it holds (a merged input contributes the shards it holds); a store written by one
// run lists none.
TEST(MergeTest, TheManifestSaysWhichShardsWereMerged) {
  TempDir tmp;
  WriteShards(tmp, 3);
  const auto merged_shards = [](const std::string& path) {
    return testing::RawText(path, "SELECT merged_shards FROM manifest");
  };
  EXPECT_EQ(merged_shards(tmp.File("shard1.db")), "");
  const std::string some = tmp.File("some.db");
  MergeStores(some, {tmp.File("shard2.db"), tmp.File("shard0.db")});
  EXPECT_EQ(merged_shards(some), "0/3,2/3");
  const std::string all = tmp.File("all.db");
  MergeStores(all, {some, tmp.File("shard1.db"), tmp.File("shard0.db")});
  EXPECT_EQ(merged_shards(all), "0/3,1/3,2/3");
  EXPECT_EQ(testing::RawText(all, "SELECT shard_index || '/' || shard_count FROM manifest"), "0/1");
}

}  // namespace
}  // namespace ltt
