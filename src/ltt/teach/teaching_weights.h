// The weights of a teaching value other than the linear ones (the afterstate value, Zimmer's
// tiled Sarsa), as teacher files read and write them.
#pragma once

#include <span>

namespace ltt {

class TeachingWeights {
 public:
  virtual ~TeachingWeights() = default;
  virtual std::span<const double> weights() const = 0;
  virtual void SetWeights(std::span<const double> weights) = 0;
  virtual bool AllFinite() const = 0;
};

}  // namespace ltt
