// The human-study store: a results store (src/ltt/store) whose trials are played games, one
// arm per condition. Games are written by one background thread, in the order they ended,
// so the pace of the running games never waits for the disk. A game's steps go in first (an
// artifact), then its trial record; each is one transaction, so a crash between the two
// leaves steps without a trial, never a trial without its steps, and trial numbers skip
// such leftovers, so nothing stored is ever replaced.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "ltt/store/result_store.h"
#include "play/game_record.h"

namespace ltt::play {

class StudyStore {
 public:
  // Opens (or creates) the store; throws ltt::Error naming the path when it cannot, or when
  // it is a store of something else (an experiment's).
  StudyStore(const std::string& path, const std::string& ltt_version, const std::string& commit);
  ~StudyStore();  // writes what is queued, then stops
  StudyStore(const StudyStore&) = delete;
  StudyStore& operator=(const StudyStore&) = delete;

  // Queues a finished (or abandoned) game.
  void Add(GameRecord game);
  // Waits until everything queued is written.
  void Flush();
  // Games written, and write errors (each also printed on stderr once).
  int written() const;
  int errors() const;
  const std::string& path() const { return path_; }

  // The manifest text every play store has (its hash identifies a play store).
  static const std::string& ConfigText();

 private:
  void Run();
  void Write(const GameRecord& game);
  int NextTrial(const std::string& arm);

  std::string path_;
  ResultStore store_;
  std::map<std::string, int> next_trial_;  // per arm: the first trial number never used

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<GameRecord> queue_;
  bool stopping_ = false, busy_ = false;
  int written_ = 0, errors_ = 0;
  std::thread writer_;
};

}  // namespace ltt::play
