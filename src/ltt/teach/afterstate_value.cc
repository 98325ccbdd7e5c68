#include "ltt/teach/afterstate_value.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/check.h"

namespace ltt {

AfterstateValue::AfterstateValue(int budget, int tiles, int features, double alpha, double gamma,
                                 double lambda)
    : budget_(budget),
      tiles_(tiles),
      features_(features),
      alpha_(alpha),
      gamma_(gamma),
      lambda_(lambda),
      weights_(static_cast<std::size_t>(tiles * (features + 1)), 0.0),
      trace_(weights_.size(), 0.0),
      previous_x_(static_cast<std::size_t>(features), 0.0) {
  LTT_CHECK(budget >= 1 && tiles >= 1 && features >= 0);
}

void AfterstateValue::SetWeights(std::span<const double> weights) {
  LTT_CHECK(weights.size() == weights_.size());
  std::copy(weights.begin(), weights.end(), weights_.begin());
}

bool AfterstateValue::AllFinite() const {
  return std::all_of(weights_.begin(), weights_.end(), [](double w) { return std::isfinite(w); });
}

double AfterstateValue::Value(int budget_left, std::span<const double> x) const {
  if (budget_left <= 0) return 0.0;
  const BudgetHat h = HatAt(budget_left);
  const std::size_t block = static_cast<std::size_t>(features_) + 1;
  // the block of knot k (1..K) starts at (k - 1) * block
  auto knot_value = [&](int knot) {
    const double* w = weights_.data() + static_cast<std::size_t>(knot - 1) * block;
    double v = w[0];
    for (std::size_t i = 0; i < x.size(); ++i) v += w[i + 1] * x[i];
    return v;
  };
  double value = h.upper_share * knot_value(h.lower + 1);
  if (h.lower > 0) value += (1.0 - h.upper_share) * knot_value(h.lower);
  return value;
}

void AfterstateValue::Begin() {
  std::fill(trace_.begin(), trace_.end(), 0.0);
  have_previous_ = false;
}

void AfterstateValue::AddToTrace(int budget_left, std::span<const double> x) {
  if (budget_left <= 0) return;  // W(0, x) = 0 has no weights
  const BudgetHat h = HatAt(budget_left);
  const std::size_t block = static_cast<std::size_t>(features_) + 1;
  auto add = [&](int knot, double share) {
    double* e = trace_.data() + static_cast<std::size_t>(knot - 1) * block;
    e[0] += share;
    for (std::size_t i = 0; i < x.size(); ++i) e[i + 1] += share * x[i];
  };
  add(h.lower + 1, h.upper_share);
  if (h.lower > 0) add(h.lower, 1.0 - h.upper_share);
}

void AfterstateValue::Update(double delta) {
  const double decay = gamma_ * lambda_;
  for (double& e : trace_) e *= decay;
  AddToTrace(previous_budget_, previous_x_);
  // each tile's own value moves with alpha, its weights on x with alpha / (1 + |x|), so
  // the x part of a step stays the same size however many teaching features there are
  const double step = alpha_ * delta;
  const double feature_step = step / (1.0 + features_);
  // block by block rather than by the index's remainder: a division per weight cost more
  // than the rest of the update
  const std::size_t block = static_cast<std::size_t>(features_) + 1;
  double* const w = weights_.data();
  const double* const e = trace_.data();
  for (std::size_t begin = 0; begin < weights_.size(); begin += block) {
    w[begin] += step * e[begin];
    for (std::size_t i = begin + 1; i < begin + block; ++i) w[i] += feature_step * e[i];
  }
}

void AfterstateValue::Learn(double target, int next_budget, std::span<const double> next_x,
                            bool explored) {
  LTT_DCHECK(next_x.size() == previous_x_.size());
  if (have_previous_) Update(target - Value(previous_budget_, previous_x_));
  // Watkins: credit does not flow back through an exploratory choice
  if (explored) std::fill(trace_.begin(), trace_.end(), 0.0);
  have_previous_ = true;
  previous_budget_ = next_budget;
  std::copy(next_x.begin(), next_x.end(), previous_x_.begin());
}

void AfterstateValue::LearnTerminal() {
  if (have_previous_) Update(0.0 - Value(previous_budget_, previous_x_));
  have_previous_ = false;
}

}  // namespace ltt
