// Sarsa(lambda) with replacing traces over sparse features, the learner of Zimmer's teacher
// (Sutton & Barto 1998, §8.4 and Figure 8.8; Singh & Sutton 1996 for replacing traces):
//
//   Q(s, a)  = sum_{i active in (s, a)} w_i * phi_i
//   delta_t  = r_{t+1} + gamma * Q(s_{t+1}, a_{t+1}) - Q(s_t, a_t)   (terminal: no Q term)
//   e_i      <- phi_i for each i active in (s_t, a_t)                (replacing)
//   w        <- w + alpha * delta_t * e
//   e        <- gamma * lambda * e
//
// With lambda near 1 (Zimmer's 0.999) the traces reach thousands of features, and updating
// each of them every step would cost more than the student's own step. So the traces are
// kept lazily: e_i = u_i * sigma with one global decay sigma, and each weight as
// w_i = base_i + u_i * (S - S_i), where S = sum_t alpha * delta_t * sigma_t is one running
// sum and S_i its value when u_i last changed. A step then touches only the active
// features; when sigma falls below kRescaleBelow every weight is folded and sigma reset to
// 1 (a cost of one pass over the weights every ~7,000 steps at gamma * lambda = 0.998^-1),
// which keeps S's terms within a few orders of magnitude of each other.
#pragma once

#include <span>
#include <vector>

#include "ltt/teach/teaching_weights.h"

namespace ltt {

struct ActiveFeature {
  int index = 0;
  double value = 1.0;  // 1 for a tile
};

class SparseSarsa final : public TeachingWeights {
 public:
  SparseSarsa(int num_weights, double alpha, double gamma, double lambda);

  int num_weights() const { return static_cast<int>(base_.size()); }
  // The weights as they stand (folds the pending trace credit in first).
  std::span<const double> weights() const override;
  void SetWeights(std::span<const double> weights) override;
  bool AllFinite() const override;

  double Value(std::span<const ActiveFeature> features) const;

  // One episode: Start with the first state-action's features, Step with each reward and
  // the next chosen state-action's features, End with the last reward.
  void Start(std::span<const ActiveFeature> first);
  // `next_value` is Q(next) under the current weights, which the caller has just computed
  // to choose the next action
  void Step(double reward, std::span<const ActiveFeature> next, double next_value);
  void End(double reward);

  static constexpr double kRescaleBelow = 1e-3;

 private:
  // inline: asked for every active feature of both teaching actions at every step
  double Weight(int i) const {
    const auto k = static_cast<std::size_t>(i);
    return base_[k] + trace_[k] * (sum_ - sum_at_[k]);
  }
  void Fold(int i) const {  // moves feature i's pending credit into base_i
    const auto k = static_cast<std::size_t>(i);
    base_[k] += trace_[k] * (sum_ - sum_at_[k]);
    sum_at_[k] = sum_;
  }
  void FoldAll() const;
  void Replace(std::span<const ActiveFeature> features);
  void Apply(double delta);

  double alpha_, gamma_, lambda_;
  // mutable: reading the weights folds the pending credit in, which changes no value
  mutable std::vector<double> base_, trace_, sum_at_;
  mutable double sum_ = 0.0;
  double sigma_ = 1.0;
  std::vector<ActiveFeature> previous_;  // the last chosen state-action's features
  bool running_ = false;
};

}  // namespace ltt
