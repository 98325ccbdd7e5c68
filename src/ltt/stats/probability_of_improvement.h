// rliable's probability of improvement: how likely a run of X beats a run of Y on a task,
// averaged over tasks. Robust to outliers and to how scores are scaled across tasks.
#pragma once

#include <cstdint>
#include <span>

#include "ltt/stats/bootstrap.h"
#include "ltt/stats/score_matrix.h"

namespace ltt {

// P(X > Y) = mean over all n * m pairs of [x > y] + 0.5 [x == y]: the Mann-Whitney U of x
// over y divided by n * m. 1 when every x beats every y, 0.5 for identical samples.
// Needs at least one finite value in each; throws ltt::Error otherwise.
double ProbabilityOfImprovement(std::span<const double> x, std::span<const double> y);

// The per-task probability averaged over tasks. x and y need the same number of tasks;
// their run counts may differ.
double ProbabilityOfImprovement(const ScoreMatrix& x, const ScoreMatrix& y);

// The above with a stratified bootstrap percentile interval, resampling x and y
// independently within each task.
BootstrapInterval ProbabilityOfImprovementCi(const ScoreMatrix& x, const ScoreMatrix& y,
                                             std::uint64_t seed,
                                             const BootstrapOptions& options = {});

}  // namespace ltt
