// The three explorations of the custom features (junction, feast, enemy), corridor by
// corridor. On a corridor only the nodes with a ghost or a power pill can stop a walk or
// change its result, so those are the only nodes looked at, in the reference code's order of
// checks.
#include <algorithm>

#include "ltt/features/custom_features.h"

namespace ltt {

// §2.1, from position `from` of `corridor`: the best safety of each junction reached per
// depth, the depth of the first corridor with a pill and no power pill, and the depth of the
// first power pill passed. The walk goes depth first, in move order, through the corridors'
// precomputed branch lists (CorridorMap::branches) rather than by recursion: the same
// corridors in the same order.
void CustomFeatures::ExploreJunctions(int corridor, int from) {
  if (!WalkJunctionCorridor(corridor, from, 0, 0)) return;
  const int walked = corridors_->corridor(corridor).length - from;
  static_assert(CorridorMap::kBranchLevels == kDepth - 1);
  const std::span<const CorridorMap::Branch> branches = corridors_->branches(corridor);
  for (std::size_t i = 0; i < branches.size();) {
    const CorridorMap::Branch& b = branches[i];
    const auto ci = static_cast<std::size_t>(b.corridor);
    bool on;
    if (((ghosts_on_[ci] & enemies_) | powers_on_[ci]) != 0) {
      on = WalkJunctionCorridor(b.corridor, 0, b.depth, walked + b.before);
    } else {
      // nothing on the corridor stops the walk: WalkJunctionCorridor's last part, inline
      const int safety =
          junction_nearest_[static_cast<std::size_t>(b.end_id)] - walked - b.after - kEat;
      on = safety > 0;
      if (on) {
        auto& best = depth_best_[static_cast<std::size_t>(b.depth)];
        best = std::max(best, safety);
        if (b.depth < pill_depth_ && PillOn(b.corridor)) pill_depth_ = b.depth;
      }
    }
    i = on ? i + 1 : static_cast<std::size_t>(b.skip);
  }
}

// One corridor of the junction walk, with `walked` steps done before it; false when the
// walk ends on it (and does not go on to its branches).
bool CustomFeatures::WalkJunctionCorridor(int corridor, int from, int depth, int walked) {
  const CorridorMap& map = *corridors_;
  const auto ci = static_cast<std::size_t>(corridor);
  const Corridor& c = map.corridor(corridor);
  const int at_end = walked + c.length - from;
  bool power_seen = false;
  const std::uint8_t enemies = ghosts_on_[ci] & enemies_;
  if ((enemies | powers_on_[ci]) != 0) {
    // an approaching ghost stops the walk (it is checked first on its node); the power
    // pills before it are passed if they are safe
    int stop = c.length;
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      if (((enemies >> g) & 1u) == 0) continue;
      const int at = ghost_at_[ci * kNumGhosts + g];
      if (at >= from && at < stop && state_->ghosts[g].last_move != map.heading(c, at)) stop = at;
    }
    for (const CorridorMap::Item& p : map.powers(c)) {  // by position
      if (p.position >= stop) break;
      if (p.position < from || !state_->power_pill_present(p.index)) continue;
      if (Safety(map.node(c, p.position), walked + p.position - from + 1) <= 0) return false;
      power_seen = true;
      power_depth_ = std::min(power_depth_, depth);
    }
    if (stop < c.length) return false;
  }
  const int safety = junction_nearest_[static_cast<std::size_t>(c.end_id)] - at_end - kEat;
  if (safety <= 0) return false;
  // the reference keeps a junction -> best safety map per depth and later takes its
  // maximum; that maximum is simply the largest safety recorded at the depth
  auto& best = depth_best_[static_cast<std::size_t>(depth)];
  best = std::max(best, safety);
  // reaching the junction means every node of the corridor was stepped on
  if (!power_seen && depth < pill_depth_ && PillAhead(corridor, from)) pill_depth_ = depth;
  return true;
}

