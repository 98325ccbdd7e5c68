// The afterstate value of teaching: what the rest of a session is worth once this decision's
// budget is settled. Q-Teaching's reward for advising is known when the teacher decides (the
// acting policy's Q gain), so only the value of what follows has to be learned:
//
//   Q_T(s, advise)    = r_T(s) + gamma_T * W(b - 1, x(s))
//   Q_T(s, no-advise) =          gamma_T * W(b,     x(s))
//
// where b is the budget left, x(s) the teaching features, and W(0, x) = 0: a spent budget is
// worth nothing more. The optimal teacher advises iff r_T >= gamma_T (W(b) - W(b-1)), the
// price of one unit of budget, which a value linear in b cannot express (the value of the
// budget left is concave in b; docs/results/learned-teachers.md). So W is linear in x
// within each of K budget tiles and interpolated between them:
//
//   W(b, x) = sum_{k=1..K} hat_k(b / B) * (w_k . [1, x]),
//
// hat_k the piecewise-linear "tent" at knot k / K (at most two are non-zero and they sum to
// 1; the tent at knot 0 carries no weights, which makes W(0, x) = 0).
//
// Learning is Watkins's Q(lambda) carried over to afterstates (Sutton & Barto 2018, §6.8 and
// §12.10): at each decision t with greedy value V_t = max_a Q_T(s_t, a),
//
//   delta_t = V_t - W(a_{t-1}),   e <- gamma_T * lambda * e + grad W(a_{t-1}),
//   w <- w + alpha * D * delta_t * e,
//
// D a constant diagonal step scale: 1 for each tile's own value, 1 / (1 + |x|) for its
// weights on x, so the x part of a step does not grow with the number of teaching features
// (with alpha 0.02 for every weight, Pac-Man's 10 teaching features made the values diverge;
// a constant diagonal scale leaves TD's fixed point where it was, unlike a per-state
// normalisation, which also diverged: docs/results/learned-teachers.md);
// a_{t-1} being the afterstate the previous decision led to; the trace is cut after an
// exploratory (non-greedy) choice, and a session's end (budget spent, or the horizon) is
// terminal: delta = 0 - W(a_last).
#pragma once

#include <span>
#include <vector>

#include "ltt/teach/budget_hat.h"
#include "ltt/teach/teaching_weights.h"

namespace ltt {

class AfterstateValue final : public TeachingWeights {
 public:
  // tiles K >= 1 over a budget of `budget`; `features` = |x|.
  AfterstateValue(int budget, int tiles, int features, double alpha, double gamma, double lambda);

  int num_weights() const { return tiles_ * (features_ + 1); }
  std::span<const double> weights() const override { return weights_; }
  void SetWeights(std::span<const double> weights) override;
  bool AllFinite() const override;

  // W(b, x); 0 when b <= 0.
  double Value(int budget_left, std::span<const double> x) const;

  // Learning within a session: Begin() forgets the previous afterstate and the trace;
  // Learn(v) moves the previous afterstate's value toward v (the greedy value of the state
  // that followed it), then records `next` (budget, x) as the afterstate just chosen.
  // `explored`: the choice just made was not the greedy one (the trace is cut after it).
  void Begin();
  void Learn(double target, int next_budget, std::span<const double> next_x, bool explored);
  // The session ended after the last recorded afterstate.
  void LearnTerminal();

 private:
  // the hat values at a budget (knot 0 is weightless; knot k >= 1 has block k - 1)
  BudgetHat HatAt(int budget_left) const { return BudgetHatAt(budget_left, budget_, tiles_); }
  void Update(double delta);
  void AddToTrace(int budget_left, std::span<const double> x);

  int budget_, tiles_, features_;
  double alpha_, gamma_, lambda_;
  std::vector<double> weights_, trace_;
  // the previous afterstate (budget and features), if any
  bool have_previous_ = false;
  int previous_budget_ = 0;
  std::vector<double> previous_x_;
};

}  // namespace ltt
