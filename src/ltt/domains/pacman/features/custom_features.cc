#include "ltt/domains/pacman/features/custom_features.h"

#include <algorithm>
#include <limits>

#include "ltt/domains/pacman/features/per_maze.h"

namespace ltt {

const std::array<double, CustomFeatures::kMaxD + 1> CustomFeatures::kClosenessSquared = [] {
  std::array<double, kMaxD + 1> squares{};
  for (int d = 0; d <= kMaxD; ++d) {
    const double closeness = (kMaxD - d) / 4.0;
    squares[static_cast<std::size_t>(d)] = closeness * closeness;
  }
  return squares;
}();

CustomFeatures::CustomFeatures(std::shared_ptr<const Maze> maze)
    : maze_(std::move(maze)),
      ghost_distance_(PerMaze<GhostDistanceIndex>(maze_)),
      corridors_(PerMaze<CorridorMap>(maze_)),
      junction_distances_(PerMaze<JunctionDistances>(maze_)) {
  const auto corridors = static_cast<std::size_t>(corridors_->num_corridors());
  const auto words = static_cast<std::size_t>(corridors_->words());
  const auto nodes = static_cast<std::size_t>(maze_->num_nodes());
  ghosts_on_.assign(corridors, 0);
  ghost_at_.assign(corridors * kNumGhosts, 0);
  placed_.fill(kNoNode);
  edible_corridors_.assign(words, 0);
  enemy_corridors_.assign(words, 0);
  // padded like the rows it is worked out from; the padding is never read
  junction_nearest_.assign(static_cast<std::size_t>(junction_distances_->stride()), 0);
  nearest_.assign(nodes, 0);
  nearest_stamp_.assign(nodes, 0);
  powers_on_.assign(corridors, 0);
  pills_on_.assign(corridors, 0);
  pills_stamp_.assign(corridors, 0);
}

void CustomFeatures::Extract(const GameState& state, Move move, std::span<double> out) {
  BeginState(state);
  ExtractMove(move, out);
  out[6] = FutureFeast() / 2500.0 / static_cast<double>(power_depth_ + 1);
}

void CustomFeatures::ExtractAll(const GameState& state, const MoveList& moves,
                                std::span<double> out) {
  BeginState(state);
  // future feast does not depend on the move; only its divisor does
  const double future = FutureFeast() / 2500.0;
  for (int i = 0; i < moves.size(); ++i) {
    const auto row = out.subspan(static_cast<std::size_t>(i) * kSize, kSize);
    ExtractMove(moves[i], row);
    row[6] = future / static_cast<double>(power_depth_ + 1);
  }
}

void CustomFeatures::BeginState(const GameState& state) {
  state_ = &state;
  // Pac-Man's rows of the distance tables are needed below and mostly not in cache: asked for
  // all at once here, they arrive together instead of one after another
  const char* row = reinterpret_cast<const char*>(junction_distances_->row(state.pacman_node));
  for (int b = 0; b < junction_distances_->stride() * 2; b += 64) __builtin_prefetch(row + b);
  for (const GhostState& ghost : state.ghosts)
    __builtin_prefetch(maze_->distance_address(state.pacman_node, ghost.node));
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(nearest_stamp_.begin(), nearest_stamp_.end(), 0);
    stamp_ = 1;
  }
  if (pills_epoch_ == 0 || !(state.pills == pills_seen_)) {
    pills_seen_ = state.pills;
    if (++pills_epoch_ == 0) {
      std::fill(pills_stamp_.begin(), pills_stamp_.end(), 0);
      pills_epoch_ = 1;
    }
  }
  if (!powers_valid_ || state.power_pills != powers_placed_) PlacePowerPills();
  PlaceGhosts();
  FindNearestAtJunctions();
}

