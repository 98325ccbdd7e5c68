// The distribution of a sample: quantiles and the share of values above thresholds. What
// `ltt gaps` prints and the acting records store about the importance gaps
// gap(s) = max_a Q(s,a) - min_a Q(s,a) of the states an agent visits.
#pragma once

#include <span>
#include <vector>

namespace ltt {

struct Distribution {
  long count = 0;
  double mean = 0.0, min = 0.0, max = 0.0;
  std::vector<double> quantiles;  // one per requested probability, in that order
  std::vector<double> shares;     // per threshold t: fraction of values > t (strict), in [0, 1]
};

// Quantile p in [0, 1] of sorted values: linear interpolation between the order statistics
// at rank (n - 1) p (R's default, type 7); 0 for an empty sample.
double SortedQuantile(std::span<const double> sorted, double p);

// Sorts `values` in place (its order is not kept) and describes it; all zeros when empty.
Distribution Describe(std::vector<double>& values, std::span<const double> probabilities,
                      std::span<const double> thresholds);

}  // namespace ltt
