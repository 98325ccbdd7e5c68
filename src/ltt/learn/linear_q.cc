#include "ltt/learn/linear_q.h"

#include <cmath>

namespace ltt {

void LinearQ::StartTracking() {
  // from now on the slots hold every non-zero trace: start them with any there already
  tracked_ = true;
  // sized once to every feature: tracing never allocates after this
  slot_feature_.assign(w_.size(), 0);
  slot_w_.assign(w_.size(), 0.0);
  slot_e_.assign(w_.size(), 0.0);
  slots_ = 0;
  for (std::size_t i = 0; i < e_.size(); ++i)
    if (e_[i] != 0.0) {
      const int s = TakeSlot(static_cast<int>(i));
      slot_e_[static_cast<std::size_t>(s)] = e_[i];
      e_[i] = 0.0;
    }
}

int LinearQ::TakeSlot(int i) {
  const auto k = static_cast<std::size_t>(i);
  const int s = static_cast<int>(slots_++);
  slot_[k] = s;
  slot_feature_[static_cast<std::size_t>(s)] = i;
  slot_w_[static_cast<std::size_t>(s)] = w_[k];
  slot_e_[static_cast<std::size_t>(s)] = 0.0;
  return s;
}

void LinearQ::SyncWeights() const {
  for (std::size_t s = 0; s < slots_; ++s)
    w_[static_cast<std::size_t>(slot_feature_[s])] = slot_w_[s];
}

void LinearQ::ClearTraces() {
  if (tracked_) {
    // each weight goes back home, its trace (now zero) with it
    SyncWeights();
    for (std::size_t s = 0; s < slots_; ++s) slot_[static_cast<std::size_t>(slot_feature_[s])] = -1;
    slots_ = 0;
  } else {
    for (double& e : e_) e = 0.0;
  }
  bias_trace_ = 0.0;
}

void LinearQ::ForgetSlots() {
  tracked_ = false;
  slots_ = 0;
  slot_.assign(w_.size(), -1);
  slot_feature_.clear();
  slot_w_.clear();
  slot_e_.clear();
}

bool LinearQ::AllFinite() const {
  if (!std::isfinite(bias_)) return false;
  SyncWeights();
  for (double w : w_)
    if (!std::isfinite(w)) return false;
  return true;
}

}  // namespace ltt
