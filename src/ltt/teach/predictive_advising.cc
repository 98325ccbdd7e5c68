#include "ltt/teach/predictive_advising.h"

#include <algorithm>

#include "ltt/core/check.h"

namespace ltt {

void RankingGroups::Add(std::span<const double> x, std::span<const int> target, int width) {
  LTT_CHECK_GT(width, 0);
  LTT_CHECK_EQ(x.size(), target.size() * static_cast<std::size_t>(width));
  if (empty()) width_ = width;
  LTT_CHECK_EQ(width, width_);
  starts_.push_back(static_cast<int>(target_.size()));
  x_.insert(x_.end(), x.begin(), x.end());
  target_.insert(target_.end(), target.begin(), target.end());
}

void RankingGroups::Clear() {
  x_.clear();
  target_.clear();
  starts_.clear();
}

int RankingGroups::rows(int group) const {
  const auto g = static_cast<std::size_t>(group);
  const int end = g + 1 < starts_.size() ? starts_[g + 1] : static_cast<int>(target_.size());
  return end - starts_[g];
}

std::span<const double> RankingGroups::row(int group, int i) const {
  const auto first = static_cast<std::size_t>(starts_[static_cast<std::size_t>(group)] + i);
  return std::span<const double>(x_).subspan(first * static_cast<std::size_t>(width_),
                                             static_cast<std::size_t>(width_));
}

int RankingGroups::target(int group, int i) const {
  return target_[static_cast<std::size_t>(starts_[static_cast<std::size_t>(group)] + i)];
}

void PairwiseRanker::Fit(const RankingGroups& groups, double c, int passes) {
  if (groups.empty()) return;
  const int width = groups.width();
  w_.assign(static_cast<std::size_t>(width), 0.0);
  // the pair differences x_i - x_j that should score positive
  diffs_.clear();
  for (int g = 0; g < groups.size(); ++g)
    for (int i = 0; i < groups.rows(g); ++i)
      for (int j = 0; j < groups.rows(g); ++j)
        if (groups.target(g, i) > groups.target(g, j)) {
          const auto xi = groups.row(g, i), xj = groups.row(g, j);
          for (int k = 0; k < width; ++k)
            diffs_.push_back(xi[static_cast<std::size_t>(k)] - xj[static_cast<std::size_t>(k)]);
        }
  const std::size_t pairs = diffs_.size() / static_cast<std::size_t>(width);
  if (pairs == 0) return;
  // Pegasos: minimise lambda/2 |w|^2 + mean hinge, lambda = 1 / (C * pairs)
  const double lambda = 1.0 / (c * static_cast<double>(pairs));
  long t = 0;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t p = 0; p < pairs; ++p) {
      ++t;
      const double eta = 1.0 / (lambda * static_cast<double>(t));
      const double* d = &diffs_[p * static_cast<std::size_t>(width)];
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
    groups_.Clear();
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
  if (!advise && choice >= 0 && c.acting.num_features() > 0) {
    // learn what the student does: its choice's vector ranks above the others
    rows_.clear();
    targets_.clear();
    const auto chosen = c.acting.features(choice);
    for (int i = 0; i < c.acting.num_actions(); ++i) {
      const auto row = c.acting.features(i);
      rows_.insert(rows_.end(), row.begin(), row.end());
      targets_.push_back(std::equal(row.begin(), row.end(), chosen.begin()) ? 2 : 1);
    }
    groups_.Add(rows_, targets_, c.acting.num_features());
  }
  return advise;
}

}  // namespace ltt

#include "ltt/teach/teacher_entry.h"

namespace ltt {

TeacherEntry PredictiveAdvisingEntry() {
  TeacherEntry e;
  e.name = "predictive";
  e.summary = "Predictive Advising: advise important states where a predicted move is wrong";
  e.params = {ParamSpec::Number("t", 200, 0, 1e12, "the importance threshold on the gap"),
              ParamSpec::Number("c", 1000, 1e-9, 1e12, "the ranking model's regularisation C")};
  e.needs_intention = true;
  e.dense_acting = true;
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<PredictiveAdvising>(p.Number("t"), p.Number("c"));
  };
  return e;
}

}  // namespace ltt
