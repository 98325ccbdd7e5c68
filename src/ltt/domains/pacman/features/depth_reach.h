// Where the depth features' walks go. The walks depend on the maze
// alone, so for every Pac-Man node and first move the smallest depth of each node reached is
// worked out once: the pills and power pills by depth, and a compact node -> depth lookup
// for the ghosts. Extraction then only asks which of those objects a state still has.
//
// The lookup is by "unit": a run of straight corridor nodes (two opposite neighbours, not a
// junction) or a single other node. A walk that enters a run crosses all of it, so all its
// nodes share one depth; the only exception is Pac-Man's own run, whose nodes ahead of him
// are walked first (depth 0). Both facts are checked for every row when the table is built.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ltt/domains/pacman/engine/game_state.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

class DepthReach {
 public:
  static constexpr int kDepth = 4;
  static constexpr int kUnreached = 15;

  // Some of the pills, as a mask of one PillSet word.
  struct PillWord {
    std::uint64_t mask = 0;
    int word = 0;
  };
  // The walks from one node with one first move.
  struct Row {
    // the pills first reached at depth k: pill_words_[pills[k], pills[k+1]), their nonzero
    // words only (pills near each other mostly share words)
    std::array<int, kDepth + 1> pills{};
    std::array<std::uint8_t, kDepth> powers{};  // bit p: power pill p first reached at depth k
    int units = 0;                   // first byte of this row's unit depths (two units per byte)
    int own_unit = -1;               // Pac-Man's run, when he stands inside one
    int ahead_lo = 1, ahead_hi = 0;  // its positions walked first, at depth 0
  };

  explicit DepthReach(const Maze& maze);

  const Row& row(int node, Move m) const {
    return rows_[static_cast<std::size_t>(node) * 4 + static_cast<std::size_t>(Index(m))];
  }
  // As masks, so a state's count is a bit count or two rather than a test per pill index.
  std::span<const PillWord> pills(const Row& r, int depth) const {
    const auto k = static_cast<std::size_t>(depth);
    return {pill_words_.data() + r.pills[k], static_cast<std::size_t>(r.pills[k + 1] - r.pills[k])};
  }
  std::uint8_t powers(const Row& r, int depth) const {
    return r.powers[static_cast<std::size_t>(depth)];
  }
  // The depth at which the walks of `r` first reach `node`, or kUnreached.
  int DepthOf(const Row& r, int node) const {
    const auto n = static_cast<std::size_t>(node);
    const int unit = unit_[n];
    if (unit == r.own_unit && position_[n] >= r.ahead_lo && position_[n] <= r.ahead_hi) return 0;
    const std::uint8_t pair =
        unit_depths_[static_cast<std::size_t>(r.units) + static_cast<std::size_t>(unit / 2)];
    return (unit & 1) ? pair >> 4 : pair & 15;
  }

 private:
  // Reused across rows while building.
  struct Scratch {
    std::vector<int> depth;       // per node, -1 when not reached
    std::vector<int> reached;     // the nodes reached
    std::vector<int> unit_depth;  // per unit, -1 when not seen yet
    std::vector<int> unit_count;  // per unit: its nodes reached (outside the part ahead)
  };
  void BuildUnits(const Maze& maze);
  void BuildRow(const Maze& maze, int node, Move m, Scratch& scratch);

  std::vector<int> unit_, position_;  // per node: its unit, its position along a run
  std::vector<int> unit_size_;
  int num_units_ = 0;
  std::vector<Row> rows_;  // [node][move]
  std::vector<PillWord> pill_words_;
  std::vector<std::uint8_t> unit_depths_;
};

}  // namespace ltt
