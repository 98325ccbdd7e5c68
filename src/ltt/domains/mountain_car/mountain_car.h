// Mountain Car (Moore 1990; Sutton & Barto 1998, §8.2), as Zimmer, Viappiani & Weng (2014)
// ran it for their learned teacher. An underpowered car in a valley must rock back and forth
// to climb the right hill:
//   velocity  v <- clamp(v + 0.001 a - 0.0025 cos(3 x), -0.07, 0.07),  a in {-1, 0, +1}
//   position  x <- clamp(x + v, -1.2, 0.6); at the left wall the car stops (v = 0)
// from (-0.5, 0); the episode ends when x >= 0.5 or after 500 steps, reward -1 per step.
// The dynamics are deterministic: an episode's randomness is all in the learner.
#pragma once

namespace ltt {

struct MountainCarState {
  double position = -0.5;
  double velocity = 0.0;
};

struct MountainCarLimits {
  static constexpr double kMinPosition = -1.2;
  static constexpr double kMaxPosition = 0.6;
  static constexpr double kMaxSpeed = 0.07;
  static constexpr double kGoalPosition = 0.5;
  static constexpr double kStartPosition = -0.5;
  static constexpr int kMaxSteps = 500;
  static constexpr int kNumActions = 3;  // action id 0, 1, 2 = throttle -1, 0, +1
};

// One step of the dynamics under the action with this id (0 back, 1 coast, 2 forward).
MountainCarState MountainCarStep(MountainCarState s, int action_id);

inline bool AtGoal(const MountainCarState& s) {
  return s.position >= MountainCarLimits::kGoalPosition;
}

}  // namespace ltt
