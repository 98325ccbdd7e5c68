// Immutable tables derived from a maze (T constructible from `const Maze&`), built once per
// maze on first use and shared by every feature set instance on it, across threads. Feature
// sets on the same maze then cost little to construct and only read at extraction.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

template <class T>
std::shared_ptr<const T> PerMaze(const std::shared_ptr<const Maze>& maze) {
  // keyed by the maze's ownership, so a new maze at a dead one's address is not mistaken for it
  struct Entry {
    std::weak_ptr<const Maze> maze;
    std::shared_ptr<const T> table;
  };
  static std::mutex mutex;
  static std::vector<Entry> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::erase_if(cache, [](const Entry& e) { return e.maze.expired(); });
  for (const Entry& e : cache)
    if (!e.maze.owner_before(maze) && !maze.owner_before(e.maze)) return e.table;
  auto table = std::make_shared<const T>(*maze);
  cache.push_back({maze, table});
  return table;
}

}  // namespace ltt
