#include "ltt/store/result_store.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/store/schema.h"

namespace ltt {
namespace {

using store_detail::Database;
using store_detail::Statement;
using store_detail::Transaction;

std::string TrialName(const std::string& arm, int trial) {
  return arm + "/" + std::to_string(trial);
}

// SQLite's own error for these cases is "unable to open database file", which names
// neither the folder nor the reason; say both before SQLite tries.
void CheckCanCreate(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": cannot open store: it is a directory");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw Error(path + ": cannot open store: " +
                (fs::exists(dir, ec) ? "'" + dir.string() + "' is not a directory"
                                     : "directory '" + dir.string() + "' does not exist"));
  // the folder must be writable even for an existing store: WAL keeps -wal and -shm beside it
  if (access(dir.c_str(), W_OK) != 0)
    throw Error(path + ": cannot open store: directory '" + dir.string() + "' is not writable");
}

// SQLite reads a file cut short as if the missing bytes were zeros, and quick_check does not
// notice when they were the end of some stored value: a store whose file is not exactly its
// pages is refused. Only at rest: beside a -wal or a -journal, pages may be elsewhere.
void CheckFileSize(Database& db) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string& path = db.path();
  if (fs::exists(fs::symlink_status(path + "-wal", ec)) ||
      fs::exists(fs::symlink_status(path + "-journal", ec)))
    return;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return;
  // what is no SQLite file at all is SQLite's to name ("not an ltt result store")
  std::ifstream in(path, std::ios::binary);
  char magic[16] = {};
  in.read(magic, sizeof magic);
  if (!in || std::string_view(magic, sizeof magic) != std::string_view("SQLite format 3\0", 16))
    return;
  const std::int64_t page_size = db.QueryInt("PRAGMA page_size");
  const std::int64_t pages = db.QueryInt("PRAGMA page_count");
  const auto expected = static_cast<std::uintmax_t>(pages * page_size);
  if (size != expected)
    throw Error(path + ": corrupt store: the file has " + std::to_string(size) +
                " bytes, its pages " + std::to_string(expected) + " (" + std::to_string(pages) +
                " of " + std::to_string(page_size) +
                " bytes; was it cut short?); restore it from a copy, or run into a new store");
}

// A resumed run only asks which trials are stored, so without this it would go on adding
// trials to a store whose other pages are damaged and that stats can no longer read.
// quick_check reads every page once and checks its structure (integrity_check would also
// cross-check every index, which costs more and adds little here); it stops at the first
// problem. Its cost grows with the file: about 0.1 s for a 2 MB store and 2 s for a 90 MB
// one on a busy 2-core machine, next to a run's minutes to hours.
void CheckIntact(Database& db) {
  CheckFileSize(db);
  std::string verdict = db.QueryText("PRAGMA quick_check(1)");
  if (verdict == "ok") return;
  // SQLite's report may span lines ("*** in database main ***\nPage 6: ..."); an error is one
  constexpr std::string_view kHeading = "*** in database main ***";
  if (verdict.starts_with(kHeading)) verdict.erase(0, kHeading.size());
  std::replace(verdict.begin(), verdict.end(), '\n', ' ');
  verdict.erase(0, verdict.find_first_not_of(' '));
  throw Error(db.path() + ": corrupt store: " + verdict +
              "; restore it from a copy, or run into a new store");
}

// A stored trial's summary as JSON: the one check every reader makes of a trial (Load, Get and,
// for every trial at once, CheckRecords when a store is opened).
nlohmann::json ParseSummary(const Database& db, const std::string& arm, int trial,
                            const std::string& text) {
  if (arm.empty())
    throw Error(db.path() + ": corrupt store: trial " + TrialName(arm, trial) +
                " has no arm name; restore it from a copy, or run into a new store");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(db.path() + ": corrupt store: trial " + TrialName(arm, trial) +
                " has an unreadable summary: " + e.what() +
                "; restore it from a copy, or run into a new store");
  }
  if (!summary.is_object())
    throw Error(db.path() + ": corrupt store: trial " + TrialName(arm, trial) +
                "'s summary is not a JSON object; restore it from a copy, or run into a new store");
  return summary;
}

