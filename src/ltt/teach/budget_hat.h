// The budget left as "hat" (tent) functions over b / B: K + 1 knots at 0, 1/K, ..., 1, of
// which at most two are non-zero and they sum to 1. A value linear within each tile and
// interpolated between knots can follow the concave worth of the budget left and its
// slope, on which the decision to advise turns (docs/results/learned-teachers.md).
// Both the teaching state's f2 (teaching_state.h) and the afterstate value W
// (afterstate_value.h) read the budget this way.
#pragma once

#include <algorithm>

namespace ltt {

struct BudgetHat {
  int lower = 0;           // the knot at or below b / B (0 .. K - 1)
  double upper_share = 0;  // the share of knot lower + 1; knot lower has 1 - upper_share
};

inline BudgetHat BudgetHatAt(int budget_left, int budget, int tiles) {
  const double at = std::clamp(static_cast<double>(budget_left) / budget, 0.0, 1.0) * tiles;
  const int lower = std::min(static_cast<int>(at), tiles - 1);
  return {lower, at - lower};
}

}  // namespace ltt
