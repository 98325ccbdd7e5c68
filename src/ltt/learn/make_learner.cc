#include "ltt/learn/make_learner.h"

#include "ltt/learn/learner_entry.h"

namespace ltt {

std::unique_ptr<Learner> MakeLearner(const std::string& algorithm, int num_features,
                                     const LearnerParams& params, ValueForm form) {
  params.Validate();
  return FindLearnerEntry(algorithm, "learner").make(num_features, params, form);
}

}  // namespace ltt
