// What a learner sees of one decision state: its legal actions and, for each, a feature
// row. Rows follow the environment's action order, which is the same for every feature
// view of a state, so an action index means the same move in all of them.
//
// A row is either dense (a value per feature: Pac-Man's 7 or 8 features) or binary sparse
// (the indices of the features that are 1, the same count in every row: a tile coding's
// one tile per tiling, a table's one cell). Storage grows to the largest shape seen and is
// then reused, so after an environment's first observation filling one never allocates.
#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "ltt/core/check.h"

namespace ltt {

// Actions per state: the learners keep their cached Q-values in arrays of this size.
inline constexpr int kMaxActions = 4;
// The most features of a Pac-Man feature set (its environment checks them); other domains'
// dense views and all sparse views may have any number of features.
inline constexpr int kMaxFeatures = 32;

// One action's features, dense or sparse; what LinearQ evaluates and traces.
struct FeatureRow {
  std::span<const double> dense;  // all values, when !sparse
  std::span<const int> active;    // the indices whose value is 1, when sparse
  bool sparse = false;
};

class Observation {
 public:
  // A dense observation: `num_features` values per action.
  void Reset(int num_actions, int num_features) {
    CheckActions(num_actions);
    LTT_CHECK(num_features >= 0);
    num_actions_ = num_actions;
    num_features_ = num_features;
    sparse_ = false;
    // sizes multiply as size_t: no int product to overflow
    const auto needed =
        static_cast<std::size_t>(num_actions) * static_cast<std::size_t>(num_features);
    if (values_.size() < needed) values_.resize(needed);
  }
  // A binary sparse observation over `num_features` features, `active_per_row` of them 1 in
  // every row (written through mutable_active).
  void ResetSparse(int num_actions, int num_features, int active_per_row) {
    CheckActions(num_actions);
    LTT_CHECK(num_features >= 0 && active_per_row >= 0 && active_per_row <= num_features);
    num_actions_ = num_actions;
    num_features_ = num_features;
    active_per_row_ = active_per_row;
    sparse_ = true;
    const auto needed =
        static_cast<std::size_t>(num_actions) * static_cast<std::size_t>(active_per_row);
    if (active_.size() < needed) active_.resize(needed);
  }
  int num_actions() const { return num_actions_; }
  int num_features() const { return num_features_; }
  bool sparse() const { return sparse_; }
  int active_per_row() const { return active_per_row_; }
  // The environment's id of action i (for Pac-Man, the move's index UP=0 ... LEFT=3).
  int action(int i) const { return actions_[static_cast<std::size_t>(i)]; }
  void set_action(int i, int id) { actions_[static_cast<std::size_t>(i)] = id; }
  // Index of the action with this id, or -1.
  int IndexOf(int id) const {
    for (int i = 0; i < num_actions_; ++i)
      if (actions_[static_cast<std::size_t>(i)] == id) return i;
    return -1;
  }
  // Dense rows. Asking a sparse observation for them (a dense-only teacher on a tile-coded
  // domain) is an error in every build: it would read past the values.
  std::span<const double> features(int i) const {
    LTT_CHECK(!sparse_);
    return {values_.data() + static_cast<std::size_t>(i * num_features_),
            static_cast<std::size_t>(num_features_)};
  }
  std::span<double> mutable_features(int i) {
    LTT_CHECK(!sparse_);
    return {values_.data() + static_cast<std::size_t>(i * num_features_),
            static_cast<std::size_t>(num_features_)};
  }
  // All dense rows at once, for extractors that fill every action in one pass.
  std::span<double> mutable_rows() {
    LTT_CHECK(!sparse_);
    return {values_.data(), static_cast<std::size_t>(num_actions_ * num_features_)};
  }
  // Sparse rows: the indices of action i's features that are 1.
  std::span<const int> active(int i) const {
    LTT_CHECK(sparse_);
    return {active_.data() + static_cast<std::size_t>(i * active_per_row_),
            static_cast<std::size_t>(active_per_row_)};
  }
  std::span<int> mutable_active(int i) {
    LTT_CHECK(sparse_);
    return {active_.data() + static_cast<std::size_t>(i * active_per_row_),
            static_cast<std::size_t>(active_per_row_)};
  }
  FeatureRow row(int i) const {
    if (sparse_) return {{}, active(i), true};
    return {features(i), {}, false};
  }
  // Copies only the part in use.
  void CopyFrom(const Observation& other) {
    if (other.sparse_)
      ResetSparse(other.num_actions_, other.num_features_, other.active_per_row_);
    else
      Reset(other.num_actions_, other.num_features_);
    std::copy_n(other.actions_.begin(), num_actions_, actions_.begin());
    if (sparse_)
      std::copy_n(other.active_.begin(), num_actions_ * active_per_row_, active_.begin());
    else
      std::copy_n(other.values_.begin(), num_actions_ * num_features_, values_.begin());
  }

 private:
  // a domain with more actions needs kMaxActions raised: checked in every build, because an
  // overflow here would write past the learners' arrays
  static void CheckActions(int num_actions) {
    LTT_CHECK(num_actions > 0 && num_actions <= kMaxActions);
  }

  int num_actions_ = 0;
  int num_features_ = 0;
  int active_per_row_ = 0;
  bool sparse_ = false;
  std::array<int, kMaxActions> actions_{};
  std::vector<double> values_;
  std::vector<int> active_;
};

}  // namespace ltt
