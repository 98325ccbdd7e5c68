#include "ltt/teach/predictive_advising.h"

#include <algorithm>

namespace ltt {

void PairwiseRanker::Fit(const std::vector<Group>& groups, double c, int passes) {
  if (groups.empty()) return;
  const int width = groups.front().width;
  w_.assign(static_cast<std::size_t>(width), 0.0);
  // the pair differences x_i - x_j that should score positive
  std::vector<double> diffs;
  for (const Group& g : groups)
    for (int i = 0; i < g.rows; ++i)
      for (int j = 0; j < g.rows; ++j)
        if (g.target[static_cast<std::size_t>(i)] > g.target[static_cast<std::size_t>(j)])
          for (int k = 0; k < width; ++k)
            diffs.push_back(g.x[static_cast<std::size_t>(i * width + k)] -
                            g.x[static_cast<std::size_t>(j * width + k)]);
  const std::size_t pairs = diffs.size() / static_cast<std::size_t>(std::max(width, 1));
  if (pairs == 0) return;
  // Pegasos: minimise lambda/2 |w|^2 + mean hinge, lambda = 1 / (C * pairs)
  const double lambda = 1.0 / (c * static_cast<double>(pairs));
  long t = 0;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t p = 0; p < pairs; ++p) {
      ++t;
      const double eta = 1.0 / (lambda * static_cast<double>(t));
      const double* d = &diffs[p * static_cast<std::size_t>(width)];
      double margin = 0.0;
      for (int k = 0; k < width; ++k) margin += w_[static_cast<std::size_t>(k)] * d[k];
      const double shrink = 1.0 - eta * lambda;
      for (double& w : w_) w *= shrink;
      if (margin < 1.0)
        for (int k = 0; k < width; ++k) w_[static_cast<std::size_t>(k)] += eta * d[k];
    }
  }
}

double PairwiseRanker::Score(std::span<const double> x) const {
  double s = 0.0;
  for (std::size_t k = 0; k < w_.size() && k < x.size(); ++k) s += w_[k] * x[k];
  return s;
}

void PredictiveAdvising::BeginStudentEpisode(int /*episode*/) {
  ++episodes_;
  if (episodes_ > 1 && !groups_.empty()) {
    ranker_.Fit(groups_, c_);
    trained_ = true;
    groups_.clear();
  }
  right_ = wrong_ = tp_ = fn_ = fp_ = 0;
}

bool PredictiveAdvising::ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) {
  const int advice = c.values.best;
  const int choice = c.intended.value_or(-1);
  bool advise = false;
  if (episodes_ > 1 && trained_ && c.values.gap > threshold_) {
    int predicted = 0;
    double best = ranker_.Score(c.acting.features(0));
    for (int i = 1; i < c.acting.num_actions(); ++i) {
      const double s = ranker_.Score(c.acting.features(i));
      if (s > best) {
        best = s;
        predicted = i;
      }
    }
    (predicted == choice ? right_ : wrong_)++;
    if (choice != advice && predicted != advice) ++tp_;
    if (choice != advice && predicted == advice) ++fn_;
    if (choice == advice && predicted != advice) ++fp_;
    advise = predicted != advice;
  }
  if (!advise && choice >= 0) {
    // learn what the student does: its choice's vector ranks above the others
    PairwiseRanker::Group g;
    g.rows = c.acting.num_actions();
    g.width = c.acting.num_features();
    const auto chosen = c.acting.features(choice);
    for (int i = 0; i < g.rows; ++i) {
      const auto row = c.acting.features(i);
      g.x.insert(g.x.end(), row.begin(), row.end());
      g.target.push_back(std::equal(row.begin(), row.end(), chosen.begin()) ? 2 : 1);
    }
    groups_.push_back(std::move(g));
  }
  return advise;
}

}  // namespace ltt
