#include "ltt/domains/pacman/engine/playout.h"

namespace ltt {

GameOutcome PlayGame(const Game& game, const GhostController& ghosts, PacmanController& pacman,
                     const GameSeeds& seeds,
                     const std::function<void(const GameState&)>& on_state) {
  Rng engine_rng(seeds.engine), ghost_rng(seeds.ghosts), pacman_rng(seeds.pacman);
  GameState state = game.NewGame();
  StepEvents ev;
  while (!state.game_over) {
    if (on_state) on_state(state);
    const Move move = pacman.Decide(game, state, pacman_rng);
    const GhostCommands commands = ghosts.Decide(game, state, ghost_rng);
    ev = game.Step(state, move, commands, engine_rng);
  }
  GameOutcome out;
  out.score = state.score;
  out.length = state.total_time;
  out.end = ev.caught && !ev.level_cleared ? GameEnd::kCaught
            : ev.level_cleared             ? GameEnd::kCleared
                                           : GameEnd::kTimeLimit;
  return out;
}

}  // namespace ltt
