// A linear action-value function shared by all actions: Q(f) = b + f0 w0 + f1 w1 + ...,
// with accumulating eligibility traces (the bias feature is 1).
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

#include <cstdint>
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
      : n_(static_cast<std::size_t>(num_features)),
        store_(n_, form.initial_weight),
        e_(n_, 0.0),
        use_bias_(form.bias) {
    ForgetSlots();
  }

  int size() const { return static_cast<int>(n_); }
  double Value(std::span<const double> f) const {
    double q = bias_;  // accumulate from the bias, in index order
    for (std::size_t i = 0; i < n_; ++i) q += f[i] * store_[i];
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
    if (tracked_)
      AddScaled(store_.data() + n_, slot_e_.data(), slots_, u);
    else
      AddScaled(store_.data(), e_.data(), n_, u);
    if (use_bias_) bias_ += u * bias_trace_;
  }
  // w += u e, then e *= k, in one pass over the traces (what Update then DecayTraces give)
  void UpdateThenDecay(double u, double k) {
    if (tracked_)
      AddScaledThenScale(store_.data() + n_, slot_e_.data(), slots_, u, k);
    else
      AddScaledThenScale(store_.data(), e_.data(), n_, u, k);
    if (use_bias_) bias_ += u * bias_trace_;
    bias_trace_ *= k;
  }
  // e *= k
  void DecayTraces(double k) {
    if (tracked_)
      Scale(slot_e_.data(), slots_, k);
    else
      Scale(e_.data(), n_, k);
    bias_trace_ *= k;
  }
  // e += f
  void AddTraces(std::span<const double> f) {
    for (std::size_t i = 0; i < n_; ++i) e_[i] += f[i];
    bias_trace_ += 1.0;
  }
  void AddTraces(std::span<const int> active) {
    if (!tracked_) StartTracking();
    for (int i : active) {
      // a feature without a slot takes the next free one. Written without a branch, because
      // whether a tile was already traced this episode is data: the next slot's fields are
      // filled whether or not it is taken (there is one spare), and only a fresh feature
      // moves the count on
      const auto k = static_cast<std::size_t>(i);
      const std::size_t next = n_ + slots_;
      store_[next] = store_[k];
      slot_feature_[slots_] = static_cast<std::uint32_t>(k);
      slot_e_[slots_] = 0.0;
      const std::size_t home = at_[k];
      const std::size_t fresh = home < n_;
      const std::size_t at = home + fresh * (next - home);
      at_[k] = static_cast<std::uint32_t>(at);
      slots_ += fresh;
      slot_e_[at - n_] += 1.0;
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
  // Every weight (a traced weight's current value is copied back from its slot first). The
  // view is valid until the next call that learns: copy it to keep it (the first sparse
  // trace of a fresh learner grows the storage).
  std::span<const double> weights() const {
    SyncWeights();
    return {store_.data(), n_};
  }
  void SetWeights(double bias, std::vector<double> weights) {
    bias_ = use_bias_ ? bias : 0.0;
    n_ = weights.size();
    store_ = std::move(weights);
    e_.assign(n_, 0.0);
    bias_trace_ = 0.0;
    ForgetSlots();
  }
  // Every weight, the bias first (the order of the reference weight dumps).
  std::vector<double> AllWeights() const {
    SyncWeights();
    std::vector<double> all{bias_};
    all.insert(all.end(), store_.begin(), store_.begin() + static_cast<std::ptrdiff_t>(n_));
    return all;
  }
  bool AllFinite() const;

 private:
  // The trace loops, compiled for the widest vector unit the machine has (each lane does
  // the same operations as the scalar loop, unfused, so results are the same on every
  // machine).
  static void AddScaled(double* __restrict w, const double* __restrict e, std::size_t n, double u);
  static void AddScaledThenScale(double* __restrict w, double* __restrict e, std::size_t n,
                                 double u, double k);
  static void Scale(double* __restrict e, std::size_t n, double k);

  // the weight of feature i, wherever it lives now: one load through its position, with no
  // branch on whether it has a slot (which features have slots is data, so a branch would be
  // mispredicted often)
  double weight(int i) const { return store_[at_[static_cast<std::size_t>(i)]]; }
  void StartTracking();
  void TakeSlot(std::size_t feature);  // for the traces already there when tracking starts
  void SyncWeights() const;
  void ForgetSlots();

  std::size_t n_ = 0;  // the number of features
  // store_[0, n_) holds every weight at home; once tracking starts, store_[n_ + s] is slot
  // s's weight. at_[i] is where feature i's current weight is: i itself, or n_ + its slot.
  // The home copies are brought up to date for readers by SyncWeights, which only copies
  // slot values back (so a const LinearQ shared between threads, never traced, is never
  // written).
  mutable std::vector<double> store_;
  std::vector<double> e_;  // the traces of the dense rows (all zero while tracking)
  double bias_ = 0.0, bias_trace_ = 0.0;
  bool use_bias_ = true;
  // sparse traces: slot s holds the weight (in store_) and trace of feature slot_feature_[s]
  bool tracked_ = false;
  std::size_t slots_ = 0;
  // 32-bit positions keep a tile coding's table of them small enough to stay in cache
  std::vector<std::uint32_t> at_;
  std::vector<std::uint32_t> slot_feature_;
  std::vector<double> slot_e_;
};

}  // namespace ltt
