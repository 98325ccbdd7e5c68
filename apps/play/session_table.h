// The games being played on one server: at most `max_sessions` at a time, each behind its
// own lock, found by an unguessable id. Games advance together at a fixed pace (Tick, called
// by the pace keeper every step), or, in manual mode, only when a test steps them. A session
// that nobody has asked about for `idle_seconds` is abandoned and dropped; every game that
// ends (finished or abandoned) goes to the store, once.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "play/play_session.h"
#include "play/study_store.h"

namespace ltt::play {

struct TableOptions {
  int max_sessions = 64;
  double idle_seconds = 60.0;
  int step_ms = 40;  // recorded with each game
};

class SessionTable {
 public:
  using Clock = std::chrono::steady_clock;

  // `store` may be null (games are then not recorded); it must outlive the table.
  SessionTable(std::shared_ptr<const PlayConfig> config, TableOptions options, StudyStore* store);
  ~SessionTable();  // abandons and stores the games still running

  // A new game; nullopt when the table is full of games not over (games that are over make
  // room: their pages have shown the end). `player` empty: the configured player.
  std::optional<std::string> Create(const std::string& player);

  // Runs `f` on the session under its lock (and marks it seen); false for an unknown id.
  bool With(const std::string& id, const std::function<void(PlaySession&)>& f);
  // Ends a session now (a game not over is stored as abandoned); false for an unknown id.
  bool Remove(const std::string& id, const std::string& why);

  // One step of every running, unpaused game; stores the games that ended. Returns the
  // number of games that stepped.
  int Tick();
  // Drops sessions idle for longer than idle_seconds (storing unfinished games).
  int ExpireIdle(Clock::time_point now = Clock::now());
  // Abandons every running game (the server is stopping) and stores them.
  void AbandonAll(const std::string& why);

  int size() const;
  long games_started() const;
  long games_ended() const;

 private:
  struct Slot {
    std::mutex mutex;
    std::unique_ptr<PlaySession> session;
    Clock::time_point last_seen;
    // set (under the slot's lock) once the game is over and stored; read without that lock
    // by Create, which holds the table's
    std::atomic<bool> recorded{false};
  };
  // Stores the game once it is over (call with the slot's lock held).
  void RecordIfOver(Slot& slot);
  std::string NewId();

  std::shared_ptr<const PlayConfig> config_;
  TableOptions options_;
  StudyStore* store_;
  mutable std::mutex mutex_;  // guards the map and the counters, never held while stepping
  std::map<std::string, std::shared_ptr<Slot>> slots_;
  long started_ = 0, ended_ = 0;
  std::uint64_t id_state_;
};

}  // namespace ltt::play
