#include "ltt/stats/aggregate.h"

#include <algorithm>
#include <vector>

#include "ltt/core/summary.h"
#include "ltt/stats/validate.h"

namespace ltt {
namespace {

std::vector<double> TaskMeans(const ScoreMatrix& scores) {
  std::vector<double> means(scores.tasks(), 0.0);
  for (std::size_t run = 0; run < scores.runs(); ++run) {
    for (std::size_t task = 0; task < scores.tasks(); ++task) means[task] += scores.at(run, task);
  }
  for (double& m : means) m /= static_cast<double>(scores.runs());
  return means;
}

}  // namespace

double InterquartileMean(std::span<const double> values) {
  stats_detail::CheckSample("InterquartileMean", "sample", values, 1);
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  // int(0.25 * n) in scipy; 0.25 * n is exact in binary, so this is the same cut
  const std::size_t cut = sorted.size() / 4;
  double sum = 0.0;
  for (std::size_t i = cut; i < sorted.size() - cut; ++i) sum += sorted[i];
  return sum / static_cast<double>(sorted.size() - 2 * cut);
}

double AggregateMean(const ScoreMatrix& scores) { return Summarize(TaskMeans(scores)).mean; }

double AggregateMedian(const ScoreMatrix& scores) { return Summarize(TaskMeans(scores)).median; }

double AggregateIqm(const ScoreMatrix& scores) { return InterquartileMean(scores.values()); }

}  // namespace ltt
