// rliable's aggregate metrics (Agarwal et al. 2021, "Deep RL at the Edge of the Statistical
// Precipice"), defined exactly as rliable.metrics defines them so numbers can be compared.
#pragma once

#include <span>

#include "ltt/stats/score_matrix.h"

namespace ltt {

// Interquartile mean: the mean of what is left after dropping floor(n / 4) values from each
// end of the sorted sample. This is scipy.stats.trim_mean(x, 0.25), which rliable uses: it
// cuts int(0.25 * n) values from each end and never a fraction of one, so for n not a
// multiple of 4 slightly more than half the values are kept (n = 1..3 keeps all; n = 10
// drops 2 + 2 and averages 6). Needs at least one finite value; throws ltt::Error otherwise.
double InterquartileMean(std::span<const double> values);

// rliable.metrics.aggregate_mean: the mean over tasks of each task's mean over runs.
double AggregateMean(const ScoreMatrix& scores);
// rliable.metrics.aggregate_median: the median over tasks of each task's mean over runs.
double AggregateMedian(const ScoreMatrix& scores);
// rliable.metrics.aggregate_iqm: InterquartileMean of all runs x tasks entries pooled.
double AggregateIqm(const ScoreMatrix& scores);

}  // namespace ltt