// The tables are reached through locals: the byte stores below may alias anything, and the
// compiler would otherwise read every member pointer again after each of them.
void CustomFeatures::PlaceGhosts() {
  const Maze& maze = *maze_;
  const CorridorMap& map = *corridors_;
  const GameState& state = *state_;
  std::uint8_t* const ghosts_on = ghosts_on_.data();
  std::int16_t* const ghost_at = ghost_at_.data();
  std::uint64_t* const edible_set = edible_corridors_.data();
  std::uint64_t* const enemy_set = enemy_corridors_.data();
  // only the last state's ghosts set anything: clearing their corridors (and the set words
  // those fall in) clears all
  for (const int node : placed_) {
    if (node == kNoNode) continue;
    for (const CorridorMap::Place& p : map.places(node)) {
      const auto c = static_cast<std::size_t>(p.corridor);
      ghosts_on[c] = 0;
      edible_set[c / 64] = 0;
      enemy_set[c / 64] = 0;
    }
  }
  std::uint8_t enemies = 0, edible = 0, on_maze = 0;
  for (std::size_t g = 0; g < kNumGhosts; ++g) {
    const GhostState& ghost = state.ghosts[g];
    const auto bit = static_cast<std::uint8_t>(1u << g);
    Ghost& info = ghosts_[g];
    const bool threat = !ghost.edible() && ghost.node != maze.lair();
    info.limit = threat ? maze.distance(state.pacman_node, ghost.node) : kIdle;
    if (threat) info.origin = ghost_distance_->From(ghost.node, ghost.last_move);
    (ghost.edible() ? edible : enemies) |= bit;
    placed_[g] = ghost.node;
    std::uint64_t* const set = ghost.edible() ? edible_set : enemy_set;
    const std::span<const CorridorMap::Place> places = map.places(ghost.node);
    if (!places.empty()) on_maze |= bit;
    for (const CorridorMap::Place& p : places) {
      const auto c = static_cast<std::size_t>(p.corridor);
      ghosts_on[c] |= bit;
      ghost_at[c * kNumGhosts + g] = static_cast<std::int16_t>(p.position);
      set[c / 64] |= std::uint64_t{1} << (c % 64);
    }
  }
  enemies_ = enemies;
  edible_ = edible;
  on_maze_ = on_maze;
}

void CustomFeatures::PlacePowerPills() {
  const Maze& maze = *maze_;
  std::fill(powers_on_.begin(), powers_on_.end(), 0);
  for (int k = 0; k < maze.num_power_pills(); ++k) {
    if (!state_->power_pill_present(k)) continue;
    for (const CorridorMap::Place& p : corridors_->places(maze.power_pill_node(k)))
      powers_on_[static_cast<std::size_t>(p.corridor)] = 1;
  }
  powers_placed_ = state_->power_pills;
  powers_valid_ = true;
}

namespace {

// nearest[j] = min(nearest[j], from_pacman[j] < limit ? length + best[j] : far) for every j:
// with the rows known apart (restrict), the compiler vectorizes it without alias checks.
void LowerNearest(std::int16_t* __restrict nearest, const std::int16_t* __restrict from_pacman,
                  const std::int16_t* __restrict best, std::size_t count, std::int16_t limit,
                  std::int16_t length, std::int16_t far) {
  for (std::size_t j = 0; j < count; ++j) {
    const auto via = static_cast<std::int16_t>(length + best[j]);
    nearest[j] = std::min(nearest[j], from_pacman[j] < limit ? via : far);
  }
}

}  // namespace

// Every junction at once: most of them are asked for anyway, and this way the ghost
// distance is one table row per ghost (GhostDistanceIndex::DistanceToJunction, unrolled) in
// 16-bit lanes. All values are small: maze distances, ghost distances, MAXD.
void CustomFeatures::FindNearestAtJunctions() {
  const auto count = junction_nearest_.size();
  std::int16_t* nearest = junction_nearest_.data();
  const std::int16_t* from_pacman = junction_distances_->row(state_->pacman_node);
  constexpr auto kFar = static_cast<std::int16_t>(kMaxD);
  // a ghost that cannot threaten counts MAXD everywhere: the minimum starts there
  const bool idle = std::any_of(ghosts_.begin(), ghosts_.end(),
                                [](const Ghost& ghost) { return ghost.limit == kIdle; });
  std::fill(junction_nearest_.begin(), junction_nearest_.end(),
            idle ? kFar : std::numeric_limits<std::int16_t>::max());
  for (const Ghost& ghost : ghosts_) {
    const GhostDistanceIndex::Origin& o = ghost.origin;
    if (ghost.limit == kIdle) continue;
    const auto limit = static_cast<std::int16_t>(ghost.limit);
    if (o.stuck) {  // no neighbours: every ghost distance is 0
      for (std::size_t j = 0; j < count; ++j)
        nearest[j] = std::min(nearest[j], from_pacman[j] < limit ? std::int16_t{0} : kFar);
      continue;
    }
    const auto length = static_cast<std::int16_t>(o.length);
    // the junction ending the start path (or the ghost's own) is at the path's length: it
    // is set apart, so the loop stays branch-free
    const auto end = static_cast<std::size_t>(ghost_distance_->junction_id(o.junction));
    const std::int16_t nearest_end =
        std::min(nearest[end], from_pacman[end] < limit ? length : kFar);
    LowerNearest(nearest, from_pacman, o.best, count, limit, length, kFar);
    nearest[end] = nearest_end;
  }
}

