// When a gap-based heuristic may fire, shared by Importance Advising and Mistake
// Correcting. Plain: gap > t (strict). The reference's variants, as options:
//  * spacing m: a counter c (never reset per episode) must reach m before advice, then
//    c := 0; every call that does not advise does c += 1;
//  * decaying threshold (factor f, gamma g): theta = max(t, floor(p * f * t)), p starts at g,
//    is multiplied by g after every call and reset to g after every advice.
#pragma once

#include <algorithm>
#include <cmath>

namespace ltt {

struct ThresholdOptions {
  double threshold = 200;   // t
  int spacing = 0;          // m; 0 = none
  double decay_factor = 0;  // f; 0 = no decaying threshold
  double decay_gamma = 0.9;
};

class ThresholdSchedule {
 public:
  explicit ThresholdSchedule(ThresholdOptions o) : o_(o), p_(o.decay_gamma) {}

  double threshold() const {
    if (o_.decay_factor <= 0) return o_.threshold;
    return std::max(o_.threshold, std::floor(p_ * o_.decay_factor * o_.threshold));
  }
  // `wants` is the base rule evaluated with threshold(); returns whether to advise and
  // updates the counters.
  bool Decide(bool wants) {
    bool advise = wants && (o_.spacing <= 0 || counter_ >= o_.spacing);
    if (o_.decay_factor > 0) p_ = advise ? o_.decay_gamma : p_ * o_.decay_gamma;
    if (advise)
      counter_ = 0;
    else
      ++counter_;
    return advise;
  }

 private:
  ThresholdOptions o_;
  int counter_ = 0;
  double p_;
};

}  // namespace ltt
