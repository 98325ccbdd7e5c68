#include "ltt/teach/predictive_advising.h"

#include <algorithm>

#include "ltt/core/check.h"

namespace ltt {
namespace {

// The index of row i of a group among all rows (every row of a group is stored in order).
int RowOf(const std::vector<int>& starts, int group, int i) {
  return starts[static_cast<std::size_t>(group)] + i;
}

}  // namespace

void RankingGroups::StartGroup(bool sparse, int width, int active_per_row) {
  LTT_CHECK_GT(width, 0);
  if (empty()) {
    sparse_ = sparse;
    width_ = width;
    active_per_row_ = active_per_row;
  }
  // a ranker's weights have one meaning per feature: every group comes from the same view
  LTT_CHECK_EQ(sparse, sparse_);
  LTT_CHECK_EQ(width, width_);
  LTT_CHECK_EQ(active_per_row, active_per_row_);
  starts_.push_back(static_cast<int>(target_.size()));
}

void RankingGroups::Add(std::span<const double> x, std::span<const int> target, int width) {
  LTT_CHECK_GT(width, 0);
  LTT_CHECK_EQ(x.size(), target.size() * static_cast<std::size_t>(width));
  StartGroup(false, width, 0);
  x_.insert(x_.end(), x.begin(), x.end());
  target_.insert(target_.end(), target.begin(), target.end());
}

void RankingGroups::AddSparse(std::span<const int> active, std::span<const int> target,
                              int active_per_row, int width) {
  LTT_CHECK_GE(active_per_row, 0);
  LTT_CHECK_EQ(active.size(), target.size() * static_cast<std::size_t>(active_per_row));
  for (int k : active) LTT_CHECK(k >= 0 && k < width);
  StartGroup(true, width, active_per_row);
  active_.insert(active_.end(), active.begin(), active.end());
  target_.insert(target_.end(), target.begin(), target.end());
}

void RankingGroups::Clear() {
  x_.clear();
  active_.clear();
  target_.clear();
  starts_.clear();
}

int RankingGroups::rows(int group) const {
  const auto g = static_cast<std::size_t>(group);
  const int end = g + 1 < starts_.size() ? starts_[g + 1] : static_cast<int>(target_.size());
  return end - starts_[g];
}

std::span<const double> RankingGroups::row(int group, int i) const {
  LTT_CHECK(!sparse_);
  const auto first = static_cast<std::size_t>(RowOf(starts_, group, i));
  return std::span<const double>(x_).subspan(first * static_cast<std::size_t>(width_),
                                             static_cast<std::size_t>(width_));
}

std::span<const int> RankingGroups::active(int group, int i) const {
  LTT_CHECK(sparse_);
  const auto first = static_cast<std::size_t>(RowOf(starts_, group, i));
  return std::span<const int>(active_).subspan(first * static_cast<std::size_t>(active_per_row_),
                                               static_cast<std::size_t>(active_per_row_));
}

int RankingGroups::target(int group, int i) const {
  return target_[static_cast<std::size_t>(RowOf(starts_, group, i))];
}

void PairwiseRanker::Fit(const RankingGroups& groups, double c, int passes) {
  if (groups.empty()) return;
  if (groups.sparse())
    FitSparse(groups, c, passes);
  else
    FitDense(groups, c, passes);
}

void PairwiseRanker::FitDense(const RankingGroups& groups, double c, int passes) {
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

// The dense algorithm on the one-hot encoding, term for term. A pair's difference is -1, 0
// or +1 per feature; the terms it leaves out are zeros, which change no margin and no step,
// and a weight no step has reached is zero, which no shrink changes. Margins are summed in
// index order, as the dense loop sums them, so every weight ends with the same value.
void PairwiseRanker::FitSparse(const RankingGroups& groups, double c, int passes) {
  const int width = groups.width();
  w_.assign(static_cast<std::size_t>(width), 0.0);
  // the pair differences x_i - x_j that should score positive, as (index, +-1) in index order
  diff_index_.clear();
  diff_value_.clear();
  diff_start_.clear();
  for (int g = 0; g < groups.size(); ++g)
    for (int i = 0; i < groups.rows(g); ++i)
      for (int j = 0; j < groups.rows(g); ++j)
        if (groups.target(g, i) > groups.target(g, j)) {
          merge_.clear();
          for (int k : groups.active(g, i)) merge_.emplace_back(k, 1.0);
          for (int k : groups.active(g, j)) merge_.emplace_back(k, -1.0);
          std::sort(merge_.begin(), merge_.end());
          diff_start_.push_back(diff_index_.size());
          for (std::size_t m = 0; m < merge_.size();) {
            // a feature of both rows (or listed twice) differs by its membership only
            const int k = merge_[m].first;
            bool in_i = false, in_j = false;
            for (; m < merge_.size() && merge_[m].first == k; ++m)
              (merge_[m].second > 0 ? in_i : in_j) = true;
            if (in_i != in_j) {
              diff_index_.push_back(k);
              diff_value_.push_back(in_i ? 1.0 : -1.0);
            }
          }
        }
  const std::size_t pairs = diff_start_.size();
  if (pairs == 0) return;
  diff_start_.push_back(diff_index_.size());
  live_.clear();
  live_mark_.assign(static_cast<std::size_t>(width), 0);
  // Pegasos: minimise lambda/2 |w|^2 + mean hinge, lambda = 1 / (C * pairs)
  const double lambda = 1.0 / (c * static_cast<double>(pairs));
  long t = 0;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t p = 0; p < pairs; ++p) {
      ++t;
      const double eta = 1.0 / (lambda * static_cast<double>(t));
      const std::size_t first = diff_start_[p], last = diff_start_[p + 1];
      double margin = 0.0;
      for (std::size_t e = first; e < last; ++e)
        margin += w_[static_cast<std::size_t>(diff_index_[e])] * diff_value_[e];
      const double shrink = 1.0 - eta * lambda;
      for (int k : live_) w_[static_cast<std::size_t>(k)] *= shrink;
      if (margin < 1.0)
        for (std::size_t e = first; e < last; ++e) {
          const auto k = static_cast<std::size_t>(diff_index_[e]);
          w_[k] += eta * diff_value_[e];
          if (!live_mark_[k]) {
            live_mark_[k] = 1;
            live_.push_back(diff_index_[e]);
          }
        }
    }
  }
}