void CustomFeatures::ExtractMove(Move move, std::span<double> out) {
  const CorridorMap::Start start = corridors_->start(state_->pacman_node, move);
  depth_best_.fill(-1);
  power_depth_ = kDepth;
  pill_depth_ = kDepth;
  ExploreJunctions(start.corridor, start.position);

  // safety at depth 0, and no deeper safety may exceed it
  const int safety0 = std::max(0, depth_best_[0]);
  out[0] = safety0 / 200.0;
  for (std::size_t k = 1; k < kDepth; ++k)
    out[k] = std::min(safety0, std::max(0, depth_best_[k])) / 200.0;
  out[4] = (kDepth - pill_depth_) / 4.0;
  // a walk that meets no edible ghost finds nothing: score(200, 200, 200, 200) = 0
  const bool feast =
      CorridorMap::Meet(corridors_->reach(start.corridor, kFeastDepth), edible_corridors_);
  out[5] = (feast ? ExploreFeast(start.corridor, start.position) : 0.0) / 2500.0;
}

double CustomFeatures::FutureFeast() {
  const int pacman = state_->pacman_node;
  double best = 0.0;  // a walk that meets no enemy scores 0
  for (Move q : maze_->legal(pacman)) {
    const CorridorMap::Start start = corridors_->start(pacman, q);
    if (CorridorMap::Meet(corridors_->reach(start.corridor, kEnemyDepth), enemy_corridors_))
      best = std::max(best, ExploreEnemies(start.corridor, start.position));
  }
  return best;
}

// min over the ghosts of E_G(x): how far ghost G is from x by the ghost distance; MAXD when
// it cannot threaten x (edible, in the lair, or not farther from Pac-Man than x is).
int CustomFeatures::NearestEnemy(int node) {
  const GhostDistanceIndex& index = *ghost_distance_;
  if (const int id = index.junction_id(node); id >= 0)
    return junction_nearest_[static_cast<std::size_t>(id)];
  const auto n = static_cast<std::size_t>(node);
  if (nearest_stamp_[n] == stamp_) return nearest_[n];
  const int from_pacman = maze_->distance(state_->pacman_node, node);
  auto enemy = [&](const Ghost& ghost) {
    if (from_pacman >= ghost.limit) return kMaxD;
    return index.Distance(ghost.origin, node);
  };
  int nearest = enemy(ghosts_[0]);
  for (std::size_t g = 1; g < kNumGhosts; ++g) nearest = std::min(nearest, enemy(ghosts_[g]));
  nearest_stamp_[n] = stamp_;
  nearest_[n] = nearest;
  return nearest;
}

bool CustomFeatures::PowerPillAhead(const Corridor& c, int from) const {
  for (const CorridorMap::Item& p : corridors_->powers(c))
    if (p.position >= from && state_->power_pill_present(p.index)) return true;
  return false;
}

bool CustomFeatures::PillAhead(int corridor, int from) {
  return from > 0 ? AnyPillFrom(corridor, from) : PillOn(corridor);
}

bool CustomFeatures::AnyPillFrom(int corridor, int from) const {
  for (const CorridorMap::Item& p : corridors_->pills(corridors_->corridor(corridor)))
    if (p.position >= from && state_->pills.test(p.index)) return true;
  return false;
}

}  // namespace ltt
