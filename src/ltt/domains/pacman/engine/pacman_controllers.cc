#include "ltt/domains/pacman/engine/pacman_controllers.h"

#include "ltt/core/error.h"

namespace ltt {

Move FirstLegalPacman::Decide(const Game& game, const GameState& state, Rng& /*rng*/) {
  return game.LegalMoves(state)[0];
}

Move RandomLegalPacman::Decide(const Game& game, const GameState& state, Rng& rng) {
  const MoveList& legal = game.LegalMoves(state);
  return legal[static_cast<int>(rng.Below(static_cast<std::uint32_t>(legal.size())))];
}

Move RandomEnumPacman::Decide(const Game& game, const GameState& /*state*/, Rng& rng) {
  const auto size = static_cast<std::uint32_t>(game.rules().move_enumeration_size);
  return MoveFromIndex(static_cast<int>(rng.Below(size)));
}

std::unique_ptr<PacmanController> MakePacmanController(const std::string& name) {
  if (name == "first-legal") return std::make_unique<FirstLegalPacman>();
  if (name == "random-legal") return std::make_unique<RandomLegalPacman>();
  if (name == "random-enum") return std::make_unique<RandomEnumPacman>();
  throw Error("pacman '" + name + "': expected 'first-legal', 'random-legal' or 'random-enum'");
}

}  // namespace ltt
