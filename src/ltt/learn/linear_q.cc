#include "ltt/learn/linear_q.h"

#include <cmath>

namespace ltt {

bool LinearQ::AllFinite() const {
  if (!std::isfinite(bias_)) return false;
  for (double w : w_)
    if (!std::isfinite(w)) return false;
  return true;
}

}  // namespace ltt
