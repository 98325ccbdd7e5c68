// A linear action-value function shared by all actions: Q(f) = b + f0 w0 + f1 w1 + ...,
// with accumulating eligibility traces (the bias feature is 1). spec/learners.md §1.
// Arithmetic order is part of the contract: replays of the reference match bit for bit.
#pragma once

#include <span>
#include <vector>

namespace ltt {

class LinearQ {
 public:
  explicit LinearQ(int num_features = 0)
      : w_(static_cast<std::size_t>(num_features), 0.0),
        e_(static_cast<std::size_t>(num_features), 0.0) {}

  int size() const { return static_cast<int>(w_.size()); }
  double Value(std::span<const double> f) const {
    double q = bias_;  // accumulate from the bias, in index order
    for (std::size_t i = 0; i < w_.size(); ++i) q += f[i] * w_[i];
    return q;
  }
  // w += u e
  void Update(double u) {
    for (std::size_t i = 0; i < w_.size(); ++i) w_[i] += u * e_[i];
    bias_ += u * bias_trace_;
  }
  // e *= k
  void DecayTraces(double k) {
    for (double& e : e_) e *= k;
    bias_trace_ *= k;
  }
  // e += f
  void AddTraces(std::span<const double> f) {
    for (std::size_t i = 0; i < e_.size(); ++i) e_[i] += f[i];
    bias_trace_ += 1.0;
  }
  void ClearTraces() {
    for (double& e : e_) e = 0.0;
    bias_trace_ = 0.0;
  }

  double bias() const { return bias_; }
  const std::vector<double>& weights() const { return w_; }
  void SetWeights(double bias, std::vector<double> weights) {
    bias_ = bias;
    w_ = std::move(weights);
    e_.assign(w_.size(), 0.0);
    bias_trace_ = 0.0;
  }
  // Every weight, the bias first (the order of the reference weight dumps).
  std::vector<double> AllWeights() const {
    std::vector<double> all{bias_};
    all.insert(all.end(), w_.begin(), w_.end());
    return all;
  }
  bool AllFinite() const;

 private:
  std::vector<double> w_, e_;
  double bias_ = 0.0, bias_trace_ = 0.0;
};

}  // namespace ltt
