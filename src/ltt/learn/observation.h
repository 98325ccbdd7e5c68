// What a learner sees of one decision state: its legal actions and, for each, a feature
// vector. Rows follow the environment's action order, which is the same for every feature
// view of a state, so an action index means the same move in all of them. Fixed capacity:
// filling an observation never allocates.
#pragma once

#include <algorithm>
#include <array>
#include <span>

#include "ltt/core/check.h"

namespace ltt {

inline constexpr int kMaxActions = 4;
inline constexpr int kMaxFeatures = 32;

class Observation {
 public:
  void Reset(int num_actions, int num_features) {
    LTT_DCHECK(num_actions > 0 && num_actions <= kMaxActions);
    LTT_DCHECK(num_features >= 0 && num_features <= kMaxFeatures);
    num_actions_ = num_actions;
    num_features_ = num_features;
  }
  int num_actions() const { return num_actions_; }
  int num_features() const { return num_features_; }
  // The environment's id of action i (for Pac-Man, the move's index UP=0 ... LEFT=3).
  int action(int i) const { return actions_[static_cast<std::size_t>(i)]; }
  void set_action(int i, int id) { actions_[static_cast<std::size_t>(i)] = id; }
  // Index of the action with this id, or -1.
  int IndexOf(int id) const {
    for (int i = 0; i < num_actions_; ++i)
      if (actions_[static_cast<std::size_t>(i)] == id) return i;
    return -1;
  }
  std::span<const double> features(int i) const {
    return {values_.data() + static_cast<std::size_t>(i * num_features_),
            static_cast<std::size_t>(num_features_)};
  }
  std::span<double> mutable_features(int i) {
    return {values_.data() + static_cast<std::size_t>(i * num_features_),
            static_cast<std::size_t>(num_features_)};
  }
  // All rows at once, for extractors that fill every action in one pass.
  std::span<double> mutable_rows() {
    return {values_.data(), static_cast<std::size_t>(num_actions_ * num_features_)};
  }
  // Copies only the part in use (a full copy would move 1 KB per step).
  void CopyFrom(const Observation& other) {
    num_actions_ = other.num_actions_;
    num_features_ = other.num_features_;
    std::copy_n(other.actions_.begin(), num_actions_, actions_.begin());
    std::copy_n(other.values_.begin(), num_actions_ * num_features_, values_.begin());
  }

 private:
  int num_actions_ = 0;
  int num_features_ = 0;
  std::array<int, kMaxActions> actions_{};
  std::array<double, kMaxActions * kMaxFeatures> values_{};
};

}  // namespace ltt
