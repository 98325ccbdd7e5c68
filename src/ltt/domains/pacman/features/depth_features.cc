#include "ltt/domains/pacman/features/depth_features.h"

#include <algorithm>
#include <array>

#include "ltt/core/bits.h"
#include "ltt/domains/pacman/features/per_maze.h"

namespace ltt {

static_assert(DepthFeatures::kDepth == DepthReach::kDepth);

namespace {

// count / 220 for every pill count: the same quotients, without a division (the slowest
// instruction of an extraction) per depth and move
struct PillShares {
  std::array<double, 257> value{};
  PillShares() {
    for (std::size_t k = 0; k < value.size(); ++k) value[k] = static_cast<double>(k) / 220.0;
  }
};
const PillShares kPillShares;

// The bit counts of a row's masks, by depth: most of an extraction's instructions without
// POPCNT (the build targets the baseline x86-64, which lacks it).
void CountPortable(const GameState& state, const DepthReach& reach, const DepthReach::Row& row,
                   DepthFeatures::DepthCounts& counts) {
  for (int k = 0; k < DepthFeatures::kDepth; ++k) {
    const auto i = static_cast<std::size_t>(k);
    int pills = 0;
    for (const DepthReach::PillWord& w : reach.pills(row, k))
      pills += PopCount64(state.pills.word(w.word) & w.mask);
    counts.pills[i] = pills;
    counts.powers[i] = PopCount8(state.power_pills & reach.powers(row, k));
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define LTT_HAVE_POPCNT_CLONE 1
// The same counts with the POPCNT instruction, compiled for processors that have it and
// called only on those.
__attribute__((target("popcnt"))) void CountWithInstruction(const GameState& state,
                                                            const DepthReach& reach,
                                                            const DepthReach::Row& row,
                                                            DepthFeatures::DepthCounts& counts) {
  for (int k = 0; k < DepthFeatures::kDepth; ++k) {
    const auto i = static_cast<std::size_t>(k);
    int pills = 0;
    for (const DepthReach::PillWord& w : reach.pills(row, k))
      pills += __builtin_popcountll(state.pills.word(w.word) & w.mask);
    counts.pills[i] = pills;
    counts.powers[i] =
        __builtin_popcount(static_cast<unsigned>(state.power_pills & reach.powers(row, k)));
  }
}
#endif

DepthFeatures::CountFn ChooseCount() {
#ifdef LTT_HAVE_POPCNT_CLONE
  __builtin_cpu_init();
  if (__builtin_cpu_supports("popcnt")) return CountWithInstruction;
#endif
  return CountPortable;
}

}  // namespace

DepthFeatures::DepthFeatures(std::shared_ptr<const Maze> maze)
    : maze_(std::move(maze)), reach_(PerMaze<DepthReach>(maze_)), count_(ChooseCount()) {}

void DepthFeatures::UsePortableBitCount() { count_ = CountPortable; }

bool DepthFeatures::counts_with_instruction() const { return count_ != CountPortable; }

// The walks are the maze's (DepthReach); a state only decides which objects are still there.
// Each node reached counts its objects once, at the smallest depth the walks reach it.
void DepthFeatures::Extract(const GameState& state, Move move, std::span<double> out) {
  const DepthReach& reach = *reach_;
  const DepthReach::Row& row = reach.row(state.pacman_node, move);
  int ghosts[kDepth + 1] = {}, edible[kDepth + 1] = {};  // the last slot gathers the unreached
  for (const GhostState& ghost : state.ghosts) {
    // a ghost in the lair counts as being on the ghost start node
    const int node = ghost.node == maze_->lair() ? maze_->ghost_start() : ghost.node;
    int* by_depth = ghost.edible() ? edible : ghosts;
    ++by_depth[std::min(reach.DepthOf(row, node), kDepth)];
  }
  DepthCounts counts;
  count_(state, reach, row, counts);
  for (int k = 0; k < kDepth; ++k) {
    const auto i = static_cast<std::size_t>(k);
    out[i] = kPillShares.value[static_cast<std::size_t>(counts.pills[i])];
    out[4 + i] = static_cast<double>(counts.powers[i]) / 2.0;
    out[8 + i] = static_cast<double>(ghosts[k]) / 4.0;
    out[12 + i] = static_cast<double>(edible[k]) / 4.0;
  }
}

}  // namespace ltt
