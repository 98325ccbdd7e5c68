// Playing whole games with a Pac-Man controller against a ghost controller: the loop
// behind `ltt simulate`, `ltt bench engine` and the engine's statistical tests.
#pragma once

#include <cstdint>
#include <functional>

#include "ltt/domains/pacman/engine/ghosts.h"
#include "ltt/domains/pacman/engine/pacman_controllers.h"

namespace ltt {

enum class GameEnd : std::uint8_t { kCaught, kCleared, kTimeLimit };

struct GameOutcome {
  int score = 0;
  int length = 0;  // steps played
  GameEnd end = GameEnd::kCaught;
};

// The three random streams of one game, derived from (seed, game index).
struct GameSeeds {
  std::uint64_t engine, ghosts, pacman;
  static GameSeeds For(std::uint64_t seed, std::uint64_t game_index) {
    return {DeriveSeed(seed, game_index, 1), DeriveSeed(seed, game_index, 2),
            DeriveSeed(seed, game_index, 3)};
  }
};

// `on_state`, when given, sees every state Pac-Man decides in, before its move (for dumping
// a game's states; the game is the same with or without it).
GameOutcome PlayGame(const Game& game, const GhostController& ghosts, PacmanController& pacman,
                     const GameSeeds& seeds,
                     const std::function<void(const GameState&)>& on_state = {});

}  // namespace ltt
