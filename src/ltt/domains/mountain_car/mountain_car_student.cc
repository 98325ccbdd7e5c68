#include "ltt/domains/mountain_car/mountain_car_student.h"

#include "ltt/learn/make_learner.h"

namespace ltt {

LearnerParams MountainCarStudentParams(const MountainCarTiling& tiling) {
  LearnerParams p = LearnerParams::Defaults("sarsa");
  p.alpha = 0.08 / tiling.tilings;
  p.epsilon = 0.05;
  p.gamma = 1.0;
  p.lambda = 0.9;
  return p;
}

std::unique_ptr<Learner> MakeMountainCarStudent(const MountainCarEnvironment& env,
                                                const MountainCarTiling& tiling) {
  return MakeLearner("sarsa", env.ViewSize(0), MountainCarStudentParams(tiling),
                     MountainCarValueForm(tiling));
}

}  // namespace ltt
