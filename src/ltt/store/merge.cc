#include "ltt/store/merge.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/store/result_store.h"
#include "ltt/store/store_lock.h"

namespace ltt {
namespace {

namespace fs = std::filesystem;

template <typename T>
struct Sourced {
  T value;
  std::string source;  // the input it came from, for conflict messages
};

const std::vector<std::string> kStoreSuffixes = {"-wal", "-shm", "-journal", ".lock"};

// The temporary store this merge created (a unique name: nothing else is ever removed).
void RemoveStoreFiles(const std::string& path) {
  ::unlink(path.c_str());
  for (const std::string& suffix : kStoreSuffixes) ::unlink((path + suffix).c_str());
}

bool SameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Two copies of one trial hold the same result: everything but `seconds`, the wall time, which
// differs between two runs of the same job (overlapping shards). NaN equals NaN here.
bool SameResult(const TrialRecord& a, const TrialRecord& b) {
  if (a.arm != b.arm || a.trial != b.trial || a.seed != b.seed || a.failed != b.failed ||
      a.error != b.error || a.summary != b.summary || a.curve.size() != b.curve.size() ||
      a.episodes.size() != b.episodes.size())
    return false;
  for (std::size_t i = 0; i < a.curve.size(); ++i) {
    const CurvePoint &p = a.curve[i], &q = b.curve[i];
    if (p.episodes != q.episodes || !SameNumber(p.mean_score, q.mean_score) ||
        !SameNumber(p.sd_score, q.sd_score) || p.advice_used != q.advice_used)
      return false;
  }
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    const EpisodeRecord &e = a.episodes[i], &f = b.episodes[i];
    if (e.episode != f.episode || !SameNumber(e.score, f.score) || e.length != f.length ||
        e.advice != f.advice)
      return false;
  }
  return true;
}

// The shards a store holds, as (count, index) so that they sort by count, then index: what
// a merge combined, or the one shard a run wrote.
std::set<std::pair<int, int>> ShardsOf(const std::string& path, const Manifest& m) {
  if (m.merged_shards.empty()) return {{m.shard_count, m.shard_index}};
  std::set<std::pair<int, int>> shards;
  std::istringstream list(m.merged_shards);
  for (std::string item; std::getline(list, item, ',');) {
    int index = 0, count = 0;
    char slash = 0;
    std::istringstream in(item);
    if (!(in >> index >> slash >> count) || slash != '/' || !in.eof())
      throw Error(path + ": corrupt store: the manifest's merged shards '" + m.merged_shards +
                  "' are not a list of i/N");
    shards.emplace(count, index);
  }
  return shards;
}

std::string ShardList(const std::set<std::pair<int, int>>& shards) {
  std::string list;
  for (const auto& [count, index] : shards)
    list += (list.empty() ? "" : ",") + std::to_string(index) + "/" + std::to_string(count);
  return list;
}

void MergeInto(const std::string& out, const std::vector<std::string>& inputs,
               const store_detail::StoreLock& lock) {
  std::error_code ec;
  std::map<std::pair<std::string, int>, Sourced<TrialRecord>> trials;
  std::map<std::string, Sourced<std::string>> artifacts;
  Manifest manifest;
  std::set<std::pair<int, int>> shards;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string& input = inputs[i];
    const ResultStore store = ResultStore::OpenReadOnly(input);
    shards.merge(ShardsOf(input, store.manifest()));
    if (i == 0) {
      manifest = store.manifest();
    } else if (store.manifest().config_hash != manifest.config_hash) {
      throw Error(input + ": cannot merge: store was made by a different config (hash " +
                  store.manifest().config_hash + ", " + inputs[0] + " has " + manifest.config_hash +
                  ")");
    }
    for (TrialRecord& record : store.Load()) {
      auto key = std::make_pair(record.arm, record.trial);
      auto [it, inserted] = trials.try_emplace(std::move(key), Sourced<TrialRecord>{record, input});
      if (!inserted && !SameResult(it->second.value, record))
        throw Error(input + ": cannot merge: trial " + record.arm + "/" +
                    std::to_string(record.trial) + " differs from the one in " + it->second.source);
    }
    for (const std::string& name : store.ArtifactNames()) {
      std::string text = store.GetArtifact(name).value();
      auto [it, inserted] = artifacts.try_emplace(name, Sourced<std::string>{text, input});
      if (!inserted && it->second.value != text)
        throw Error(input + ": cannot merge: artifact '" + name + "' differs from the one in " +
                    it->second.source);
    }
  }
  // one store, holding the shards merged_shards lists (which may not be all of them)
  manifest.shard_index = 0;
  manifest.shard_count = 1;
  manifest.merged_shards = ShardList(shards);

  // a unique temporary beside the output, whose -wal, -shm, -journal and .lock names are free
  const std::string tmp = CreateUniqueBeside(out, "merged store", kStoreSuffixes);
  try {
    {
      ResultStore merged = ResultStore::Open(tmp, manifest);
      for (const auto& [key, record] : trials) merged.Put(record.value);
      for (const auto& [name, text] : artifacts) merged.PutArtifact(name, text.value);
    }  // closing the last connection checkpoints the WAL into the file and deletes it
    // renaming only the main file would silently drop whatever is still in a -wal file
    if (fs::exists(tmp + "-wal", ec))
      throw Error(tmp + ": cannot merge: the write-ahead log was not folded into the store");
    // over the empty file the lock made, and only while the name still leads to it
    if (!lock.StillNamed()) throw Error(out + ": cannot merge: the output was replaced meanwhile");
    if (::rename(tmp.c_str(), out.c_str()) != 0)
      throw Error(out + ": cannot merge: " + std::strerror(errno));
  } catch (const fs::filesystem_error& e) {
    RemoveStoreFiles(tmp);
    throw Error(out + ": cannot merge: " + e.what());
  } catch (...) {
    RemoveStoreFiles(tmp);
    throw;
  }
}

}  // namespace

void MergeStores(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw Error(out + ": cannot merge: no input stores");
  // before anything is opened or locked: a FIFO given as an input would block for ever
  std::vector<NamedFile> named_inputs;
  for (const std::string& input : inputs) {
    CheckStoreFile(input);
    named_inputs.push_back({input, "input"});
  }
  CheckNotSameFile(out, "merged store", named_inputs);
  std::error_code ec;
  fs::path dir = fs::path(out).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw Error(out + ": cannot merge: " +
                (fs::exists(dir, ec) ? "'" + dir.string() + "' is not a directory"
                                     : "directory '" + dir.string() + "' does not exist"));
  // held to the end, so a run or another merge writing the same name is refused at once
  // instead of finding out after its work that the output appeared meanwhile. It makes `out`
  // as an empty file, which the merged store replaces (or which goes again on a failure).
  store_detail::StoreLock lock = store_detail::StoreLock::Acquire(out);
  if (!lock.created()) throw Error(out + ": cannot merge: the output already exists");
  try {
    // SQLite would read a leftover -wal or -journal beside the output as part of the new store
    for (const char* suffix : {"-wal", "-journal"})
      if (fs::exists(fs::symlink_status(out + suffix, ec)))
        throw Error(out + suffix + ": cannot merge: this file beside the output would be read as " +
                    "part of the merged store; move it away or merge to another name");
    MergeInto(out, inputs, lock);
  } catch (...) {
    lock.RemoveCreated();
    throw;
  }
}

}  // namespace ltt
