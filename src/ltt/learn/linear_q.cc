#include "ltt/learn/linear_q.h"

#include <cmath>
#include <limits>

#include "ltt/core/check.h"
#include "ltt/core/vector_clones.h"

namespace ltt {

LTT_VECTOR_CLONES
void LinearQ::AddScaled(double* __restrict w, const double* __restrict e, std::size_t n, double u) {
  for (std::size_t s = 0; s < n; ++s) w[s] += u * e[s];
}

LTT_VECTOR_CLONES
void LinearQ::AddScaledThenScale(double* __restrict w, double* __restrict e, std::size_t n,
                                 double u, double k) {
  for (std::size_t s = 0; s < n; ++s) {
    w[s] += u * e[s];
    e[s] *= k;
  }
}

LTT_VECTOR_CLONES
void LinearQ::Scale(double* __restrict e, std::size_t n, double k) {
  for (std::size_t s = 0; s < n; ++s) e[s] *= k;
}

void LinearQ::StartTracking() {
  // from now on the slots hold every non-zero trace: start them with any there already
  LTT_CHECK(n_ < std::numeric_limits<std::uint32_t>::max() / 2);
  tracked_ = true;
  // sized once to every feature and one spare (which AddTraces fills before it knows whether
  // it takes it): tracing never allocates after this
  store_.resize(2 * n_ + 1);
  slot_feature_.assign(n_ + 1, 0);
  slot_e_.assign(n_ + 1, 0.0);
  slots_ = 0;
  for (std::size_t i = 0; i < n_; ++i)
    if (e_[i] != 0.0) {
      TakeSlot(i);
      slot_e_[slots_ - 1] = e_[i];
      e_[i] = 0.0;
    }
}

void LinearQ::TakeSlot(std::size_t feature) {
  const std::size_t s = slots_++;
  at_[feature] = static_cast<std::uint32_t>(n_ + s);
  slot_feature_[s] = static_cast<std::uint32_t>(feature);
  store_[n_ + s] = store_[feature];
  slot_e_[s] = 0.0;
}

void LinearQ::SyncWeights() const {
  for (std::size_t s = 0; s < slots_; ++s) store_[slot_feature_[s]] = store_[n_ + s];
}

void LinearQ::ClearTraces() {
  if (tracked_) {
    // each weight goes back home, its trace (now zero) with it
    SyncWeights();
    for (std::size_t s = 0; s < slots_; ++s) at_[slot_feature_[s]] = slot_feature_[s];
    slots_ = 0;
  } else {
    for (double& e : e_) e = 0.0;
  }
  bias_trace_ = 0.0;
}

void LinearQ::ForgetSlots() {
  tracked_ = false;
  slots_ = 0;
  store_.resize(n_);
  at_.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) at_[i] = static_cast<std::uint32_t>(i);
  slot_feature_.clear();
  slot_e_.clear();
}

bool LinearQ::AllFinite() const {
  if (!std::isfinite(bias_)) return false;
  for (double w : weights())
    if (!std::isfinite(w)) return false;
  return true;
}

}  // namespace ltt
