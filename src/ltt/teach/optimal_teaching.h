// The exact optimum of the off-student teaching objective, for gaps drawn independently from
// an empirical distribution. It is the yardstick every learned teacher is measured against.
//
// The task: at each decision the teacher sees the acting policy's gap g (drawn i.i.d. from
// the distribution) and either advises, earning g and spending one unit of budget, or not,
// earning 0. Rewards are discounted by gamma_T per decision, and teaching ends when the
// budget is spent. With b units left, the value of acting optimally is
//
//   V(0) = 0,    V(b) = E[ max( g + gamma_T * V(b-1),  gamma_T * V(b) ) ],
//
// so the optimal teacher advises exactly when g >= c_b = gamma_T * (V(b) - V(b-1)). Writing
// c for c_b, V(b) = E[max(g, c)] + gamma_T * V(b-1), which gives c as the root of
//
//   h(c) = c - gamma_T * E[max(g, c)] + gamma_T * (1 - gamma_T) * V(b-1),
//
// increasing in c and linear between consecutive sorted gaps: solved exactly, segment by
// segment, with no iteration.
#pragma once

#include <span>
#include <vector>

namespace ltt {

struct ConstantThresholdResult {
  double threshold = 0;  // advise iff g >= threshold
  double value = 0;      // its expected discounted return
  double share = 0;      // value / the optimal return
  double finish_decisions = 0;
};

struct OptimalTeaching {
  double optimal_return = 0;    // V(B)
  double early_return = 0;      // Early Advising: sum_{k<B} gamma^k E[g]
  double early_share = 0;       // early_return / optimal_return
  double finish_decisions = 0;  // expected decisions until the budget is spent: sum_b 1/P(g>=c_b)
  std::vector<double> thresholds;  // c_b for b = B, B-1, ..., 1
  ConstantThresholdResult best_constant;
};

// gaps: the empirical distribution (each value weight 1/n; at least one, each finite and
// >= 0); budget >= 1; 0 < gamma <= 1.
OptimalTeaching SolveOptimalTeaching(std::span<const double> gaps, int budget, double gamma);

// The expected discounted return and finish of "advise iff g >= threshold" (no budget left
// unspent: needs P(g >= threshold) > 0).
ConstantThresholdResult ConstantThresholdValue(std::span<const double> gaps, int budget,
                                               double gamma, double threshold);

}  // namespace ltt
