// The 7 "custom" features (the paper's high-asymptote student):
// safety of the junctions ahead at depths 0..3, how soon a pill is reached, the value of
// chasing edible ghosts (feast) and of ghosts that may be eaten after the next power pill
// (future feast).
//
// The values are those of the node-by-node procedure of the spec, bit for bit, but the
// explorations walk whole corridors (CorridorMap) and look at single nodes only where a ghost
// or a power pill is, going through precomputed lists of the corridors that follow a
// corridor (CorridorMap::branches) instead of recursing; walks that cannot meet the ghosts
// they look for are not taken; and the nearest enemy of every junction is worked out once per
// state (GhostDistanceIndex).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "ltt/domains/pacman/engine/ghost_distance_index.h"
#include "ltt/domains/pacman/features/corridor_map.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/domains/pacman/features/junction_distances.h"

namespace ltt {

class CustomFeatures final : public FeatureSet {
 public:
  static constexpr int kSize = 7;

  explicit CustomFeatures(std::shared_ptr<const Maze> maze);
  std::string_view name() const override { return "custom"; }
  std::string FeatureName(int i) const override {
    static constexpr const char* kNames[] = {"safety_d0",   "safety_d1",     "safety_d2",
                                             "safety_d3",   "pill_nearness", "feast",
                                             "future_feast"};
    return kNames[i];
  }
  int size() const override { return kSize; }
  void Extract(const GameState& state, Move move, std::span<double> out) override;
  void ExtractAll(const GameState& state, const MoveList& moves, std::span<double> out) override;

 private:
  static constexpr int kDepth = 4;       // junction exploration: depths 0..3
  static constexpr int kFeastDepth = 5;  // feast exploration: depths 0..4
  static constexpr int kEnemyDepth = 3;  // enemy exploration: depths 0..2
  static constexpr int kMaxD = 200;
  static constexpr int kEat = 2;
  using Distances = std::array<int, kNumGhosts>;  // one per ghost
  using Corridor = CorridorMap::Corridor;

  // What the explorations ask of one ghost in the current state.
  struct Ghost {
    // E_G(x) is MAXD unless d(Pac-Man, x) < limit: d(Pac-Man, G) for a ghost that threatens
    // (neither edible nor in the lair), kIdle for one that does not
    int limit = 0;
    GhostDistanceIndex::Origin origin;
  };
  static constexpr int kIdle = -1;

  // per state
  void BeginState(const GameState& state);
  void PlaceGhosts();
  void PlacePowerPills();
  void FindNearestAtJunctions();
  double FutureFeast();
  // per move
  void ExtractMove(Move move, std::span<double> out);
  void ExploreJunctions(int corridor, int from);
  bool WalkJunctionCorridor(int corridor, int from, int depth, int walked);
  double ExploreFeast(int corridor, int from);  // the best score
  bool FeastCorridor(int corridor, int from, int walked, Distances& p);
  double ExploreEnemies(int corridor, int from) const;  // the best score
  void EnemyCorridor(int corridor, int from, int walked, Distances& p) const;

  int NearestEnemy(int node);
  int Safety(int node, int walked) { return NearestEnemy(node) - walked - kEat; }
  bool PowerPillAhead(const Corridor& c, int from) const;
  bool PillAhead(int corridor, int from);
  // PillAhead(corridor, 0), inline: whole corridors are asked again by other branches, moves
  // and states, so the answer is kept while the pills stay the same
  bool PillOn(int corridor) {
    const auto i = static_cast<std::size_t>(corridor);
    if (pills_stamp_[i] != pills_epoch_) {
      pills_stamp_[i] = pills_epoch_;
      pills_on_[i] = AnyPillFrom(corridor, 0);
    }
    return pills_on_[i] != 0;
  }
  bool AnyPillFrom(int corridor, int from) const;
  // score(p) = (1/4) sum over the ghosts of ((MAXD - p_G) / 4)^2, the squares read from a
  // table of the same products (p_G is a walk length in 1..MAXD), summed in ghost order
  static double Score(const Distances& p) {
    double sum = 0.0;
    for (int d : p) sum += kClosenessSquared[static_cast<std::size_t>(d)];
    return sum / 4.0;
  }
  static const std::array<double, kMaxD + 1> kClosenessSquared;  // by p_G

  std::shared_ptr<const Maze> maze_;
  // shared per maze
  std::shared_ptr<const GhostDistanceIndex> ghost_distance_;
  std::shared_ptr<const CorridorMap> corridors_;
  std::shared_ptr<const JunctionDistances> junction_distances_;

  // the current state, and what is worked out once for it
  const GameState* state_ = nullptr;
  std::array<Ghost, kNumGhosts> ghosts_{};
  std::uint8_t enemies_ = 0;              // bit g: ghost g is not edible
  std::uint8_t edible_ = 0;               // bit g: ghost g is edible
  std::uint8_t on_maze_ = 0;              // bit g: ghost g is on a corridor (not in the lair)
  std::vector<std::uint8_t> ghosts_on_;   // per corridor: the bits of the ghosts on it
  std::vector<std::int16_t> ghost_at_;    // [corridor][ghost]: its position, where its bit is set
  std::array<int, kNumGhosts> placed_{};  // the ghost nodes whose corridors have bits set
  // the corridors with an edible / a non-edible ghost on them, as CorridorMap sets
  std::vector<std::uint64_t> edible_corridors_, enemy_corridors_;
  // min over the ghosts of E_G(x), for every junction (by id) and for other nodes on demand
  // (valid where nearest_stamp_ == stamp_)
  std::vector<std::int16_t> junction_nearest_;
  std::vector<int> nearest_;
  std::vector<std::uint32_t> nearest_stamp_;
  std::uint32_t stamp_ = 0;
  // These depend only on the pills or only on the power pills, so they are kept from state
  // to state while those stay the same (as they mostly do along a game).
  // per corridor: a power pill is left on it
  std::vector<std::uint8_t> powers_on_;
  std::uint8_t powers_placed_ = 0;
  bool powers_valid_ = false;
  // per corridor: a pill is left on it, valid where pills_stamp_ == pills_epoch_
  PillSet pills_seen_;
  std::vector<std::uint8_t> pills_on_;
  std::vector<std::uint32_t> pills_stamp_;
  std::uint32_t pills_epoch_ = 0;

  // the current move
  std::array<int, kDepth> depth_best_{};  // best junction safety per depth, -1 when none
  int power_depth_ = kDepth;
  int pill_depth_ = kDepth;
};

}  // namespace ltt
