// ASCII drawing of a state, at half the maze grid's resolution so it fits a terminal.
#pragma once

#include <string>

#include "ltt/domains/pacman/engine/game_state.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

// '#' wall, ' ' corridor, '.' pill, 'o' power pill, 'M' Ms. Pac-Man, ghosts B P I S
// (lower case while edible; ghosts in the lair are listed, not drawn).
std::string DrawState(const Maze& maze, const GameState& state);

}  // namespace ltt
