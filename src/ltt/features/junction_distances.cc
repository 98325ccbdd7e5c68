#include "ltt/features/junction_distances.h"

#include "ltt/core/check.h"

namespace ltt {

JunctionDistances::JunctionDistances(const Maze& maze)
    : count_(static_cast<int>(maze.junctions().size())) {
  values_.reserve(static_cast<std::size_t>(maze.num_nodes()) * static_cast<std::size_t>(count_));
  for (int n = 0; n < maze.num_nodes(); ++n)
    for (int j : maze.junctions())
      values_.push_back(static_cast<std::int16_t>(maze.distance(n, j)));
  LTT_CHECK_LE(maze.max_distance(), 32767);  // fits 16 bits
}

}  // namespace ltt
