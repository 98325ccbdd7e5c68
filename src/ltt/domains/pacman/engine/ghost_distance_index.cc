#include "ltt/domains/pacman/engine/ghost_distance_index.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "ltt/core/check.h"

namespace ltt {

GhostDistanceIndex::GhostDistanceIndex(const Maze& maze) {
  const auto n_nodes = static_cast<std::size_t>(maze.num_nodes());
  junction_id_.assign(n_nodes, -1);
  const std::vector<int>& junctions = maze.junctions();
  num_junctions_ = static_cast<int>(junctions.size());
  for (int j = 0; j < num_junctions_; ++j)
    junction_id_[static_cast<std::size_t>(junctions[static_cast<std::size_t>(j)])] = j;

  nodes_.assign(n_nodes, NodeEntries{});
  for (int n = 0; n < maze.num_nodes(); ++n) {
    NodeEntries& ne = nodes_[static_cast<std::size_t>(n)];
    ne.junction_id = junction_id_[static_cast<std::size_t>(n)];
    const std::vector<CorridorEntry>& entries = maze.corridor_entries(n);
    LTT_CHECK_LE(entries.size(), ne.entries.size());
    for (const CorridorEntry& e : entries) {
      Entry& out = ne.entries[static_cast<std::size_t>(ne.count++)];
      out.junction = e.junction;
      out.junction_id = junction_id_[static_cast<std::size_t>(e.junction)];
      out.entering = e.entering_move;
      out.has_back = !e.back_path.empty();
      out.back = out.has_back ? maze.MoveTo(e.junction, e.back_path.front()) : Move::kNeutral;
      out.length = static_cast<int>(e.path.size());
    }
    // step 2: the start entry for each last move
    for (int li = 0; li < 5; ++li) {
      int start = 0;
      if (!maze.is_junction(n) && li < 4) {
        const Move last = MoveFromIndex(li);
        for (int i = 0; i < ne.count; ++i) {
          if (entries[static_cast<std::size_t>(i)].first_move != Opposite(last)) {
            start = i;
            break;
          }
        }
      }
      ne.start[static_cast<std::size_t>(li)] = static_cast<std::uint8_t>(start);
    }
  }

  // step 5b, reduced: the best table value over the moves allowed after entering J with M
  const auto count = static_cast<std::size_t>(num_junctions_);
  stride_ = Padded(num_junctions_);
  const auto stride = static_cast<std::size_t>(stride_);
  best_.assign(count * 5 * stride, 0);
  for (std::size_t j = 0; j < count; ++j) {
    for (int mi = 0; mi < 5; ++mi) {
      const Move entered = mi < 4 ? MoveFromIndex(mi) : Move::kNeutral;
      for (std::size_t k = 0; k < count; ++k) {
        int best = kNone;
        for (Move m : maze.legal(junctions[j], entered))
          best = std::min(best, maze.junction_distance(junctions[j], m, junctions[k]));
        LTT_CHECK_LE(best, kNone);  // fits the table
        best_[(j * 5 + static_cast<std::size_t>(mi)) * stride + k] =
            static_cast<std::int16_t>(best);
      }
    }
  }
  CheckPathKeys(maze);
}

// Step 3 is answered from entry keys (junction, entering move, length) instead of scanning
// the start path. That is exact when every path node carries the key of its position and no
// two nodes share a key; true of any maze whose corridors can be walked both ways, and
// checked here rather than assumed.
void GhostDistanceIndex::CheckPathKeys(const Maze& maze) const {
  std::map<std::tuple<int, int, int>, int> owner;  // key -> node
  for (int n = 0; n < maze.num_nodes(); ++n) {
    if (maze.is_junction(n)) continue;
    const NodeEntries& ne = nodes_[static_cast<std::size_t>(n)];
    for (int i = 0; i < ne.count; ++i) {
      const Entry& e = ne.entries[static_cast<std::size_t>(i)];
      for (int k = 0; k < i; ++k) {  // one entry per (junction, entering move)
        const Entry& f = ne.entries[static_cast<std::size_t>(k)];
        LTT_CHECK(f.junction != e.junction || f.entering != e.entering);
      }
      const auto [it, inserted] =
          owner.emplace(std::make_tuple(e.junction, Index(e.entering), e.length), n);
      LTT_CHECK(inserted || it->second == n);
    }
  }
  for (int n = 0; n < maze.num_nodes(); ++n) {
    for (const CorridorEntry& e : maze.corridor_entries(n)) {
      const int length = static_cast<int>(e.path.size());
      for (int k = 0; k + 1 < length; ++k) {
        const auto it =
            owner.find(std::make_tuple(e.junction, Index(e.entering_move), length - k - 1));
        LTT_CHECK(it != owner.end() && it->second == e.path[static_cast<std::size_t>(k)]);
      }
    }
  }
}

int GhostDistanceIndex::Distance(const Origin& o, int b) const {
  const NodeEntries& target = nodes_[static_cast<std::size_t>(b)];
  if (target.junction_id >= 0) return DistanceToJunction(o, b, target.junction_id);
  // 1. trivial cases
  if (o.from == b || o.stuck) return 0;
  // 3. the target lies on the start path (b is no junction, so not at its end)
  if (!o.at_junction) {
    for (int i = 0; i < target.count; ++i) {
      const Entry& t = target.entries[static_cast<std::size_t>(i)];
      if (t.junction == o.junction && t.entering == o.path_entering && t.length < o.length)
        return o.length - t.length;
    }
  }
  // 5. best way from J into one of b's corridors
  int best = std::numeric_limits<int>::max();
  const Move reverse = Opposite(o.entered);
  for (int i = 0; i < target.count; ++i) {
    const Entry& t = target.entries[static_cast<std::size_t>(i)];
    if (t.junction == o.junction && t.has_back && t.back != reverse) {
      best = t.length;  // assignment, as the reference does
      break;
    }
    const int table = o.best[t.junction_id];
    if (table != kNone) best = std::min(best, table + t.length);
  }
  return o.length + best;
}

}  // namespace ltt