// §2.2: the closest way to each edible ghost along safe corridors; at a junction the
// branch with the best score wins (the first one on ties). The caller has checked that the
// walk may meet an edible ghost: only they change p.
CustomFeatures::Distances CustomFeatures::ExploreFeast(int corridor, int from, int depth,
                                                       int walked, Distances p) {
  const Maze& maze = *maze_;
  const CorridorMap& map = *corridors_;
  const auto ci = static_cast<std::size_t>(corridor);
  const Corridor& c = map.corridor(corridor);
  if (const std::uint8_t ghosts = ghosts_on_[ci]; (ghosts | powers_on_[ci]) != 0) {
    // the nodes with a ghost or a power pill, in order: each time the nearest one after the
    // last (power pills are listed by position)
    for (int i = from - 1;;) {
      int next = c.length;
      for (std::size_t g = 0; g < kNumGhosts; ++g) {
        const int at = ghost_at_[ci * kNumGhosts + g];
        if (((ghosts >> g) & 1u) != 0 && at > i && at < next) next = at;
      }
      for (const CorridorMap::Item& q : map.powers(c)) {
        if (q.position > i && state_->power_pill_present(q.index)) {
          next = std::min(next, q.position);
          break;
        }
      }
      if (next == c.length) break;
      i = next;
      const int node = map.node(c, i);
      const int power = maze.power_pill_index(node);
      if (power >= 0 && state_->power_pill_present(power)) return p;
      const int walked_here = walked + i - from + 1;
      for (std::size_t g = 0; g < kNumGhosts; ++g) {
        if (((ghosts >> g) & 1u) == 0 || ghost_at_[ci * kNumGhosts + g] != i) continue;
        const GhostState& ghost = state_->ghosts[g];
        if (!ghost.edible()) {
          if (ghost.last_move != map.heading(c, i)) return p;
          continue;
        }
        if (Safety(node, walked_here) <= 0) return p;
        if (walked_here < p[g]) p[g] = walked_here;
      }
    }
  }
  if (depth + 1 >= kFeastDepth) return p;
  const int at_end = walked + c.length - from;
  Distances best = p;
  double best_score = Score(p);
  for (int k = 0; k < c.num_next; ++k) {
    const int next = c.next[static_cast<std::size_t>(k)];
    // a branch that meets no edible ghost returns p, which cannot beat best_score
    if (!CorridorMap::Meet(map.reach(next, kFeastDepth - depth - 1), edible_corridors_)) continue;
    const Distances r = ExploreFeast(next, 0, depth + 1, at_end, p);
    const double s = Score(r);
    if (s > best_score) {
      best = r;
      best_score = s;
    }
  }
  return best;
}

// §2.3: the closest approaching (non-edible) ghost of each kind, three corridors deep. The
// caller has checked that the walk may meet a non-edible ghost: only they change p.
CustomFeatures::Distances CustomFeatures::ExploreEnemies(int corridor, int from, int depth,
                                                         int walked, Distances p) const {
  const CorridorMap& map = *corridors_;
  const auto ci = static_cast<std::size_t>(corridor);
  const Corridor& c = map.corridor(corridor);
  // a ghost is on one node of the corridor, and each keeps its own minimum: order is moot
  if (const std::uint8_t enemies = ghosts_on_[ci] & enemies_; enemies != 0) {
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      if (((enemies >> g) & 1u) == 0) continue;
      const int at = ghost_at_[ci * kNumGhosts + g];
      const int walked_here = walked + at - from + 1;
      if (at >= from && state_->ghosts[g].last_move != map.heading(c, at) && walked_here < p[g])
        p[g] = walked_here;
    }
  }
  if (depth + 1 >= kEnemyDepth) return p;
  const int at_end = walked + c.length - from;
  Distances best = p;
  double best_score = Score(p);
  for (int k = 0; k < c.num_next; ++k) {
    const int next = c.next[static_cast<std::size_t>(k)];
    // a branch that meets no enemy returns p, which cannot beat best_score
    if (!CorridorMap::Meet(map.reach(next, kEnemyDepth - depth - 1), enemy_corridors_)) continue;
    const Distances r = ExploreEnemies(next, 0, depth + 1, at_end, p);
    const double s = Score(r);
    if (s > best_score) {
      best = r;
      best_score = s;
    }
  }
  return best;
}

}  // namespace ltt
