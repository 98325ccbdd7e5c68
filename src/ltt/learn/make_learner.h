// Builds a learner by algorithm name, any of LearnerEntries(): the built-in "sarsa", "q"
// (Watkins Q(lambda)) and "r" (R-learning), or one registered at run time.
#pragma once

#include <memory>
#include <string>

#include "ltt/learn/learner.h"

namespace ltt {

std::unique_ptr<Learner> MakeLearner(const std::string& algorithm, int num_features,
                                     const LearnerParams& params, ValueForm form = {});

}  // namespace ltt
