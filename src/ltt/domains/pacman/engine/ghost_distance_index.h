// The ghost distance g(a, b, L) of Maze::ghost_distance in constant time, for callers that ask
// it thousands of times per step (the custom features). Maze::ghost_distance stays the
// readable transcription of the reference framework's (ghost_distance.cc, steps 1-5); this
// index gives the same value for every triple from tables worked out once:
// - per node, its corridor entries reduced to (junction, entering move, length, the move
//   from the junction back into the corridor);
// - "b lies on a's start path" becomes "b has an entry ending on the same junction with the
//   same entering move, and is closer to it" (checked to be exact when the index is built);
// - per (junction J, entering move M, junction K), the smallest table value D(J, m, K) over
//   the moves m the ghost may take at J, so step 5 reads one number per entry of b.
// Build it from a finished maze (after the reference table overrides are applied).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

class GhostDistanceIndex {
 public:
  // Everything of g(a, ., L) that does not depend on the target: one ghost's point of view.
  struct Origin {
    int from = kNoNode;
    bool stuck = true;                    // a has no neighbours (the lair): every distance is 0
    bool at_junction = false;             // the start path is empty
    int junction = kNoNode;               // J, where the start path ends
    Move path_entering = Move::kNeutral;  // the move that steps onto J along the start path
    Move entered = Move::kNeutral;        // M: path_entering, or L when a is a junction
    int length = 0;                       // |start path|
    // by junction id K: the least D(J, m, K) over the moves m allowed after entering J by M
    const std::int16_t* best = nullptr;
  };

  explicit GhostDistanceIndex(const Maze& maze);

  // Inline (below): asked for every ghost of every state, and small.
  Origin From(int a, Move last) const;
  // g(origin.from, b, L); b must have neighbours (a corridor node), as for the maze's own.
  int Distance(const Origin& origin, int b) const;
  int Distance(int a, int b, Move last) const { return Distance(From(a, last), b); }
  // Distance(origin, b) for a junction b with junction_id(b) == id: the common case, inline.
  int DistanceToJunction(const Origin& o, int b, int id) const {
    if (o.from == b || o.stuck) return 0;
    if (b == o.junction) return o.length;  // it ends the start path
    return o.length + o.best[id];          // its self entry never satisfies 5a
  }
  // Rows of per-junction values (Origin::best here, JunctionDistances) are padded to a
  // multiple of 8 entries, so a pass over every junction in 16-bit lanes has no scalar tail;
  // the padding holds 0 and means nothing.
  static constexpr int kLanes = 8;
  static int Padded(int junctions) { return (junctions + kLanes - 1) / kLanes * kLanes; }
  // The junction's position in Maze::junctions(), or -1 for other nodes.
  int junction_id(int node) const { return nodes_[static_cast<std::size_t>(node)].junction_id; }

 private:
  static constexpr std::int16_t kNone = std::numeric_limits<std::int16_t>::max();
  struct Entry {
    int junction = kNoNode;
    int junction_id = -1;
    Move entering = Move::kNeutral;
    Move back = Move::kNeutral;  // MoveTo(junction, first node of the back path)
    bool has_back = false;
    int length = 0;
  };
  struct NodeEntries {
    int junction_id = -1;            // the node's, when it is a junction
    std::array<Entry, 2> entries{};  // a junction has one, other nodes one per move
    int count = 0;
    std::array<std::uint8_t, 5> start{};  // by last move (direction index, 4 = any other)
  };
  static int LastIndex(Move m) { return IsDirection(m) ? Index(m) : 4; }
  void CheckPathKeys(const Maze& maze) const;

  std::vector<NodeEntries> nodes_;
  std::vector<int> junction_id_;    // by node, -1 for non-junctions
  std::vector<std::int16_t> best_;  // [junction id][entered index 0..4][junction id, padded]
  int num_junctions_ = 0;
  int stride_ = 0;  // Padded(num_junctions_)
};

inline GhostDistanceIndex::Origin GhostDistanceIndex::From(int a, Move last) const {
  Origin o;
  o.from = a;
  const NodeEntries& ne = nodes_[static_cast<std::size_t>(a)];
  o.stuck = ne.count == 0;
  if (o.stuck) return o;
  const Entry& start =
      ne.entries[static_cast<std::size_t>(ne.start[static_cast<std::size_t>(LastIndex(last))])];
  o.at_junction = start.length == 0;
  o.junction = start.junction;
  o.path_entering = start.entering;
  o.entered = start.entering != Move::kNeutral ? start.entering : last;
  o.length = start.length;
  o.best = &best_[(static_cast<std::size_t>(start.junction_id) * 5 +
                   static_cast<std::size_t>(LastIndex(o.entered))) *
                  static_cast<std::size_t>(stride_)];
  return o;
}

}  // namespace ltt
