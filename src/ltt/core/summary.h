// Descriptive statistics of a sample: what `simulate` and `evaluate` print.
#pragma once

#include <span>

namespace ltt {

struct Summary {
  long count = 0;
  double mean = 0.0;
  double sd = 0.0;      // sample standard deviation (n - 1), 0 for fewer than 2 values
  double median = 0.0;  // mean of the two middle values for an even count
  double min = 0.0;
  double max = 0.0;
  double cv() const { return mean != 0.0 ? sd / mean : 0.0; }
};

Summary Summarize(std::span<const double> values);

}  // namespace ltt
