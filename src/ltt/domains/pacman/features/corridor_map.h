// The corridors the custom features walk (their "corridor walk step"): from a
// node, step after step, turning at corners, up to the first junction. Worked out once per
// maze, so an exploration takes a whole corridor at once and visits single nodes only where
// a ghost or a power pill is.
//
// There is one corridor per junction and legal move there; a walk starting inside a corridor
// is a suffix of one of them (or, on a maze where that fails, of an extra corridor starting
// on that node), so every walk is a chain of corridors.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

class CorridorMap {
 public:
  // A pill or power pill on a corridor: its position on the corridor and its index.
  struct Item {
    int position;
    int index;
  };
  struct Corridor {
    int begin = 0;              // its first node in the node and heading arrays
    int length = 0;             // nodes stepped on, the final junction included
    int end = kNoNode;          // the junction it ends on
    int end_id = -1;            // its position in Maze::junctions()
    std::array<int, 3> next{};  // corridors leaving `end` without reversing, in move order
    int num_next = 0;
    int pills_begin = 0, pills_end = 0;    // its pills, by position
    int powers_begin = 0, powers_end = 0;  // its power pills, by position
  };
  // Where a walk starts: the corridor and the position of the first node stepped on.
  struct Start {
    int corridor = -1;
    int position = 0;
  };
  // A node's place on a corridor (a junction lies at the end of the corridors entering it).
  struct Place {
    int corridor;
    int position;
  };

  // A corridor a walk may take after a given one, within kBranchLevels corridors of it.
  struct Branch {
    std::int16_t corridor;
    std::int16_t end_id;  // the corridor's
    std::int16_t before;  // nodes stepped on between the given corridor's end and its start
    std::int16_t after;   // ... and its end: before + its length
    std::uint8_t depth;   // corridors after the given one, 1..kBranchLevels
    std::int16_t skip;    // the index after its own branches
  };
  static constexpr int kBranchLevels = 4;

  explicit CorridorMap(const Maze& maze);

  int num_corridors() const { return static_cast<int>(corridors_.size()); }
  const Corridor& corridor(int c) const { return corridors_[static_cast<std::size_t>(c)]; }
  int node(const Corridor& c, int i) const {
    return nodes_[static_cast<std::size_t>(c.begin) + static_cast<std::size_t>(i)];
  }
  // The move that stepped onto node i (after any corner turn before it).
  Move heading(const Corridor& c, int i) const {
    return headings_[static_cast<std::size_t>(c.begin) + static_cast<std::size_t>(i)];
  }
  std::span<const Item> pills(const Corridor& c) const {
    return {pills_.data() + c.pills_begin, static_cast<std::size_t>(c.pills_end - c.pills_begin)};
  }
  std::span<const Item> powers(const Corridor& c) const {
    return {powers_.data() + c.powers_begin,
            static_cast<std::size_t>(c.powers_end - c.powers_begin)};
  }
  // The walk from `node` with first move m (legal there).
  Start start(int node, Move m) const {
    return starts_[static_cast<std::size_t>(node) * 4 + static_cast<std::size_t>(Index(m))];
  }
  std::span<const Place> places(int node) const {
    const auto n = static_cast<std::size_t>(node);
    return {places_.data() + place_begin_[n],
            static_cast<std::size_t>(place_begin_[n + 1] - place_begin_[n])};
  }
  // Every way on from the end of c, up to kBranchLevels corridors, in the order a
  // depth-first walk that goes on in move order meets them (each corridor before its own
  // branches), so such a walk is a loop over a list, and a branch it does not take is
  // passed over by its skip index.
  std::span<const Branch> branches(int c) const {
    const auto i = static_cast<std::size_t>(c);
    return {branches_.data() + branch_begin_[i],
            static_cast<std::size_t>(branch_begin_[i + 1] - branch_begin_[i])};
  }
  // Sets of corridors as bits, `words()` 64-bit words each.
  static constexpr int kMaxLevels = 5;
  int words() const { return words_; }
  // The corridors a walk that goes on from the start of c through at most `levels`
  // corridors (c included, 1 <= levels <= kMaxLevels) may step on.
  std::span<const std::uint64_t> reach(int c, int levels) const {
    return {reach_.data() +
                (static_cast<std::size_t>(c) * kMaxLevels + static_cast<std::size_t>(levels - 1)) *
                    static_cast<std::size_t>(words_),
            static_cast<std::size_t>(words_)};
  }
  // Whether the two corridor sets share a corridor.
  static bool Meet(std::span<const std::uint64_t> a, std::span<const std::uint64_t> b) {
    for (std::size_t w = 0; w < a.size(); ++w)
      if (a[w] & b[w]) return true;
    return false;
  }

 private:
  int AddCorridor(const Maze& maze, int from, Move m);
  void Cover(int c);
  void BuildReach();
  void AddBranches(int c, int depth, int before, int begin);

  std::vector<Corridor> corridors_;
  std::vector<int> nodes_;
  std::vector<Move> headings_;
  std::vector<Item> pills_, powers_;
  std::vector<Start> starts_;  // [node][move]
  std::vector<Place> places_;
  std::vector<int> place_begin_;  // per node, plus one
  int words_ = 0;
  std::vector<std::uint64_t> reach_;  // [corridor][levels - 1][word]
  std::vector<Branch> branches_;
  std::vector<int> branch_begin_;  // per corridor, plus one
};

}  // namespace ltt
