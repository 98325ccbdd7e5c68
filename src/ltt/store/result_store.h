// The crash-safe results store of an experiment: one SQLite file per run (or shard) holding
// the manifest, one record per finished or failed trial, and named artifacts. A run writes
// each trial in one transaction as soon as it ends, so an interrupted run resumes by asking
// Has() and skipping what is done; stats, export and report open the file read-only.
// Worker threads may share one store: its calls take turns on its one connection. One
// process at a time may open a store to write (StoreLock); readers may read beside it, and
// SQLite's locks and a busy timeout make them take turns.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/store/records.h"
#include "ltt/store/sqlite_handle.h"
#include "ltt/store/store_lock.h"

namespace ltt {

// Refuses what is not a store file before anything opens it: ltt::Error "path: no such store"
// or "path: cannot read store: it is a FIFO (expected a regular file)".
void CheckStoreFile(const std::string& path);

class ResultStore {
 public:
  // Creates the file with the manifest, or opens an existing store whose config_hash equals
  // manifest.config_hash (the stored manifest is kept; manifest() returns it). Throws
  // ltt::Error naming the path for a different hash, a store another process has open to
  // write, a corrupt store (all leaving the file untouched), a missing or unwritable
  // directory, a read-only file, or a file that is not an ltt store. While open the store
  // is in WAL mode; closed, it is one file in rollback-journal mode.
  static ResultStore Open(const std::string& path, const Manifest& manifest);
  // For stats, export and report: never writes to the store or beside it (no -wal or -shm
  // file appears for a closed store), also in a read-only folder; Put and PutArtifact throw.
  // Refuses (ltt::Error "path: corrupt store: ...") a file that is not exactly its pages (cut
  // short), fails SQLite's quick_check, or holds a trial whose record does not read; Open
  // refuses the same. A new store that Open made is removed again when Open fails.
  static ResultStore OpenReadOnly(const std::string& path);

  ResultStore(ResultStore&&) noexcept = default;
  ResultStore& operator=(ResultStore&&) noexcept = default;
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;
  ~ResultStore() = default;  // the connection closes with the store

  const std::string& path() const { return db_.path(); }
  Manifest manifest() const { return manifest_; }

  // True when a trial that did not fail is stored: a failed one counts as not done, so a
  // resumed run tries it again (and Put replaces it).
  bool Has(const std::string& arm, int trial) const;
  // The (arm, trial) of every trial that did not fail, sorted.
  std::vector<std::pair<std::string, int>> Finished() const;

  // Stores one trial in one transaction. Throws when (arm, trial) is already stored and did
  // not fail, when arm is empty, or when summary is not a JSON object.
  void Put(const TrialRecord& record);
  // Every stored trial, failed ones too, sorted by (arm, trial), with curves and episodes.
  std::vector<TrialRecord> Load() const;
  std::optional<TrialRecord> Get(const std::string& arm, int trial) const;

  // Named artifacts (e.g. a trained teacher or acting policy in text form), so a resumed run
  // reuses them. Storing the same text under a name again does nothing; different text throws.
  void PutArtifact(const std::string& name, const std::string& text);
  std::optional<std::string> GetArtifact(const std::string& name) const;
  std::vector<std::string> ArtifactNames() const;  // sorted

 private:
  ResultStore(store_detail::StoreLock lock, store_detail::Database db, Manifest manifest,
              bool read_only)
      : lock_(std::move(lock)),
        db_(std::move(db)),
        manifest_(std::move(manifest)),
        read_only_(read_only),
        mutex_(std::make_unique<std::mutex>()) {}
  void CheckWritable(const char* what) const;

  // before db_, so it is released only after the connection has closed
  store_detail::StoreLock lock_;
  // mutable: even a query changes the connection (statements, read transactions), not the store
  mutable store_detail::Database db_;
  Manifest manifest_;
  bool read_only_ = false;
  // a transaction belongs to the connection, not a thread, so two threads' Puts must not
  // interleave; behind a pointer so the store stays movable
  std::unique_ptr<std::mutex> mutex_;
};

}  // namespace ltt
