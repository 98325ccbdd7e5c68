// Predictive Advising (Torrey & Taylor's "predict important mistakes", t): the teacher
// learns to predict the student's move from the acting features and advises important
// states (gap > t) where the prediction differs from its own move, so it needs no
// announced intention at decision time but does watch the student's actual choices
// (Torrey & Taylor 2013; not used in the paper's experiments).
//  * Each state where no advice is given becomes a query group: one row per legal move
//    (its acting feature vector), target 2 where the vector equals the student's choice's,
//    1 elsewhere. A binary sparse acting view (tiles, a table) gives its rows as the
//    indices of the features that are 1, and the model has a weight per feature of the view.
//  * At the start of every episode after the first, a linear pairwise ranking model is
//    trained on the groups gathered since the last training (a ranking SVM with
//    regularisation C, solved by deterministic Pegasos-style subgradient passes; the
//    reference called the external SVM-rank with C = 1000), and the groups are dropped.
//  * Prediction: the move with the highest rank score (first maximum).
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "ltt/teach/teacher.h"

namespace ltt {

// Query groups for ranking, stored flat: collecting one group per decision reuses the
// buffers' capacity, so after the first episodes it allocates nothing. The groups are all
// dense (each row `width` values) or all binary sparse (each row the `active_per_row`
// indices of its features that are 1, among `width` features), as the acting view is.
class RankingGroups {
 public:
  // one group: `rows` feature vectors of `width` values each (row-major) and their targets
  void Add(std::span<const double> x, std::span<const int> target, int width);
  // one group of sparse rows: `active_per_row` indices in [0, width) per row, row after row
  void AddSparse(std::span<const int> active, std::span<const int> target, int active_per_row,
                 int width);
  void Clear();  // keeps the capacity
  bool empty() const { return starts_.empty(); }
  bool sparse() const { return sparse_; }
  int size() const { return static_cast<int>(starts_.size()); }
  int width() const { return width_; }
  int rows(int group) const;
  std::span<const double> row(int group, int i) const;  // dense groups
  std::span<const int> active(int group, int i) const;  // sparse groups
  int target(int group, int i) const;

 private:
  void StartGroup(bool sparse, int width, int active_per_row);

  bool sparse_ = false;
  int width_ = 0;
  int active_per_row_ = 0;
  std::vector<double> x_;    // dense: every group's rows, one after another
  std::vector<int> active_;  // sparse: every group's rows' active indices, one after another
  std::vector<int> target_;  // one per row
  std::vector<int> starts_;  // first row of each group
};

// Linear pairwise ranking with a hinge loss: score(x) = w . x.
class PairwiseRanker {
 public:
  // Fits w on all ordered pairs (i, j) with target_i > target_j inside each group. Sparse
  // groups train exactly as their dense one-hot encoding would (the same margins, shrinks
  // and steps, in the same order), visiting only the weights that are not zero.
  void Fit(const RankingGroups& groups, double c, int passes = 20);
  double Score(std::span<const double> x) const;
  // The score of a binary sparse row: its active weights summed in the row's order, which
  // is the dense score of its encoding when the indices increase (as every view's do).
  double Score(std::span<const int> active) const;
  const std::vector<double>& weights() const { return w_; }

 private:
  void FitDense(const RankingGroups& groups, double c, int passes);
  void FitSparse(const RankingGroups& groups, double c, int passes);

  std::vector<double> w_;
  // every buffer below is kept between fits for its capacity
  std::vector<double> diffs_;  // dense: the pairs' x_i - x_j
  // sparse: each pair's x_i - x_j as its non-zero entries (index, +1 or -1) in index order
  std::vector<int> diff_index_;
  std::vector<double> diff_value_;
  std::vector<std::size_t> diff_start_;        // first entry of each pair, and one past the last
  std::vector<std::pair<int, double>> merge_;  // one pair's entries while they are sorted
  std::vector<int> live_;                      // the weights a step has made non-zero
  std::vector<char> live_mark_;
};

class PredictiveAdvising final : public Teacher {
 public:
  PredictiveAdvising(double threshold, double c) : threshold_(threshold), c_(c) {}
  std::string name() const override { return "predictive"; }
  // it records the student's actual choices to learn from them
  bool needs_intention() const override { return true; }
  void BeginStudentEpisode(int episode) override;
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;

  bool trained() const { return trained_; }
  const PairwiseRanker& ranker() const { return ranker_; }
  // bookkeeping of the reference (per episode): right/wrong predictions, TP/FN/FP
  int right() const { return right_; }
  int wrong() const { return wrong_; }

 private:
  double threshold_, c_;
  int episodes_ = 0;
  bool trained_ = false;
  PairwiseRanker ranker_;
  RankingGroups groups_;
  std::vector<double> rows_;  // the group being added, reused
  std::vector<int> active_rows_;
  std::vector<int> targets_;
  int right_ = 0, wrong_ = 0, tp_ = 0, fn_ = 0, fp_ = 0;
};

}  // namespace ltt
