// The 10 x 10 gridworld of the paper's "constrained exploitation" example: a robot learns a
// path to a rewarding goal while keeping away from a damaging cell, and an operator may take
// control of it a limited number of times. The paper gives no layout; this is ours
// (docs/gridworld.md):
//   cells (row, col), row 0 at the top; start (9, 0); goal (0, 9): +100, the episode ends;
//   damage (4, 5): -100, the episode ends; walls (2..6, 4); every other step -1.
//   Actions 0 up, 1 right, 2 down, 3 left; a move into a wall or the border stays put.
// This header holds the layout and the deterministic move; the slip (a random move instead
// of the chosen one) lives in the environment, which owns the episode's random numbers.
#pragma once

namespace ltt {

struct GridCell {
  int row = 0;
  int col = 0;
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

struct GridworldLayout {
  static constexpr int kRows = 10;
  static constexpr int kCols = 10;
  static constexpr int kCells = kRows * kCols;
  static constexpr int kNumActions = 4;  // 0 up, 1 right, 2 down, 3 left
  static constexpr int kMaxSteps = 100;  // then the episode is truncated
  static constexpr GridCell kStart{9, 0};
  static constexpr GridCell kGoal{0, 9};
  static constexpr GridCell kDamage{4, 5};
  static constexpr double kGoalReward = 100.0;
  static constexpr double kDamageReward = -100.0;
  static constexpr double kStepReward = -1.0;
  static constexpr double kDefaultSlip = 0.1;
};

// What a cell is, for tests, maps and pictures.
enum class CellKind { kOpen, kWall, kStart, kGoal, kDamage };

inline bool InGrid(GridCell c) {
  return c.row >= 0 && c.row < GridworldLayout::kRows && c.col >= 0 &&
         c.col < GridworldLayout::kCols;
}
inline int CellIndex(GridCell c) { return c.row * GridworldLayout::kCols + c.col; }
inline GridCell CellAt(int index) {
  return {index / GridworldLayout::kCols, index % GridworldLayout::kCols};
}

bool IsWall(GridCell c);
CellKind KindOf(GridCell c);
// The goal and the damaging cell end the episode.
inline bool IsTerminalCell(GridCell c) {
  return c == GridworldLayout::kGoal || c == GridworldLayout::kDamage;
}
// The reward for arriving in `c` (staying put after a bump counts as arriving again).
double ArrivalReward(GridCell c);

// Where a move in direction `direction` (an action id) from `from` leads, without slip.
GridCell GridMove(GridCell from, int direction);

}  // namespace ltt
