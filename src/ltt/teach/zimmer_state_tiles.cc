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
  episode_width_ = shape.episodes / shape.episode_bins;
  advice_width_ = shape.budget / shape.advice_bins;
  for (int t = 0; t < shape.tilings; ++t) {
    episode_offset_.push_back(episode_width_ * (2.0 * rng.Uniform() - 1.0));
    advice_offset_.push_back(advice_width_ * (2.0 * rng.Uniform() - 1.0));
  }
  // the counts a session mostly reaches: episodes up to the range (the horizon), advice up
  // to the budget, at most kTabled (capped as doubles: a range may be larger than an int)
  const auto tabled = [](double range) {
    return static_cast<int>(std::min<double>(kTabled, std::ceil(range) + 1.0));
  };
  episodes_tabled_ = tabled(shape.episodes);
  advice_tabled_ = tabled(shape.budget);
  for (int e = 0; e < episodes_tabled_; ++e)
    for (int t = 0; t < shape.tilings; ++t) episode_features_.push_back(EpisodeFeature(e, t));
  for (int a = 0; a < advice_tabled_; ++a)
    for (int t = 0; t < shape.tilings; ++t) advice_features_.push_back(AdviceFeature(a, t));
}

int ZimmerStateTiles::EpisodeFeature(int episode, int t) const {
  return episode_base_ + t * (shape_.episode_bins + 2) +
         Bin(episode, episode_width_, shape_.episode_bins,
             episode_offset_[static_cast<std::size_t>(t)]);
}

int ZimmerStateTiles::AdviceFeature(int advice, int t) const {
  return advice_base_ + t * (shape_.advice_bins + 2) +
         Bin(advice, advice_width_, shape_.advice_bins,
             advice_offset_[static_cast<std::size_t>(t)]);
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
  const int* episode_row = TabledRow(episode_features_, episodes_tabled_, episode);
  const int* advice_row = TabledRow(advice_features_, advice_tabled_, advice_this_episode);
  for (int t = 0; t < shape_.tilings; ++t) {
    const auto k = static_cast<std::size_t>(t);
    out[static_cast<std::size_t>(n++)] = {
        base + action_base_ + t * shape_.actions + intended_action, 1.0};
    out[static_cast<std::size_t>(n++)] = {
        base + (episode_row ? episode_row[k] : EpisodeFeature(episode, t)), 1.0};
    out[static_cast<std::size_t>(n++)] = {
        base + (advice_row ? advice_row[k] : AdviceFeature(advice_this_episode, t)), 1.0};
  }
  return n;
}

}  // namespace ltt
