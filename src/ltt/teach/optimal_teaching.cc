#include "ltt/teach/optimal_teaching.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// The gaps sorted ascending, with suffix sums: suffix[k] = sum of sorted[k..n-1].
struct SortedGaps {
  std::vector<double> sorted;
  std::vector<double> suffix;

  explicit SortedGaps(std::span<const double> gaps) : sorted(gaps.begin(), gaps.end()) {
    std::sort(sorted.begin(), sorted.end());
    suffix.assign(sorted.size() + 1, 0.0);
    for (std::size_t k = sorted.size(); k-- > 0;) suffix[k] = suffix[k + 1] + sorted[k];
  }
  double n() const { return static_cast<double>(sorted.size()); }
  // P(g >= c)
  double ShareAtLeast(double c) const {
    const auto first = std::lower_bound(sorted.begin(), sorted.end(), c);
    return static_cast<double>(sorted.end() - first) / n();
  }
};

void CheckInputs(std::span<const double> gaps, int budget, double gamma) {
  if (gaps.empty()) throw Error("optimal teaching: no gaps (expected at least one)");
  for (const double g : gaps)
    if (!std::isfinite(g) || g < 0)
      throw Error("optimal teaching: gap " + std::to_string(g) + ": expected a finite gap >= 0");
  if (budget < 1)
    throw Error("optimal teaching: budget " + std::to_string(budget) + ": expected >= 1");
  if (!(gamma > 0 && gamma <= 1))
    throw Error("optimal teaching: teacher gamma " + std::to_string(gamma) +
                ": expected 0 < gamma <= 1");
}

// The root c of h(c) = c - gamma E[max(g, c)] + gamma (1 - gamma) V(b-1). On the segment
// where exactly k sorted gaps lie below c, E[max(g, c)] = (k c + suffix[k]) / n, so h is
// linear there; h increases, so the first segment whose root lies inside it holds the root.
double Threshold(const SortedGaps& s, double gamma, double v_prev) {
  const double n = s.n();
  const double offset = gamma * (1.0 - gamma) * v_prev;
  const std::size_t count = s.sorted.size();
  for (std::size_t k = 0; k <= count; ++k) {
    const double slope = 1.0 - gamma * static_cast<double>(k) / n;
    const double c = (gamma * s.suffix[k] / n - offset) / slope;
    const double low = k == 0 ? -INFINITY : s.sorted[k - 1];
    const double high = k == count ? INFINITY : s.sorted[k];
    if (c <= high && c >= low) return c;
  }
  // rounding left every segment's root a hair outside it: the boundary nearest the root
  return s.sorted.back();
}

// "Advise iff g >= threshold": with p = P(g >= threshold) and m = E[g | g >= threshold],
// W(b) = p (m + gamma W(b-1)) + (1 - p) gamma W(b), so W(b) = a + rho W(b-1).
ConstantThresholdResult ConstantValue(const SortedGaps& s, int budget, double gamma,
                                      double threshold) {
  const auto first = std::lower_bound(s.sorted.begin(), s.sorted.end(), threshold);
  const std::size_t k = static_cast<std::size_t>(first - s.sorted.begin());
  const double p = static_cast<double>(s.sorted.size() - k) / s.n();
  if (p <= 0)
    throw Error("optimal teaching: threshold " + std::to_string(threshold) +
                " lies above every gap, so the budget would never be spent");
  const double mean_advised = s.suffix[k] / static_cast<double>(s.sorted.size() - k);
  const double denominator = 1.0 - gamma * (1.0 - p);
  const double a = p * mean_advised / denominator;
  const double rho = p * gamma / denominator;
  double w = 0.0;
  for (int b = 1; b <= budget; ++b) w = a + rho * w;
  ConstantThresholdResult r;
  r.threshold = threshold;
  r.value = w;
  r.finish_decisions = static_cast<double>(budget) / p;
  return r;
}

}  // namespace

ConstantThresholdResult ConstantThresholdValue(std::span<const double> gaps, int budget,
                                               double gamma, double threshold) {
  CheckInputs(gaps, budget, gamma);
  return ConstantValue(SortedGaps(gaps), budget, gamma, threshold);
}

OptimalTeaching SolveOptimalTeaching(std::span<const double> gaps, int budget, double gamma) {
  CheckInputs(gaps, budget, gamma);
  const SortedGaps s(gaps);
  OptimalTeaching out;
  std::vector<double> ascending;  // c_1 .. c_B
  ascending.reserve(static_cast<std::size_t>(budget));
  double v = 0.0;  // V(b - 1)
  for (int b = 1; b <= budget; ++b) {
    const double c = Threshold(s, gamma, v);
    // V(b) = E[max(g, c)] + gamma V(b-1)
    const auto first = std::lower_bound(s.sorted.begin(), s.sorted.end(), c);
    const std::size_t k = static_cast<std::size_t>(first - s.sorted.begin());
    v = (static_cast<double>(k) * c + s.suffix[k]) / s.n() + gamma * v;
    ascending.push_back(c);
    out.finish_decisions += 1.0 / s.ShareAtLeast(c);
  }
  out.optimal_return = v;
  out.thresholds.assign(ascending.rbegin(), ascending.rend());
  const double mean = s.suffix[0] / s.n();
  double discount = 1.0;
  for (int k = 0; k < budget; ++k, discount *= gamma) out.early_return += discount * mean;
  out.early_share = out.optimal_return > 0 ? out.early_return / out.optimal_return : 1.0;
  // the best constant threshold lies at one of the distinct gap values
  for (std::size_t i = 0; i < s.sorted.size(); ++i) {
    if (i > 0 && s.sorted[i] == s.sorted[i - 1]) continue;
    const ConstantThresholdResult r = ConstantValue(s, budget, gamma, s.sorted[i]);
    if (i == 0 || r.value > out.best_constant.value) out.best_constant = r;
  }
  out.best_constant.share =
      out.optimal_return > 0 ? out.best_constant.value / out.optimal_return : 1.0;
  return out;
}

}  // namespace ltt
