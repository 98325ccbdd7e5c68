#include "ltt/stats/probability_of_improvement.h"

#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/stats/validate.h"

namespace ltt {

double ProbabilityOfImprovement(std::span<const double> x, std::span<const double> y) {
  stats_detail::CheckSample("ProbabilityOfImprovement", "x", x, 1);
  stats_detail::CheckSample("ProbabilityOfImprovement", "y", y, 1);
  // all pairs directly: run counts are small, and it is the definition itself
  double wins = 0.0;
  for (double a : x) {
    for (double b : y) wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

double ProbabilityOfImprovement(const ScoreMatrix& x, const ScoreMatrix& y) {
  if (x.tasks() != y.tasks()) {
    throw Error("ProbabilityOfImprovement: x has " + std::to_string(x.tasks()) +
                " tasks and y has " + std::to_string(y.tasks()) + ", expected the same tasks");
  }
  double sum = 0.0;
  for (std::size_t task = 0; task < x.tasks(); ++task) {
    sum += ProbabilityOfImprovement(x.Task(task), y.Task(task));
  }
  return sum / static_cast<double>(x.tasks());
}

BootstrapInterval ProbabilityOfImprovementCi(const ScoreMatrix& x, const ScoreMatrix& y,
                                             std::uint64_t seed, const BootstrapOptions& options) {
  // the overload taking matrices; a plain function name would be ambiguous here
  const MatrixComparison comparison = [](const ScoreMatrix& a, const ScoreMatrix& b) {
    return ProbabilityOfImprovement(a, b);
  };
  return StratifiedBootstrapCi(x, y, comparison, seed, options);
}

}  // namespace ltt
