// Everything that changes during a game, as a plain value: copying a state is cheap and
// stepping one never allocates. Fields follow the reference framework's game state and its
// state string (state_string.h), so a state prints and parses back exactly.
#pragma once

#include <array>
#include <cstdint>

#include "ltt/core/bits.h"
#include "ltt/domains/pacman/engine/move.h"

namespace ltt {

inline constexpr int kNumGhosts = 4;  // BLINKY, PINKY, INKY, SUE, always in this order

// Presence bits, one per pill index (up to 256 pills).
class PillSet {
 public:
  bool test(int k) const { return (words_[Word(k)] >> Bit(k)) & 1u; }
  void set(int k) { words_[Word(k)] |= std::uint64_t{1} << Bit(k); }
  void reset(int k) { words_[Word(k)] &= ~(std::uint64_t{1} << Bit(k)); }
  int count() const {
    int c = 0;
    for (auto w : words_) c += PopCount64(w);
    return c;
  }
  // The presence bits of pills 64 i .. 64 i + 63.
  static constexpr int kWords = 4;
  std::uint64_t word(int i) const { return words_[static_cast<std::size_t>(i)]; }
  bool any() const { return (words_[0] | words_[1] | words_[2] | words_[3]) != 0; }
  bool operator==(const PillSet&) const = default;

 private:
  static std::size_t Word(int k) { return static_cast<std::size_t>(k) >> 6; }
  static unsigned Bit(int k) { return static_cast<unsigned>(k) & 63u; }
  std::array<std::uint64_t, kWords> words_{};
};

struct GhostState {
  std::int16_t node = 0;
  std::int16_t edible_time = 0;  // edible while > 0
  std::int16_t lair_time = 0;    // in the lair while > 0 (node is then the lair)
  Move last_move = Move::kNeutral;

  bool edible() const { return edible_time > 0; }
  bool in_lair() const { return lair_time > 0; }
  bool operator==(const GhostState&) const = default;
};

struct GameState {
  int maze_index = 0;  // always 0 (maze A); kept for the state string
  int total_time = 0;  // steps done
  int score = 0;
  int level_time = 0;  // equals total_time: one level per game
  int level_count = 0;
  int pacman_node = 0;
  Move pacman_last_move = Move::kLeft;
  int lives = 1;
  bool extra_life_received = false;
  std::array<GhostState, kNumGhosts> ghosts{};
  PillSet pills;                 // by pill index
  std::uint8_t power_pills = 0;  // bit k = power pill k present
  int last_reversal_time = -1;   // random global reversals never happen
  int ghost_eat_multiplier = 1;  // stays 1 unless Rules::ghost_score_doubles
  bool game_over = false;

  bool power_pill_present(int k) const { return (power_pills >> k) & 1u; }
  int pills_left() const { return pills.count(); }
  int power_pills_left() const { return PopCount8(power_pills); }
  bool operator==(const GameState&) const = default;
};

// What one step did (the reward a learner sees is `reward`).
struct StepEvents {
  int reward = 0;  // score after the step minus score before it
  bool pill_eaten = false;
  bool power_pill_eaten = false;
  int ghosts_eaten = 0;
  bool caught = false;  // a non-edible ghost reached Pac-Man
  bool level_cleared = false;
  bool time_limit = false;  // the level ended on the step limit
  bool game_over = false;
};

// Commands for the four ghosts; NEUTRAL = no command (keep going).
using GhostCommands = std::array<Move, kNumGhosts>;

}  // namespace ltt
