// Spearman's rank correlation, for questions such as "does a larger advice budget give a
// better student?" over a handful of settings.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ltt/stats/alternative.h"

namespace ltt {

// Ranks 1..n in the order of the values; tied values all get the mean of the ranks they
// span ({10, 20, 20, 30} -> {1, 2.5, 2.5, 4}). Values must be finite; empty gives empty.
std::vector<double> AverageRanks(std::span<const double> values);

struct RankCorrelation {
  std::size_t n = 0;
  double r = 0.0;   // Pearson correlation of the average ranks, in [-1, 1]
  double t = 0.0;   // r * sqrt((n - 2) / (1 - r^2)); +-infinity when |r| = 1
  double df = 0.0;  // n - 2
  PValues p;        // from Student's t with n - 2 df; p.greater tests a positive correlation
  double PValue(Alternative alternative) const { return p.For(alternative); }
};

// x and y paired by index. Needs equal lengths, n >= 3 finite values (so that df >= 1) and
// neither sample all tied (its ranks would have no variance); throws ltt::Error otherwise.
// The t approximation is what scipy.stats.spearmanr uses; it is rough for very small n.
RankCorrelation Spearman(std::span<const double> x, std::span<const double> y);

}  // namespace ltt
