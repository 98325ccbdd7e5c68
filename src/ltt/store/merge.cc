#include "ltt/store/merge.h"

#include <filesystem>
#include <map>
#include <utility>

#include "ltt/core/error.h"
#include "ltt/store/result_store.h"

namespace ltt {
namespace {

namespace fs = std::filesystem;

template <typename T>
struct Sourced {
  T value;
  std::string source;  // the input it came from, for conflict messages
};

// A crashed earlier merge may have left its temporary store; it holds nothing worth keeping.
void RemoveStoreFiles(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
}

}  // namespace

void MergeStores(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw Error(out + ": cannot merge: no input stores");
  std::error_code ec;
  if (fs::exists(out, ec)) throw Error(out + ": cannot merge: the output already exists");

  std::map<std::pair<std::string, int>, Sourced<TrialRecord>> trials;
  std::map<std::string, Sourced<std::string>> artifacts;
  Manifest manifest;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string& input = inputs[i];
    const ResultStore store = ResultStore::OpenReadOnly(input);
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
      if (!inserted && !(it->second.value == record))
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
  manifest.shard_index = 0;
  manifest.shard_count = 1;

  const std::string tmp = out + ".tmp";
  RemoveStoreFiles(tmp);
  try {
    {
      ResultStore merged = ResultStore::Open(tmp, manifest);
      for (const auto& [key, record] : trials) merged.Put(record.value);
      for (const auto& [name, text] : artifacts) merged.PutArtifact(name, text.value);
    }  // closing the last connection checkpoints the WAL into the file and deletes it
    // renaming only the main file would silently drop whatever is still in a -wal file
    if (fs::exists(tmp + "-wal", ec))
      throw Error(tmp + ": cannot merge: the write-ahead log was not folded into the store");
    if (fs::exists(out, ec)) throw Error(out + ": cannot merge: the output appeared meanwhile");
    fs::rename(tmp, out);
  } catch (const fs::filesystem_error& e) {
    RemoveStoreFiles(tmp);
    throw Error(out + ": cannot merge: " + e.what());
  } catch (...) {
    RemoveStoreFiles(tmp);
    throw;
  }
}

}  // namespace ltt
