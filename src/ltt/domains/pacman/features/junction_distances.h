// The maze distance d(n, J) from every node to every junction, one contiguous row of 16-bit
// values per node in the order of Maze::junctions(), so a per-state pass over all junctions
// reads one row instead of gathering from the all-pairs table. Rows are padded as
// GhostDistanceIndex pads its own (GhostDistanceIndex::Padded), with 0.
#pragma once

#include <cstdint>
#include <vector>

#include "ltt/domains/pacman/engine/ghost_distance_index.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

class JunctionDistances {
 public:
  explicit JunctionDistances(const Maze& maze);
  int stride() const { return stride_; }  // entries per row, padding included
  const std::int16_t* row(int node) const {
    return values_.data() + static_cast<std::size_t>(node) * static_cast<std::size_t>(stride_);
  }

 private:
  int stride_ = 0;
  std::vector<std::int16_t> values_;  // [node][junction id, padded]
};

}  // namespace ltt
