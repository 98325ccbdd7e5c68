#include "ltt/domains/pacman/features/junction_distances.h"

#include "ltt/core/check.h"

namespace ltt {

JunctionDistances::JunctionDistances(const Maze& maze)
    : stride_(GhostDistanceIndex::Padded(static_cast<int>(maze.junctions().size()))) {
  values_.reserve(static_cast<std::size_t>(maze.num_nodes()) * static_cast<std::size_t>(stride_));
  for (int n = 0; n < maze.num_nodes(); ++n) {
    for (int j : maze.junctions())
      values_.push_back(static_cast<std::int16_t>(maze.distance(n, j)));
    values_.resize(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(stride_), 0);
  }
  LTT_CHECK_LE(maze.max_distance(), 32767);  // fits 16 bits
}

}  // namespace ltt
