// A linear action-value function shared by all actions: Q(f) = b + f0 w0 + f1 w1 + ...,
// with accumulating eligibility traces (the bias feature is 1). spec/learners.md §1.
// Arithmetic order is part of the contract: replays of the reference match bit for bit.
//
// Rows may also be binary sparse (FeatureRow::active): Q = b + the sum of the active
// weights. Tile-coded domains have thousands of weights of which a few hundred have a trace
// in an episode, so once a sparse row is traced each weight traced this episode gets a slot:
// its weight and trace move into two packed arrays, and decay and update run over those
// arrays alone, contiguously (exactly what the full loop computes, as the other traces are
// zero, and each weight sees the same operations in the same order). Clearing the traces
// puts the weights back.
#pragma once

#include <span>
#include <vector>

#include "ltt/learn/observation.h"

namespace ltt {

// How a domain's value function starts: the Pac-Man learners have a bias feature and zero
// weights; a tile coding has no bias and starts every weight at the same value.
struct ValueForm {
  bool bias = true;
  double initial_weight = 0.0;
};

class LinearQ {
 public:
  explicit LinearQ(int num_features = 0, ValueForm form = {})
      : w_(static_cast<std::size_t>(num_features), form.initial_weight),
        e_(static_cast<std::size_t>(num_features), 0.0),
        use_bias_(form.bias),
        slot_(static_cast<std::size_t>(num_features), -1) {}

  int size() const { return static_cast<int>(w_.size()); }
  double Value(std::span<const double> f) const {
    double q = bias_;  // accumulate from the bias, in index order
    for (std::size_t i = 0; i < w_.size(); ++i) q += f[i] * w_[i];
    return q;
  }
  double Value(std::span<const int> active) const {
    double q = bias_;
    for (int i : active) q += weight(i);
    return q;
  }
  double Value(const FeatureRow& row) const {
    return row.sparse ? Value(row.active) : Value(row.dense);
  }
  // w += u e
  void Update(double u) {
    if (tracked_) {
      double* __restrict w = slot_w_.data();
      const double* __restrict e = slot_e_.data();
      for (std::size_t s = 0; s < slots_; ++s) w[s] += u * e[s];
    } else {
      for (std::size_t i = 0; i < w_.size(); ++i) w_[i] += u * e_[i];
    }
    if (use_bias_) bias_ += u * bias_trace_;
  }
  // w += u e, then e *= k, in one pass over the traces (what Update then DecayTraces give)
  void UpdateThenDecay(double u, double k) {
    if (tracked_) {
      double* __restrict w = slot_w_.data();
      double* __restrict e = slot_e_.data();
      for (std::size_t s = 0; s < slots_; ++s) {
        w[s] += u * e[s];
        e[s] *= k;
      }
    } else {
      for (std::size_t i = 0; i < w_.size(); ++i) {
        w_[i] += u * e_[i];
        e_[i] *= k;
      }
    }
    if (use_bias_) bias_ += u * bias_trace_;
    bias_trace_ *= k;
  }
  // e *= k
  void DecayTraces(double k) {
    if (tracked_) {
      double* __restrict e = slot_e_.data();
      for (std::size_t s = 0; s < slots_; ++s) e[s] *= k;
    } else {
      for (double& e : e_) e *= k;
    }
    bias_trace_ *= k;
  }
  // e += f
  void AddTraces(std::span<const double> f) {
    for (std::size_t i = 0; i < e_.size(); ++i) e_[i] += f[i];
    bias_trace_ += 1.0;
  }
  void AddTraces(std::span<const int> active) {
    if (!tracked_) StartTracking();
    for (int i : active) {
      const auto k = static_cast<std::size_t>(i);
      int s = slot_[k];
      if (s < 0) s = TakeSlot(i);
      slot_e_[static_cast<std::size_t>(s)] += 1.0;
    }
    bias_trace_ += 1.0;
  }
  void AddTraces(const FeatureRow& row) {
    if (row.sparse)
      AddTraces(row.active);
    else
      AddTraces(row.dense);
  }
  void ClearTraces();

  bool has_bias() const { return use_bias_; }
  double bias() const { return bias_; }
  // Every weight (a traced weight's current value is copied back from its slot first).
  const std::vector<double>& weights() const {
    SyncWeights();
    return w_;
  }
  void SetWeights(double bias, std::vector<double> weights) {
    bias_ = use_bias_ ? bias : 0.0;
    w_ = std::move(weights);
    e_.assign(w_.size(), 0.0);
    bias_trace_ = 0.0;
    ForgetSlots();
  }
  // Every weight, the bias first (the order of the reference weight dumps).
  std::vector<double> AllWeights() const {
    SyncWeights();
    std::vector<double> all{bias_};
    all.insert(all.end(), w_.begin(), w_.end());
    return all;
  }
  bool AllFinite() const;

 private:
  // the weight of feature i, wherever it lives now
  double weight(int i) const {
    const auto k = static_cast<std::size_t>(i);
    const int s = slot_[k];
    // pick the array and the index, then load once: which features have slots is data, so
    // a branch here would be mispredicted often
    const double* from = s < 0 ? w_.data() : slot_w_.data();
    const std::size_t at = s < 0 ? k : static_cast<std::size_t>(s);
    return from[at];
  }
  void StartTracking();
  int TakeSlot(int i);
  void SyncWeights() const;
  void ForgetSlots();

  // w_ holds every weight not in a slot; it is brought up to date for readers by
  // SyncWeights, which only copies slot values back (so a const LinearQ shared between
  // threads, never traced, is never written)
  mutable std::vector<double> w_;
  std::vector<double> e_;  // the traces of the dense rows (all zero while tracking)
  double bias_ = 0.0, bias_trace_ = 0.0;
  bool use_bias_ = true;
  // sparse traces: slot s holds the weight and trace of feature slot_feature_[s];
  // slot_[i] is feature i's slot or -1 (sized with the weights, the slots when tracking
  // starts)
  bool tracked_ = false;
  std::size_t slots_ = 0;
  std::vector<int> slot_;
  std::vector<int> slot_feature_;
  std::vector<double> slot_w_, slot_e_;
};

}  // namespace ltt
