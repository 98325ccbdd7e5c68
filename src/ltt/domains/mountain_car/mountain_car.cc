#include "ltt/domains/mountain_car/mountain_car.h"

#include <algorithm>
#include <cmath>

namespace ltt {

MountainCarState MountainCarStep(MountainCarState s, int action_id) {
  using L = MountainCarLimits;
  const double throttle = static_cast<double>(action_id - 1);
  s.velocity += 0.001 * throttle - 0.0025 * std::cos(3.0 * s.position);
  s.velocity = std::clamp(s.velocity, -L::kMaxSpeed, L::kMaxSpeed);
  s.position += s.velocity;
  s.position = std::clamp(s.position, L::kMinPosition, L::kMaxPosition);
  // the left wall is inelastic: the car stops against it
  if (s.position <= L::kMinPosition && s.velocity < 0.0) s.velocity = 0.0;
  return s;
}

}  // namespace ltt
