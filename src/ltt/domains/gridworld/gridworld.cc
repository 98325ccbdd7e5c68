#include "ltt/domains/gridworld/gridworld.h"

#include <array>

#include "ltt/core/check.h"

namespace ltt {

bool IsWall(GridCell c) { return c.col == 4 && c.row >= 2 && c.row <= 6; }

CellKind KindOf(GridCell c) {
  using L = GridworldLayout;
  if (IsWall(c)) return CellKind::kWall;
  if (c == L::kStart) return CellKind::kStart;
  if (c == L::kGoal) return CellKind::kGoal;
  if (c == L::kDamage) return CellKind::kDamage;
  return CellKind::kOpen;
}

double ArrivalReward(GridCell c) {
  using L = GridworldLayout;
  if (c == L::kGoal) return L::kGoalReward;
  if (c == L::kDamage) return L::kDamageReward;
  return L::kStepReward;
}

GridCell GridMove(GridCell from, int direction) {
  LTT_CHECK(direction >= 0 && direction < GridworldLayout::kNumActions);
  static constexpr std::array<int, 4> kDr{-1, 0, 1, 0};
  static constexpr std::array<int, 4> kDc{0, 1, 0, -1};
  const auto d = static_cast<std::size_t>(direction);
  const GridCell to{from.row + kDr[d], from.col + kDc[d]};
  if (!InGrid(to) || IsWall(to)) return from;
  return to;
}

}  // namespace ltt
