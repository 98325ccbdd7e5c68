// The three explorations of the custom features (junction, feast, enemy), corridor by
// corridor. On a corridor only the nodes with a ghost or a power pill can stop a walk or
// change its result, so those are the only nodes looked at, in the reference code's order of
// checks.
#include <algorithm>

#include "ltt/domains/pacman/features/custom_features.h"

namespace ltt {

// §2.1, from position `from` of `corridor`: the best safety of each junction reached per
// depth, the depth of the first corridor with a pill and no power pill, and the depth of the
// first power pill passed. The walk goes depth first, in move order, through the corridors'
// precomputed branch lists (CorridorMap::branches) rather than by recursion: the same
// corridors in the same order.
void CustomFeatures::ExploreJunctions(int corridor, int from) {
  if (!WalkJunctionCorridor(corridor, from, 0, 0)) return;
  const int walked = corridors_->corridor(corridor).length - from;
  static_assert(CorridorMap::kBranchLevels >= kDepth - 1);
  const std::span<const CorridorMap::Branch> branches = corridors_->branches(corridor);
  // through locals: the byte stores of PillOn may alias anything, and the compiler would
  // otherwise read these members again on every branch
  const std::uint8_t* const ghosts_on = ghosts_on_.data();
  const std::uint8_t* const powers_on = powers_on_.data();
  const std::int16_t* const nearest = junction_nearest_.data();
  const std::uint8_t enemies = enemies_;
  for (std::size_t i = 0; i < branches.size();) {
    const CorridorMap::Branch& b = branches[i];
    const auto ci = static_cast<std::size_t>(b.corridor);
    bool on;
    if (((ghosts_on[ci] & enemies) | powers_on[ci]) != 0) {
      on = WalkJunctionCorridor(b.corridor, 0, b.depth, walked + b.before);
    } else {
      // nothing on the corridor stops the walk: WalkJunctionCorridor's last part, inline
      const int safety = nearest[static_cast<std::size_t>(b.end_id)] - walked - b.after - kEat;
      on = safety > 0;
      if (on) {
        auto& best = depth_best_[static_cast<std::size_t>(b.depth)];
        best = std::max(best, safety);
        if (b.depth < pill_depth_ && PillOn(b.corridor)) pill_depth_ = b.depth;
      }
    }
    i = on && b.depth + 1 < kDepth ? i + 1 : static_cast<std::size_t>(b.skip);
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
// branch with the best score wins (the first one on ties). Only the winner's score is used,
// and it is the best score of any corridor the walk reaches (each returns its distances so
// far, and its parent keeps the best of its own and its branches'), so the walk goes through
// the branch lists keeping the distances per depth and the best score. A branch that cannot
// meet an edible ghost would return its parent's distances, which cannot beat them: it is
// skipped. The caller has checked that the walk may meet an edible ghost.
double CustomFeatures::ExploreFeast(int corridor, int from) {
  std::array<Distances, kFeastDepth> p;
  p[0] = {kMaxD, kMaxD, kMaxD, kMaxD};
  const bool on = FeastCorridor(corridor, from, 0, p[0]);
  double best = Score(p[0]);
  if (!on) return best;
  const CorridorMap& map = *corridors_;
  const int walked = map.corridor(corridor).length - from;
  static_assert(CorridorMap::kBranchLevels >= kFeastDepth - 1);
  const std::span<const CorridorMap::Branch> branches = map.branches(corridor);
  for (std::size_t i = 0; i < branches.size();) {
    const CorridorMap::Branch& b = branches[i];
    if (!CorridorMap::Meet(map.reach(b.corridor, kFeastDepth - b.depth), edible_corridors_)) {
      i = static_cast<std::size_t>(b.skip);
      continue;
    }
    const auto d = static_cast<std::size_t>(b.depth);
    p[d] = p[d - 1];
    const bool goes_on = FeastCorridor(b.corridor, 0, walked + b.before, p[d]);
    best = std::max(best, Score(p[d]));
    i = goes_on && b.depth + 1 < kFeastDepth ? i + 1 : static_cast<std::size_t>(b.skip);
  }
  return best;
}

// One corridor of the feast walk, from position `from` with `walked` steps done before it:
// lowers p where it passes an edible ghost; false when the walk ends on it.
bool CustomFeatures::FeastCorridor(int corridor, int from, int walked, Distances& p) {
  const Maze& maze = *maze_;
  const CorridorMap& map = *corridors_;
  const auto ci = static_cast<std::size_t>(corridor);
  const Corridor& c = map.corridor(corridor);
  const std::uint8_t ghosts = ghosts_on_[ci];
  if ((ghosts | powers_on_[ci]) == 0) return true;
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
    if (next == c.length) return true;
    i = next;
    const int node = map.node(c, i);
    const int power = maze.power_pill_index(node);
    if (power >= 0 && state_->power_pill_present(power)) return false;
    const int walked_here = walked + i - from + 1;
    for (std::size_t g = 0; g < kNumGhosts; ++g) {
      if (((ghosts >> g) & 1u) == 0 || ghost_at_[ci * kNumGhosts + g] != i) continue;
      const GhostState& ghost = state_->ghosts[g];
      if (!ghost.edible()) {
        if (ghost.last_move != map.heading(c, i)) return false;
        continue;
      }
      if (Safety(node, walked_here) <= 0) return false;
      if (walked_here < p[g]) p[g] = walked_here;
    }
  }
}

// §2.3: the closest approaching (non-edible) ghost of each kind, three corridors deep, the
// best score over the branches taken, as for the feast walk. The caller has checked that the
// walk may meet a non-edible ghost.
double CustomFeatures::ExploreEnemies(int corridor, int from) const {
  std::array<Distances, kEnemyDepth> p;
  p[0] = {kMaxD, kMaxD, kMaxD, kMaxD};
  EnemyCorridor(corridor, from, 0, p[0]);
  double best = Score(p[0]);
  const CorridorMap& map = *corridors_;
  const int walked = map.corridor(corridor).length - from;
  static_assert(CorridorMap::kBranchLevels >= kEnemyDepth - 1);
  const std::span<const CorridorMap::Branch> branches = map.branches(corridor);
  for (std::size_t i = 0; i < branches.size();) {
    const CorridorMap::Branch& b = branches[i];
    if (!CorridorMap::Meet(map.reach(b.corridor, kEnemyDepth - b.depth), enemy_corridors_)) {
      i = static_cast<std::size_t>(b.skip);
      continue;
    }
    const auto d = static_cast<std::size_t>(b.depth);
    p[d] = p[d - 1];
    EnemyCorridor(b.corridor, 0, walked + b.before, p[d]);
    best = std::max(best, Score(p[d]));
    i = b.depth + 1 < kEnemyDepth ? i + 1 : static_cast<std::size_t>(b.skip);
  }
  return best;
}

// One corridor of the enemy walk: lowers p where an approaching ghost is ahead. A ghost is on
// one node of the corridor, and each keeps its own minimum: order is moot.
void CustomFeatures::EnemyCorridor(int corridor, int from, int walked, Distances& p) const {
  const CorridorMap& map = *corridors_;
  const auto ci = static_cast<std::size_t>(corridor);
  const std::uint8_t enemies = ghosts_on_[ci] & enemies_;
  if (enemies == 0) return;
  const Corridor& c = map.corridor(corridor);
  for (std::size_t g = 0; g < kNumGhosts; ++g) {
    if (((enemies >> g) & 1u) == 0) continue;
    const int at = ghost_at_[ci * kNumGhosts + g];
    const int walked_here = walked + at - from + 1;
    if (at >= from && state_->ghosts[g].last_move != map.heading(c, at) && walked_here < p[g])
      p[g] = walked_here;
  }
}

}  // namespace ltt
