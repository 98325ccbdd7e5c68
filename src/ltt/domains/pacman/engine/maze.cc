// Graph facts derived once per maze: junctions, move lists, shortest paths, greedy moves.
#include "ltt/domains/pacman/engine/maze.h"

#include <algorithm>
#include <limits>

#include "ltt/core/check.h"

namespace ltt {

int Maze::NodeAt(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return kNoNode;
  if (lair_ != kNoNode && x == x_[Idx(lair_)] && y == y_[Idx(lair_)]) return lair_;
  const int cell = y * width_ + x;
  return cell_to_node_[static_cast<std::size_t>(cell)];
}

Move Maze::MoveTo(int a, int b) const {
  for (Move d : kDirections)
    if (neighbour(a, d) == b) return d;
  return Move::kNeutral;
}

void Maze::Derive() {
  const auto n_nodes = static_cast<std::size_t>(num_nodes());
  // move lists, in direction order
  legal_.assign(n_nodes, MoveList{});
  legal_no_reverse_.assign(n_nodes * 5, MoveList{});
  junction_id_.assign(n_nodes, -1);
  junctions_.clear();
  for (int n = 0; n < num_nodes(); ++n) {
    for (Move d : kDirections)
      if (neighbour(n, d) != kNoNode) legal_[Idx(n)].Add(d);
    for (int last = 0; last < 5; ++last) {
      const Move excluded = last < 4 ? Opposite(MoveFromIndex(last)) : Move::kNeutral;
      for (Move d : legal_[Idx(n)])
        if (d != excluded) legal_no_reverse_[Idx(n) * 5 + static_cast<std::size_t>(last)].Add(d);
    }
    if (legal_[Idx(n)].size() > 2) {
      junction_id_[Idx(n)] = static_cast<int>(junctions_.size());
      junctions_.push_back(n);
    }
  }
  BuildDistances();
  BuildCorridorEntries();
  BuildJunctionTable();
}

void Maze::BuildDistances() {
  const int n_nodes = num_nodes();
  distances_.assign(Idx(n_nodes) * Idx(n_nodes), -1);
  max_distance_ = 0;
  std::vector<int> queue;
  queue.reserve(Idx(n_nodes));
  for (int source = 0; source < n_nodes; ++source) {
    std::int16_t* row = &distances_[Idx(source) * Idx(n_nodes)];
    row[source] = 0;
    queue.assign(1, source);
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int at = queue[i];
      for (Move d : kDirections) {
        const int nb = neighbour(at, d);
        if (nb != kNoNode && row[nb] < 0) {
          row[nb] = static_cast<std::int16_t>(row[at] + 1);
          max_distance_ = std::max(max_distance_, static_cast<int>(row[nb]));
          queue.push_back(nb);
        }
      }
    }
  }
}

Move Maze::GreedyMove(int n, int target, Move last, bool towards) const {
  Move best = Move::kNeutral;
  int best_score = 0;
  for (Move d : legal(n, last)) {
    const int score = distance(neighbour(n, d), target);
    // strict comparisons: ties go to the earliest direction
    if (best == Move::kNeutral || (towards ? score < best_score : score > best_score)) {
      best = d;
      best_score = score;
    }
  }
  return best;
}

}  // namespace ltt