double PairwiseRanker::Score(std::span<const double> x) const {
  double s = 0.0;
  for (std::size_t k = 0; k < w_.size() && k < x.size(); ++k) s += w_[k] * x[k];
  return s;
}

double PairwiseRanker::Score(std::span<const int> active) const {
  double s = 0.0;
  for (int k : active)
    if (static_cast<std::size_t>(k) < w_.size()) s += w_[static_cast<std::size_t>(k)];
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
    auto score = [&](int i) {
      return c.acting.sparse() ? ranker_.Score(c.acting.active(i))
                               : ranker_.Score(c.acting.features(i));
    };
    int predicted = 0;
    double best = score(0);
    for (int i = 1; i < c.acting.num_actions(); ++i) {
      const double s = score(i);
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
    targets_.clear();
    if (c.acting.sparse()) {
      active_rows_.clear();
      const auto chosen = c.acting.active(choice);
      for (int i = 0; i < c.acting.num_actions(); ++i) {
        const auto row = c.acting.active(i);
        active_rows_.insert(active_rows_.end(), row.begin(), row.end());
        targets_.push_back(std::equal(row.begin(), row.end(), chosen.begin()) ? 2 : 1);
      }
      groups_.AddSparse(active_rows_, targets_, c.acting.active_per_row(), c.acting.num_features());
      return advise;
    }
    rows_.clear();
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
  e.make = [](const ParamValues& p, const TeacherFile*) {
    return std::make_unique<PredictiveAdvising>(p.Number("t"), p.Number("c"));
  };
  return e;
}

}  // namespace ltt
