// The teaching state of Zimmer, Viappiani & Weng's teacher, tile-coded as their own code
// tiles it (smile, test/FeaturesImpl.hpp): `tilings` tilings, each with its own random
// offsets, of four groups, each group crossed with the teacher's action (advise or not):
//
//   1. the student's state: on their Mountain Car a 16 x 16 tiling of (position, velocity).
//      Here the acting view's features of the state and the acting policy's action,
//      phi_Sigma(s, a*): on Mountain Car its 8 tiles of position x velocity; on a dense view
//      (Pac-Man, the gridworld) its feature values, one linear copy;
//   2. the student's intended action (one bin per action id, the same in every tiling);
//   3. the student's episode within the session: episode_bins bins over the session's
//      episodes (theirs: 30 over 100);
//   4. the advice given in this episode: advice_bins bins over the budget (theirs: 16 over 50).
//
// A bin's tiling offset is uniform in [-w, w) for bin width w, as theirs; values past the
// range fall in an end bin. Active features are written into a caller's buffer: nothing is
// allocated per decision. The episode's and the advice's bins of every tiling are read from
// tables of the same bins worked out once (for counts up to kTabled; larger ones are binned
// directly), since a division and a floor per bin cost more than the rest of a decision.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ltt/learn/observation.h"
#include "ltt/teach/sparse_sarsa.h"

namespace ltt {

struct ZimmerTilesShape {
  int state_features = 1;  // size of phi_Sigma
  bool state_sparse = true;
  int tilings = 8;
  int actions = 16;  // action ids the intended action may take
  int episode_bins = 30;
  double episodes = 100;  // the episode group's range
  int advice_bins = 16;
  double budget = 50;  // the advice group's range
  std::uint64_t seed = 1;
};

class ZimmerStateTiles {
 public:
  explicit ZimmerStateTiles(const ZimmerTilesShape& shape);

  // weights of one teacher action's block; the blocks of no-advise and advise follow each other
  int block_size() const { return block_; }
  int num_weights() const { return 2 * block_; }
  // the most features one state-action has active
  int max_active() const;

  // Writes the active features of (state, teacher action) into `out` (sized max_active());
  // returns how many. `state` is phi_Sigma(s, a*), a sparse or a dense row.
  int Active(const FeatureRow& state, int intended_action, int episode, int advice_this_episode,
             int teacher_action, std::span<ActiveFeature> out) const;

  // The episode's (advice's) feature in tiling t, relative to the teacher action's block,
  // binned directly: what the tables hold, and what Active uses past them.
  int EpisodeFeature(int episode, int t) const;
  int AdviceFeature(int advice, int t) const;
  // The tables cover counts 0..kTabled - 1 at most (episode_bins and advice_bins are
  // limited by Validate, but not the ranges they are spread over).
  static constexpr int kTabled = 4096;

 private:
  int Bin(double value, double width, int bins, double offset) const;
  // a count's row of the table (tilings entries), or null when the count is not tabled
  const int* TabledRow(const std::vector<int>& table, int tabled, int count) const {
    if (count < 0 || count >= tabled) return nullptr;
    return table.data() +
           static_cast<std::size_t>(count) * static_cast<std::size_t>(shape_.tilings);
  }

  ZimmerTilesShape shape_;
  int block_ = 0;
  int action_base_ = 0, episode_base_ = 0, advice_base_ = 0;
  std::vector<double> episode_offset_, advice_offset_;  // one per tiling
  double episode_width_ = 1.0, advice_width_ = 1.0;
  // [count][tiling]: EpisodeFeature / AdviceFeature for the counts tabled
  std::vector<int> episode_features_, advice_features_;
  int episodes_tabled_ = 0, advice_tabled_ = 0;
};

}  // namespace ltt