// Every trial's record checked as a reader checks it, when the store is opened: a run must not
// count as "already stored" a trial that stats, export and merge would refuse, and a reader
// refuses a damaged store before it has printed anything. Also no curve point or episode may
// belong to no trial.
void CheckRecords(Database& db) {
  Statement trials = db.Prepare("SELECT arm, trial, summary FROM trials");
  while (trials.Step()) ParseSummary(db, trials.Text(0), trials.Int32(1), trials.Text(2));
  Statement orphans = db.Prepare("PRAGMA foreign_key_check");
  if (orphans.Step())
    throw Error(db.path() + ": corrupt store: table " + orphans.Text(0) +
                " has rows of no stored trial; restore it from a copy, or run into a new store");
}

// A store written by one of today's writers rests in rollback-journal mode and reads as it
// is. One left in WAL mode (by an older ltt, or by a writer while a reader kept it open, or
// copied without its -wal) would make SQLite create -wal and -shm files beside it even to read
// it, and leave them there. Without a -wal file there is nothing to read beside it, and no
// writer is writing it (a writer keeps its -wal there while it runs), so it is read as an
// immutable file, which creates nothing. (A writer makes its -wal as it opens the store; a
// reader that comes in the moment before sees the writer's lock.)
Database::Mode ReadMode(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path + "-wal", ec)) || store_detail::HasWriter(path))
    return Database::Mode::kReadOnly;
  // bytes 18 and 19 of the header: the file format versions, 2 in WAL mode
  std::ifstream in(path, std::ios::binary);
  char header[20] = {};
  in.read(header, sizeof header);
  const bool wal = in && header[18] == 2 && header[19] == 2;
  return wal ? Database::Mode::kImmutable : Database::Mode::kReadOnly;
}

void ConfigureConnection(Database& db) {
  db.Exec("PRAGMA foreign_keys = ON");
  // FULL, not NORMAL: with NORMAL in WAL mode a power cut may undo the last commits. A trial
  // costs seconds to hours of compute and one commit, so an fsync per commit is free by
  // comparison, and a trial the run has reported as stored stays stored.
  db.Exec("PRAGMA synchronous = FULL");
}

// Reads the selected trials in (arm, trial) order, each with its curve and episodes.
// `only` narrows the selection to one (arm, trial).
std::vector<TrialRecord> ReadTrials(Database& db,
                                    const std::optional<std::pair<std::string, int>>& only) {
  Transaction snapshot(db, Transaction::Kind::kRead);
  // ORDER BY arm uses SQLite's BINARY collation (memcmp, shorter first on a tie), which is
  // exactly std::string's order, so the result matches sorting by (arm, trial) in C++.
  Statement trials = db.Prepare(
      std::string("SELECT id, arm, trial, seed, failed, error, summary, seconds FROM trials") +
      (only ? " WHERE arm = ? AND trial = ?" : "") + " ORDER BY arm, trial");
  if (only) {
    trials.BindText(1, only->first);
    trials.BindInt(2, only->second);
  }
  Statement curve = db.Prepare(
      "SELECT episodes, mean_score, sd_score, advice_used FROM curve_points WHERE trial_id = ? "
      "ORDER BY point");
  Statement episodes = db.Prepare(
      "SELECT episode, score, length, advice FROM episodes WHERE trial_id = ? ORDER BY idx");
  std::vector<TrialRecord> out;
  while (trials.Step()) {
    TrialRecord r;
    const std::int64_t id = trials.Int(0);
    r.arm = trials.Text(1);
    r.trial = trials.Int32(2);
    r.seed = store_detail::SeedFromSql(trials.Int(3));
    r.failed = trials.Int(4) != 0;
    r.error = trials.Text(5);
    r.summary = ParseSummary(db, r.arm, r.trial, trials.Text(6));
    r.seconds = trials.Real(7);
    curve.BindInt(1, id);
    while (curve.Step())
      r.curve.push_back({curve.Int32(0), curve.Real(1), curve.Real(2), curve.Int32(3)});
    curve.Reset();
    episodes.BindInt(1, id);
    while (episodes.Step())
      r.episodes.push_back(
          {episodes.Int32(0), episodes.Real(1), episodes.Int32(2), episodes.Int32(3)});
    episodes.Reset();
    out.push_back(std::move(r));
  }
  snapshot.Commit();
  return out;
}

}  // namespace

