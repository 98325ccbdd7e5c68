// One game in the browser: the engine's state, the player's last key, the teacher watching
// and the record being written. It advances only when Step() is called (by the server's
// pace keeper every --step-ms, or by a test directly), so a test drives it step by step.
// Not thread-safe: the session table keeps one lock per session.
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "ltt/domains/pacman/pacman_environment.h"
#include "play/game_record.h"
#include "play/greedy_agent.h"
#include "play/hint_advisor.h"
#include "play/play_config.h"

namespace ltt::play {

// The hint being drawn: given in the state of step `step`, shown until step `until`.
struct ShownHint {
  Move move = Move::kNeutral;
  int step = 0;
  int until = 0;
  bool followed = false;
};

class PlaySession {
 public:
  // `game_seed` fixes the ghosts' randomness (and the teacher's, if it draws any).
  PlaySession(std::shared_ptr<const PlayConfig> config, std::uint64_t game_seed,
              std::string player);

  // The player's key: the last one pressed is the intended move until another is pressed.
  // The engine takes it when it is legal and otherwise keeps going the current way, so a
  // key pressed before a junction turns there (docs/human-study.md).
  void SetKey(Move key) { key_ = key; }
  void SetPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }

  // One step of the game, unless it is paused or over; returns whether it stepped.
  bool Step();
  // Ends an unfinished game (the page left, it idled out, the server stops): the record is
  // then kept as abandoned, with `why`.
  void Abandon(const std::string& why);

  bool over() const { return env_.terminal() || abandoned_; }
  bool complete() const { return env_.terminal(); }
  const GameState& state() const { return env_.state(); }
  Move key() const { return key_; }
  const std::optional<ShownHint>& hint() const { return hint_; }
  int hints_used() const { return hints_; }
  int hints_followed() const { return followed_; }
  std::optional<int> budget_left() const;
  const PlayConfig& config() const { return *config_; }
  const std::string& ending() const { return ending_; }
  std::uint64_t seed() const { return seed_; }
  const std::string& player() const { return player_; }

  // The finished record; call once the game is over. Moves the steps out.
  GameRecord TakeRecord();

 private:
  void CloseHint();

  std::shared_ptr<const PlayConfig> config_;
  std::uint64_t seed_;
  std::string player_;
  PacmanEnvironment env_;
  std::optional<HintAdvisor> advisor_;
  std::optional<GreedyAgent> agent_;
  Move key_ = Move::kLeft;  // Ms. Pac-Man starts going left
  bool paused_ = false, abandoned_ = false;
  std::optional<ShownHint> hint_;
  std::size_t hint_record_ = 0;  // index of the step record of the shown hint
  int hints_ = 0, followed_ = 0;
  std::string ending_;
  std::vector<StepRecord> steps_;
  std::optional<std::chrono::steady_clock::time_point> started_;
  double seconds_ = 0.0;
};

// The move the engine makes from `state` for command `key`: the key when legal, else the
// current direction when legal, else none (Game::Step, step 1).
std::optional<Move> EffectiveMove(const Game& game, const GameState& state, Move key);

}  // namespace ltt::play
