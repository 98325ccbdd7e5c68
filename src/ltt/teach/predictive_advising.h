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

#include <vector>

#include "ltt/teach/teacher.h"

namespace ltt {

// Linear pairwise ranking with a hinge loss: score(x) = w . x.
class PairwiseRanker {
 public:
  struct Group {
    int rows = 0, width = 0;
    std::vector<double> x;    // rows * width
    std::vector<int> target;  // per row; higher ranks first
  };
  // Fits w on all ordered pairs (i, j) with target_i > target_j inside each group.
  void Fit(const std::vector<Group>& groups, double c, int passes = 20);
  double Score(std::span<const double> x) const;
  const std::vector<double>& weights() const { return w_; }

 private:
  std::vector<double> w_;
};

class PredictiveAdvising final : public Teacher {
 public:
  PredictiveAdvising(double threshold, double c) : threshold_(threshold), c_(c) {}
  std::string name() const override { return "predictive"; }
  // it records the student's actual choices to learn from them
  bool needs_intention() const override { return true; }
  void BeginStudentEpisode(int episode) override;
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;

  // bookkeeping of the reference (per episode): right/wrong predictions, TP/FN/FP
  int right() const { return right_; }
  int wrong() const { return wrong_; }

 private:
  double threshold_, c_;
  int episodes_ = 0;
  bool trained_ = false;
  PairwiseRanker ranker_;
  std::vector<PairwiseRanker::Group> groups_;
  int right_ = 0, wrong_ = 0, tp_ = 0, fn_ = 0, fp_ = 0;
};

}  // namespace ltt