ResultStore ResultStore::Open(const std::string& path, const Manifest& manifest) {
  if (manifest.config_hash.empty())
    throw Error(path + ": cannot open store: the manifest has no config_hash");
  if (manifest.shard_count < 1 || manifest.shard_index < 0 ||
      manifest.shard_index >= manifest.shard_count)
    throw Error(path + ": cannot open store: shard " + std::to_string(manifest.shard_index) +
                " of " + std::to_string(manifest.shard_count) + " does not exist");
  CheckCanCreate(path);
  // before SQLite opens the file, so a refused second writer leaves it exactly as it was
  store_detail::StoreLock lock = store_detail::StoreLock::Acquire(path);
  std::optional<Database> db;
  Manifest stored;
  try {
    db.emplace(Database::Open(path, Database::Mode::kReadWriteCreate));
    if (db->IsReadOnly()) throw Error(path + ": cannot open store: the file is not writable");
    ConfigureConnection(*db);
    CheckIntact(*db);
    {
      // one write transaction for check-or-create: a crash while creating leaves an empty
      // file, not half a store
      Transaction tx(*db, Transaction::Kind::kWrite);
      if (store_detail::IsEmptyDatabase(*db)) {
        store_detail::CreateSchema(*db, manifest);
        stored = manifest;
      } else {
        store_detail::CheckSchema(*db);
        CheckRecords(*db);
        stored = store_detail::ReadManifest(*db);
        if (stored.config_hash != manifest.config_hash)
          throw Error(path + ": store was made by a different config (hash " + stored.config_hash +
                      ", this run " + manifest.config_hash + "); use another --store or delete it");
      }
      tx.Commit();
    }
    // Only now, so a refused file is left as it was. WAL lets readers (stats, report) run while
    // the experiment writes, and a commit is one append; the mode is stored in the file.
    const std::string mode = db->QueryText("PRAGMA journal_mode = WAL");
    if (mode != "wal")
      throw Error(path + ": cannot open store: WAL journal mode is unavailable (got '" + mode +
                  "')");
    // a first read in WAL mode makes the -wal file, which tells readers a writer is there
    db->QueryInt("SELECT count(*) FROM sqlite_master");
    db->LeaveWalOnClose();
  } catch (...) {
    // a store this call made (a new name) goes again: a failed command leaves nothing behind
    db.reset();
    lock.RemoveCreated();
    throw;
  }
  return ResultStore(std::move(lock), std::move(*db), std::move(stored), false);
}

void CheckStoreFile(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 && errno == ENOENT) throw Error(path + ": no such store");
  CheckRegularInput(path, "store");
}

ResultStore ResultStore::OpenReadOnly(const std::string& path) {
  // before anything opens it: a FIFO would block the open forever
  CheckStoreFile(path);
  Database db = Database::Open(path, ReadMode(path));
  db.Exec("PRAGMA query_only = ON");  // belt and braces over the read-only open
  CheckIntact(db);
  store_detail::CheckSchema(db);
  CheckRecords(db);
  Manifest manifest = store_detail::ReadManifest(db);
  return ResultStore({}, std::move(db), std::move(manifest), true);
}

void ResultStore::CheckWritable(const char* what) const {
  if (read_only_) throw Error(path() + ": store is open read-only; cannot " + what);
}

bool ResultStore::Has(const std::string& arm, int trial) const {
  const std::lock_guard lock(*mutex_);
  Statement find = db_.Prepare("SELECT 1 FROM trials WHERE arm = ? AND trial = ? AND failed = 0");
  find.BindText(1, arm);
  find.BindInt(2, trial);
  return find.Step();
}

std::vector<std::pair<std::string, int>> ResultStore::Finished() const {
  const std::lock_guard lock(*mutex_);
  // BINARY collation orders like std::string (see ReadTrials)
  Statement select =
      db_.Prepare("SELECT arm, trial FROM trials WHERE failed = 0 ORDER BY arm, trial");
  std::vector<std::pair<std::string, int>> out;
  while (select.Step()) out.emplace_back(select.Text(0), select.Int32(1));
  return out;
}

