// The reference framework's ghost distance g(a, b, L): a no-reversal approximation built
// from corridor entries and a junction-to-junction table (steps 1-5 below).
// It is deliberately not the exact no-reversal distance; the custom features depend on
// its exact values, including the reference table's inexact entries (kept as overrides in
// the maze file).
#include <limits>
#include <queue>

#include "ltt/core/check.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {
namespace {

// Follows a corridor from `start` with first move `m` to the first junction.
CorridorEntry WalkCorridor(const Maze& maze, int start, Move m) {
  CorridorEntry e;
  e.first_move = m;
  int at = start;
  Move move = m;
  for (int steps = 0;; ++steps) {
    LTT_CHECK_LT(steps, maze.num_nodes());  // a corridor loop without junctions
    at = maze.neighbour(at, move);
    e.path.push_back(at);
    if (maze.is_junction(at)) break;
    const MoveList& onward = maze.legal(at, move);
    LTT_CHECK(!onward.empty());  // a dead end
    move = onward[0];
  }
  e.junction = at;
  e.entering_move = move;
  e.back_path.assign(e.path.rbegin() + 1, e.path.rend());
  e.back_path.push_back(start);
  return e;
}

}  // namespace

void Maze::BuildCorridorEntries() {
  entries_.assign(Idx(num_nodes()), {});
  for (int n = 0; n < num_nodes(); ++n) {
    if (n == lair_ || legal(n).empty()) continue;
    if (is_junction(n)) {
      CorridorEntry self;
      self.junction = n;
      entries_[Idx(n)].push_back(self);
      continue;
    }
    for (Move m : legal(n)) entries_[Idx(n)].push_back(WalkCorridor(*this, n, m));
  }
}

std::size_t Maze::JunctionSlot(int j, Move m, int k) const {
  const auto count = junctions_.size();
  return (static_cast<std::size_t>(junction_id_[Idx(j)]) * 4 + static_cast<std::size_t>(m)) *
             count +
         static_cast<std::size_t>(junction_id_[Idx(k)]);
}

// Exact shortest no-reversal walks between junctions: Dijkstra over (junction, entering
// move) states, the edges being the corridors that leave a junction.
void Maze::BuildJunctionTable() {
  const auto count = junctions_.size();
  junction_table_.assign(count * 4 * count, -1);
  constexpr int kInf = std::numeric_limits<int>::max();
  // corridor from every junction in every legal direction
  std::vector<CorridorEntry> corridors(count * 4);
  for (std::size_t j = 0; j < count; ++j)
    for (Move m : legal(junctions_[j]))
      corridors[j * 4 + Idx(Index(m))] = WalkCorridor(*this, junctions_[j], m);

  using Item = std::pair<int, int>;  // (distance, state = junction id * 4 + entering move)
  std::vector<int> best(count * 4);
  for (std::size_t j = 0; j < count; ++j) {
    for (Move m : legal(junctions_[j])) {
      std::fill(best.begin(), best.end(), kInf);
      std::priority_queue<Item, std::vector<Item>, std::greater<>> frontier;
      const CorridorEntry& first = corridors[j * 4 + Idx(Index(m))];
      const int s0 = junction_id_[Idx(first.junction)] * 4 + Index(first.entering_move);
      best[Idx(s0)] = static_cast<int>(first.path.size());
      frontier.emplace(best[Idx(s0)], s0);
      while (!frontier.empty()) {
        const auto [dist, state] = frontier.top();
        frontier.pop();
        if (dist > best[Idx(state)]) continue;
        const int at = junctions_[Idx(state / 4)];
        const Move entered = MoveFromIndex(state % 4);
        for (Move next : legal(at, entered)) {
          const CorridorEntry& c = corridors[Idx(state / 4) * 4 + Idx(Index(next))];
          const int s = junction_id_[Idx(c.junction)] * 4 + Index(c.entering_move);
          const int nd = dist + static_cast<int>(c.path.size());
          if (nd < best[Idx(s)]) {
            best[Idx(s)] = nd;
            frontier.emplace(nd, s);
          }
        }
      }
      for (std::size_t k = 0; k < count; ++k) {
        int shortest = kInf;
        for (int e = 0; e < 4; ++e) shortest = std::min(shortest, best[k * 4 + Idx(e)]);
        junction_table_[JunctionSlot(junctions_[j], m, junctions_[k])] =
            shortest == kInf ? -1 : shortest;
      }
    }
  }
  exact_junction_table_ = junction_table_;
}

int Maze::junction_distance(int j, Move m, int k) const {
  if (!is_junction(j) || !is_junction(k) || !IsDirection(m)) return -1;
  return junction_table_[JunctionSlot(j, m, k)];
}

int Maze::exact_junction_distance(int j, Move m, int k) const {
  if (!is_junction(j) || !is_junction(k) || !IsDirection(m)) return -1;
  return exact_junction_table_[JunctionSlot(j, m, k)];
}

int Maze::ghost_distance(int a, int b, Move last) const {
  // 1. trivial cases
  if (a == b || legal(a).empty()) return 0;
  // 2. the corridor the ghost is assumed to run along
  const std::vector<CorridorEntry>& from = entries_[Idx(a)];
  const CorridorEntry* start = &from.front();
  if (!is_junction(a) && IsDirection(last)) {
    for (const CorridorEntry& e : from) {
      if (e.first_move != Opposite(last)) {
        start = &e;
        break;
      }
    }
  }
  // 3. the target lies on that corridor
  for (std::size_t i = 0; i < start->path.size(); ++i)
    if (start->path[i] == b) return static_cast<int>(i) + 1;
  // 4. continue from the corridor's junction
  const int j = start->junction;
  const Move entered = start->entering_move != Move::kNeutral ? start->entering_move : last;
  // 5. best way from that junction into one of b's corridors
  int best = std::numeric_limits<int>::max();
  for (const CorridorEntry& t : entries_[Idx(b)]) {
    if (t.junction == j && !t.back_path.empty() &&
        MoveTo(j, t.back_path.front()) != Opposite(entered)) {
      best = static_cast<int>(t.path.size());  // assignment, as the reference does
      break;
    }
    for (Move m : legal(j)) {
      if (IsDirection(entered) && Opposite(m) == entered) continue;
      const int candidate =
          junction_table_[JunctionSlot(j, m, t.junction)] + static_cast<int>(t.path.size());
      if (candidate < best) best = candidate;
    }
  }
  return static_cast<int>(start->path.size()) + best;
}

}  // namespace ltt
