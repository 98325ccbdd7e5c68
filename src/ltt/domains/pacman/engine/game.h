// The rules of Ms. Pac-Man as one immutable object: a maze plus constants. A Game makes
// initial states and advances a state by one step in the reference engine's order (Pac-Man's
// move, pill, power pill, ghosts, contacts, lair times, clock, level end). It holds nothing
// mutable, so one Game serves every thread.
#pragma once

#include <memory>

#include "ltt/core/rng.h"
#include "ltt/domains/pacman/engine/game_state.h"
#include "ltt/domains/pacman/engine/maze.h"
#include "ltt/domains/pacman/engine/rules.h"

namespace ltt {

class Game {
 public:
  explicit Game(std::shared_ptr<const Maze> maze, Rules rules = Rules::Paper());

  GameState NewGame() const;
  // Advances `state` by one step. `game_rng` serves only the ghosts' last-resort random
  // move (step 4 of game.cc: a ghost that can neither take its command nor keep going). A
  // state that is already over is left unchanged.
  StepEvents Step(GameState& state, Move pacman, const GhostCommands& ghosts, Rng& game_rng) const;

  // The moves Pac-Man may choose from: legal(Pac-Man's node), reversal included.
  const MoveList& LegalMoves(const GameState& state) const {
    return maze_->legal(state.pacman_node);
  }
  // A ghost controller is asked only for ghosts that need a decision
  // (as in the reference framework): at a junction, or just out of the lair, and not in an
  // edible skip step.
  bool NeedsDecision(const GhostState& ghost) const;

  const Maze& maze() const { return *maze_; }
  const std::shared_ptr<const Maze>& maze_ptr() const { return maze_; }
  const Rules& rules() const { return rules_; }

 private:
  void ResetAfterCapture(GameState& state) const;

  std::shared_ptr<const Maze> maze_;
  Rules rules_;
};

}  // namespace ltt