void ResultStore::Put(const TrialRecord& record) {
  const std::lock_guard lock(*mutex_);
  CheckWritable("store a trial");
  const std::string name = TrialName(record.arm, record.trial);
  if (record.arm.empty()) throw Error(path() + ": cannot store trial " + name + ": no arm name");
  if (!record.summary.is_object())
    throw Error(path() + ": cannot store trial " + name + ": summary is not a JSON object");
  std::string summary;
  try {
    summary = record.summary.dump();
  } catch (const nlohmann::json::exception& e) {
    throw Error(path() + ": cannot store trial " + name + ": " + e.what());
  }

  Transaction tx(db_, Transaction::Kind::kWrite);
  {
    Statement find = db_.Prepare("SELECT id, failed FROM trials WHERE arm = ? AND trial = ?");
    find.BindText(1, record.arm);
    find.BindInt(2, record.trial);
    if (find.Step()) {
      if (find.Int(1) == 0)
        throw Error(path() + ": trial " + name +
                    " is already stored; a finished trial is never replaced");
      // a failed trial is retried: its rows go with it (ON DELETE CASCADE)
      Statement erase = db_.Prepare("DELETE FROM trials WHERE id = ?");
      erase.BindInt(1, find.Int(0));
      erase.Run();
    }
  }
  Statement insert = db_.Prepare(
      "INSERT INTO trials (arm, trial, seed, failed, error, summary, seconds) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  insert.BindText(1, record.arm);
  insert.BindInt(2, record.trial);
  insert.BindInt(3, store_detail::SeedToSql(record.seed));
  insert.BindInt(4, record.failed ? 1 : 0);
  insert.BindText(5, record.error);
  insert.BindText(6, summary);
  insert.BindReal(7, record.seconds);
  insert.Run();
  const std::int64_t id = db_.LastInsertRowId();

  Statement curve = db_.Prepare(
      "INSERT INTO curve_points (trial_id, point, episodes, mean_score, sd_score, advice_used) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < record.curve.size(); ++i) {
    const CurvePoint& p = record.curve[i];
    curve.BindInt(1, id);
    curve.BindInt(2, static_cast<std::int64_t>(i));
    curve.BindInt(3, p.episodes);
    curve.BindReal(4, p.mean_score);
    curve.BindReal(5, p.sd_score);
    curve.BindInt(6, p.advice_used);
    curve.Run();
    curve.Reset();
  }
  Statement episodes = db_.Prepare(
      "INSERT INTO episodes (trial_id, idx, episode, score, length, advice) "
      "VALUES (?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < record.episodes.size(); ++i) {
    const EpisodeRecord& e = record.episodes[i];
    episodes.BindInt(1, id);
    episodes.BindInt(2, static_cast<std::int64_t>(i));
    episodes.BindInt(3, e.episode);
    episodes.BindReal(4, e.score);
    episodes.BindInt(5, e.length);
    episodes.BindInt(6, e.advice);
    episodes.Run();
    episodes.Reset();
  }
  tx.Commit();
}

std::vector<TrialRecord> ResultStore::Load() const {
  const std::lock_guard lock(*mutex_);
  return ReadTrials(db_, std::nullopt);
}

std::optional<TrialRecord> ResultStore::Get(const std::string& arm, int trial) const {
  const std::lock_guard lock(*mutex_);
  std::vector<TrialRecord> found = ReadTrials(db_, std::make_pair(arm, trial));
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

void ResultStore::PutArtifact(const std::string& name, const std::string& text) {
  const std::lock_guard lock(*mutex_);
  CheckWritable("store an artifact");
  if (name.empty()) throw Error(path() + ": cannot store an artifact without a name");
  Transaction tx(db_, Transaction::Kind::kWrite);
  Statement find = db_.Prepare("SELECT text FROM artifacts WHERE name = ?");
  find.BindText(1, name);
  if (find.Step()) {
    if (find.Text(0) != text)
      throw Error(path() + ": artifact '" + name + "' is already stored with different text");
    return;  // the same text again: nothing to write, the transaction just ends
  }
  Statement insert = db_.Prepare("INSERT INTO artifacts (name, text) VALUES (?, ?)");
  insert.BindText(1, name);
  insert.BindText(2, text);
  insert.Run();
  tx.Commit();
}

std::optional<std::string> ResultStore::GetArtifact(const std::string& name) const {
  const std::lock_guard lock(*mutex_);
  Statement find = db_.Prepare("SELECT text FROM artifacts WHERE name = ?");
  find.BindText(1, name);
  if (!find.Step()) return std::nullopt;
  return find.Text(0);
}

std::vector<std::string> ResultStore::ArtifactNames() const {
  const std::lock_guard lock(*mutex_);
  Statement select = db_.Prepare("SELECT name FROM artifacts ORDER BY name");
  std::vector<std::string> out;
  while (select.Step()) out.push_back(select.Text(0));
  return out;
}

}  // namespace ltt
