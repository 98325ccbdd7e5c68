#include "ltt/teach/sparse_sarsa.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/check.h"

namespace ltt {

SparseSarsa::SparseSarsa(int num_weights, double alpha, double gamma, double lambda)
    : alpha_(alpha),
      gamma_(gamma),
      lambda_(lambda),
      base_(static_cast<std::size_t>(num_weights), 0.0),
      trace_(base_.size(), 0.0),
      sum_at_(base_.size(), 0.0) {
  LTT_CHECK(num_weights >= 1);
}

void SparseSarsa::FoldAll() const {
  for (std::size_t k = 0; k < base_.size(); ++k) {
    base_[k] += trace_[k] * (sum_ - sum_at_[k]);
    sum_at_[k] = sum_;
  }
}

std::span<const double> SparseSarsa::weights() const {
  FoldAll();
  return base_;
}

void SparseSarsa::SetWeights(std::span<const double> weights) {
  LTT_CHECK(weights.size() == base_.size());
  std::copy(weights.begin(), weights.end(), base_.begin());
  std::fill(trace_.begin(), trace_.end(), 0.0);
  std::fill(sum_at_.begin(), sum_at_.end(), 0.0);
  sum_ = 0.0;
  sigma_ = 1.0;
  running_ = false;
}

bool SparseSarsa::AllFinite() const {
  FoldAll();
  return std::all_of(base_.begin(), base_.end(), [](double w) { return std::isfinite(w); });
}

double SparseSarsa::Value(std::span<const ActiveFeature> features) const {
  double q = 0.0;
  for (const ActiveFeature& f : features) q += Weight(f.index) * f.value;
  return q;
}

void SparseSarsa::Replace(std::span<const ActiveFeature> features) {
  // e_i <- phi_i, stored as u_i = phi_i / sigma
  for (const ActiveFeature& f : features) {
    Fold(f.index);
    trace_[static_cast<std::size_t>(f.index)] = f.value / sigma_;
  }
}

void SparseSarsa::Apply(double delta) {
  // w <- w + alpha delta e for every traced feature at once, then e <- gamma lambda e
  sum_ += alpha_ * delta * sigma_;
  sigma_ *= gamma_ * lambda_;
  if (sigma_ < kRescaleBelow) {
    FoldAll();
    for (double& u : trace_) u *= sigma_;
    std::fill(sum_at_.begin(), sum_at_.end(), 0.0);
    sum_ = 0.0;
    sigma_ = 1.0;
  }
}

void SparseSarsa::Start(std::span<const ActiveFeature> first) {
  // a new episode: no trace carries over
  FoldAll();
  std::fill(trace_.begin(), trace_.end(), 0.0);
  sigma_ = 1.0;
  previous_.assign(first.begin(), first.end());
  Replace(previous_);
  running_ = true;
}

void SparseSarsa::Step(double reward, std::span<const ActiveFeature> next, double next_value) {
  LTT_DCHECK(running_);
  const double delta = reward + gamma_ * next_value - Value(previous_);
  Apply(delta);
  previous_.assign(next.begin(), next.end());
  Replace(previous_);
}

void SparseSarsa::End(double reward) {
  if (!running_) return;
  Apply(reward - Value(previous_));
  FoldAll();
  std::fill(trace_.begin(), trace_.end(), 0.0);
  running_ = false;
}

}  // namespace ltt
