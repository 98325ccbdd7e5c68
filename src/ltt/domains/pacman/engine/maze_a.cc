// Maze A, compiled in from data/mazes/a.maze (see the generated maze_a_text.cc).
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

extern const char* const kMazeAText;

std::shared_ptr<const Maze> Maze::A() {
  // built once per process; Maze is immutable, so sharing it across threads is safe
  static const std::shared_ptr<const Maze> maze = Parse(kMazeAText, "maze A (built in)");
  return maze;
}

}  // namespace ltt
