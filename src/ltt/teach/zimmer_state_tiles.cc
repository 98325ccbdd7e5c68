#include "ltt/teach/zimmer_state_tiles.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/check.h"
#include "ltt/core/rng.h"

namespace ltt {

ZimmerStateTiles::ZimmerStateTiles(const ZimmerTilesShape& shape) : shape_(shape) {
  LTT_CHECK(shape.state_features >= 1 && shape.tilings >= 1 && shape.actions >= 1 &&
            shape.episode_bins >= 1 && shape.advice_bins >= 1 && shape.episodes > 0 &&
            shape.budget > 0);
  // per tiling: the intended action's bins, then the episode's and the advice's, each with
  // an end bin on either side for values the offset pushes out of range
  action_base_ = shape.state_features;
  episode_base_ = action_base_ + shape.tilings * shape.actions;
  advice_base_ = episode_base_ + shape.tilings * (shape.episode_bins + 2);
  block_ = advice_base_ + shape.tilings * (shape.advice_bins + 2);
  Rng rng(DeriveSeed(shape.seed, 0, 71));
  const double episode_width = shape.episodes / shape.episode_bins;
  const double advice_width = shape.budget / shape.advice_bins;
  for (int t = 0; t < shape.tilings; ++t) {
    episode_offset_.push_back(episode_width * (2.0 * rng.Uniform() - 1.0));
    advice_offset_.push_back(advice_width * (2.0 * rng.Uniform() - 1.0));
  }
}

int ZimmerStateTiles::max_active() const {
  // the state's features (at most all of them), then one bin per tiling in each of the
  // three other groups
  return shape_.state_features + 3 * shape_.tilings;
}

int ZimmerStateTiles::Bin(double value, double width, int bins, double offset) const {
  // bin 0 and bins + 1 are the ends
  const double at = std::floor((value + offset) / width) + 1.0;
  return static_cast<int>(std::clamp(at, 0.0, static_cast<double>(bins + 1)));
}

int ZimmerStateTiles::Active(const FeatureRow& state, int intended_action, int episode,
                             int advice_this_episode, int teacher_action,
                             std::span<ActiveFeature> out) const {
  LTT_DCHECK(out.size() >= static_cast<std::size_t>(max_active()));
  LTT_DCHECK(intended_action >= 0 && intended_action < shape_.actions);
  const int base = teacher_action * block_;
  int n = 0;
  LTT_DCHECK(state.sparse == shape_.state_sparse);
  if (state.sparse) {
    for (const int i : state.active) out[static_cast<std::size_t>(n++)] = {base + i, 1.0};
  } else {
    for (std::size_t i = 0; i < state.dense.size(); ++i)
      out[static_cast<std::size_t>(n++)] = {base + static_cast<int>(i), state.dense[i]};
  }
  const double episode_width = shape_.episodes / shape_.episode_bins;
  const double advice_width = shape_.budget / shape_.advice_bins;
  for (int t = 0; t < shape_.tilings; ++t) {
    const auto k = static_cast<std::size_t>(t);
    out[static_cast<std::size_t>(n++)] = {
        base + action_base_ + t * shape_.actions + intended_action, 1.0};
    out[static_cast<std::size_t>(n++)] = {
        base + episode_base_ + t * (shape_.episode_bins + 2) +
            Bin(episode, episode_width, shape_.episode_bins, episode_offset_[k]),
        1.0};
    out[static_cast<std::size_t>(n++)] = {
        base + advice_base_ + t * (shape_.advice_bins + 2) +
            Bin(advice_this_episode, advice_width, shape_.advice_bins, advice_offset_[k]),
        1.0};
  }
  return n;
}

}  // namespace ltt
