// Predictive Advising (Torrey & Taylor's "predict important mistakes", t): the teacher
// learns to predict the student's move from the acting features and advises important
// states (gap > t) where the prediction differs from its own move, so it needs no
// announced intention at decision time but does watch the student's actual choices
// (spec/teaching.md §2; not used in the paper's experiments).
//  * Each state where no advice is given becomes a query group: one row per legal move
//    (its acting feature vector), target 2 where the vector equals the student's choice's,
//    1 elsewhere.
//  * At the start of every episode after the first, a linear pairwise ranking model is
//    trained on the groups gathered since the last training (a ranking SVM with
//    regularisation C, solved by deterministic Pegasos-style subgradient passes; the
//    reference called the external SVM-rank with C = 1000), and the groups are dropped.
//  * Prediction: the move with the highest rank score (first maximum).
#pragma once

#include <span>
#include <vector>

#include "ltt/teach/teacher.h"

namespace ltt {

// Query groups for ranking, stored flat: collecting one group per decision reuses the
// buffers' capacity, so after the first episodes it allocates nothing.
class RankingGroups {
 public:
  // one group: `rows` feature vectors of `width` values each (row-major) and their targets
  void Add(std::span<const double> x, std::span<const int> target, int width);
  void Clear();  // keeps the capacity
  bool empty() const { return starts_.empty(); }
  int size() const { return static_cast<int>(starts_.size()); }
  int width() const { return width_; }
  int rows(int group) const;
  std::span<const double> row(int group, int i) const;
  int target(int group, int i) const;

 private:
  int width_ = 0;
  std::vector<double> x_;    // every group's rows, one after another
  std::vector<int> target_;  // one per row
  std::vector<int> starts_;  // first row of each group
};

// Linear pairwise ranking with a hinge loss: score(x) = w . x.
class PairwiseRanker {
 public:
  // Fits w on all ordered pairs (i, j) with target_i > target_j inside each group.
  void Fit(const RankingGroups& groups, double c, int passes = 20);
  double Score(std::span<const double> x) const;
  const std::vector<double>& weights() const { return w_; }

 private:
  std::vector<double> w_;
  std::vector<double> diffs_;  // the pairs' x_i - x_j, kept between fits for its capacity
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
  std::vector<int> targets_;
  int right_ = 0, wrong_ = 0, tp_ = 0, fn_ = 0, fp_ = 0;
};

}  // namespace ltt
