// An immutable maze: the node graph of a Ms. Pac-Man maze and everything derived from it
// once, at load time: legal-move lists, junctions, the all-pairs shortest-path table, the
// ghost no-reversal distance of the reference framework and the greedy ghost moves.
//
// Nodes are the corridor cells of the maze text in row-major order, then the lair (a node
// with no neighbours). Maze A, its distances and move lists are the reference framework's;
// the text format is documented in data/mazes/a.maze.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ltt/domains/pacman/engine/move.h"

namespace ltt {

inline constexpr int kNoNode = -1;

// Up to four moves in direction order; a small value type for legal-move lists.
class MoveList {
 public:
  void Add(Move m) { moves_[static_cast<std::size_t>(size_++)] = m; }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Move operator[](int i) const { return moves_[static_cast<std::size_t>(i)]; }
  const Move* begin() const { return moves_.data(); }
  const Move* end() const { return moves_.data() + size_; }
  bool Contains(Move m) const {
    for (Move x : *this)
      if (x == m) return true;
    return false;
  }
  // Position of m in the list, or -1.
  int IndexOf(Move m) const {
    for (int i = 0; i < size_; ++i)
      if (moves_[static_cast<std::size_t>(i)] == m) return i;
    return -1;
  }

 private:
  std::array<Move, kNumDirections> moves_{};
  int size_ = 0;
};

// One corridor entry of a node: the walk from it to the first junction in one direction,
// the building block of the ghost distance (ghost_distance.cc).
struct CorridorEntry {
  int junction = kNoNode;  // the junction the walk ends on
  Move first_move = Move::kNeutral;
  Move entering_move = Move::kNeutral;  // the move that stepped onto the junction
  std::vector<int> path;                // nodes stepped on after the start, junction included
  std::vector<int> back_path;           // path without the junction, reversed, then the start
};

class Maze {
 public:
  // Parses the project's maze text; `source` names it in error messages (file:line:col).
  static std::shared_ptr<const Maze> Parse(std::string_view text, std::string_view source);
  static std::shared_ptr<const Maze> LoadFile(const std::string& path);
  // Maze A of the Ms. Pac-Man vs Ghosts framework, compiled into the library.
  static std::shared_ptr<const Maze> A();

  const std::string& name() const { return name_; }
  int num_nodes() const { return static_cast<int>(x_.size()); }
  int width() const { return width_; }
  int height() const { return height_; }
  int x(int n) const { return x_[Idx(n)]; }
  int y(int n) const { return y_[Idx(n)]; }
  // Node reached from n by direction d, or kNoNode (also for non-direction moves).
  int neighbour(int n, Move d) const {
    return IsDirection(d) ? neighbours_[Idx(n) * 4 + static_cast<std::size_t>(d)] : kNoNode;
  }
  int pill_index(int n) const { return pill_index_[Idx(n)]; }
  int power_pill_index(int n) const { return power_pill_index_[Idx(n)]; }
  int num_pills() const { return static_cast<int>(pill_nodes_.size()); }
  int num_power_pills() const { return static_cast<int>(power_pill_nodes_.size()); }
  int pill_node(int k) const { return pill_nodes_[Idx(k)]; }
  int power_pill_node(int k) const { return power_pill_nodes_[Idx(k)]; }
  int pacman_start() const { return pacman_start_; }
  int ghost_start() const { return ghost_start_; }
  int lair() const { return lair_; }
  // Node on grid cell (x, y), or kNoNode.
  int NodeAt(int x, int y) const;

  // A junction has three or four neighbours.
  bool is_junction(int n) const { return junction_id_[Idx(n)] >= 0; }
  const std::vector<int>& junctions() const { return junctions_; }
  int num_neighbours(int n) const { return legal_[Idx(n)].size(); }

  // legal(n): directions with a neighbour, in direction order.
  const MoveList& legal(int n) const { return legal_[Idx(n)]; }
  // legal(n, last): legal(n) without opposite(last); all of legal(n) when last is NEUTRAL.
  const MoveList& legal(int n, Move last) const {
    return legal_no_reverse_[Idx(n) * 5 +
                             static_cast<std::size_t>(IsDirection(last) ? Index(last) : 4)];
  }
  // First direction (in order) whose neighbour is b, or NEUTRAL when b is not adjacent.
  Move MoveTo(int a, int b) const;

  // Breadth-first distance; -1 for any pair with the lair node other than (lair, lair).
  int distance(int a, int b) const {
    return distances_[Idx(a) * static_cast<std::size_t>(num_nodes()) + Idx(b)];
  }
  int max_distance() const { return max_distance_; }
  // Where distance(a, b) is stored: for callers that fetch it ahead of use (the table is
  // large, and a row is far from the last one asked).
  const std::int16_t* distance_address(int a, int b) const {
    return &distances_[Idx(a) * static_cast<std::size_t>(num_nodes()) + Idx(b)];
  }

  // The reference framework's ghost distance g(a, b, last), step by step in ghost_distance.cc.
  int ghost_distance(int a, int b, Move last) const;
  // Junction table D(J, m, K); -1 when m is not legal at J.
  int junction_distance(int j, Move m, int k) const;
  // The exact shortest no-reversal walk (what the table would hold without the
  // reference's inexact entries).
  int exact_junction_distance(int j, Move m, int k) const;
  const std::vector<CorridorEntry>& corridor_entries(int n) const { return entries_[Idx(n)]; }

  // Greedy ghost move from n towards (or away from) target, never reversing `last`
  // (by shortest-path distance, as the reference framework's ghosts move). NEUTRAL when
  // there is no candidate.
  Move GreedyMove(int n, int target, Move last, bool towards) const;

 private:
  Maze() = default;
  static std::size_t Idx(int n) { return static_cast<std::size_t>(n); }
  void Derive();
  void BuildDistances();
  void BuildCorridorEntries();
  void BuildJunctionTable();
  std::size_t JunctionSlot(int j, Move m, int k) const;

  friend class MazeBuilder;

  std::string name_;
  int width_ = 0, height_ = 0;
  std::vector<int> x_, y_, neighbours_, pill_index_, power_pill_index_;
  std::vector<int> pill_nodes_, power_pill_nodes_;
  int pacman_start_ = kNoNode, ghost_start_ = kNoNode, lair_ = kNoNode;
  std::vector<int> cell_to_node_;  // width * height, kNoNode for walls

  std::vector<int> junction_id_, junctions_;
  std::vector<MoveList> legal_, legal_no_reverse_;
  std::vector<std::int16_t> distances_;
  int max_distance_ = 0;

  std::vector<std::vector<CorridorEntry>> entries_;
  std::vector<int> junction_table_, exact_junction_table_;  // [J][4][J]

  struct JunctionOverride {
    int from, to, value;
    Move move;
  };
  std::vector<JunctionOverride> junction_overrides_;
};

}  // namespace ltt
