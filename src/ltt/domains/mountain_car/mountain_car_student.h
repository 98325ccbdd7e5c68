// The student Zimmer, Viappiani & Weng (2014) trained on Mountain Car: gradient Sarsa(lambda)
// over the tile coding with accumulating traces, epsilon 0.05, alpha 0.08 split over the
// tilings (0.01 per weight with 8), lambda 0.9, gamma 1, every Q-value starting at -250.
#pragma once

#include <memory>

#include "ltt/domains/mountain_car/mountain_car_environment.h"
#include "ltt/learn/learner.h"

namespace ltt {

LearnerParams MountainCarStudentParams(const MountainCarTiling& tiling = {});

std::unique_ptr<Learner> MakeMountainCarStudent(const MountainCarEnvironment& env,
                                                const MountainCarTiling& tiling = {});

}  // namespace ltt
