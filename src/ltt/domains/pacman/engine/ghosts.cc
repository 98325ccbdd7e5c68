#include "ltt/domains/pacman/engine/ghosts.h"

#include "ltt/core/error.h"

namespace ltt {

GhostCommands StandardGhosts::Decide(const Game& game, const GameState& state, Rng& rng) const {
  GhostCommands commands;
  commands.fill(Move::kNeutral);
  const auto enum_size = static_cast<std::uint32_t>(game.rules().move_enumeration_size);
  for (std::size_t g = 0; g < kNumGhosts; ++g) {
    const GhostState& ghost = state.ghosts[g];
    if (!game.NeedsDecision(ghost)) continue;
    // the random value is drawn even when the chase overwrites it
    Move command = MoveFromIndex(static_cast<int>(rng.Below(enum_size)));
    if (rng.Uniform() < chase_)
      command = game.maze().GreedyMove(ghost.node, state.pacman_node, ghost.last_move,
                                       /*towards=*/!ghost.edible());
    commands[g] = command;
  }
  return commands;
}

GhostCommands RandomGhosts::Decide(const Game& game, const GameState& state, Rng& rng) const {
  GhostCommands commands;
  commands.fill(Move::kNeutral);
  const auto enum_size = static_cast<std::uint32_t>(game.rules().move_enumeration_size);
  for (std::size_t g = 0; g < kNumGhosts; ++g)
    if (game.NeedsDecision(state.ghosts[g]))
      commands[g] = MoveFromIndex(static_cast<int>(rng.Below(enum_size)));
  return commands;
}

std::unique_ptr<GhostController> MakeGhostController(const std::string& name) {
  if (name == "standard") return std::make_unique<StandardGhosts>();
  if (name == "random") return std::make_unique<RandomGhosts>();
  throw Error("ghosts '" + name + "': expected 'standard' or 'random'");
}

}  // namespace ltt
