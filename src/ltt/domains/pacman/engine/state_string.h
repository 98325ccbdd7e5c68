// The reference framework's state string: 28 comma-separated fields. Printing and parsing
// round-trip exactly; the game-over flag is not part of it.
#pragma once

#include <string>
#include <string_view>

#include "ltt/domains/pacman/engine/game_state.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

std::string FormatState(const Maze& maze, const GameState& state);
// Throws ltt::Error naming the field (number and meaning), the bad value and what was
// expected.
GameState ParseState(const Maze& maze, std::string_view text);

}  // namespace ltt
