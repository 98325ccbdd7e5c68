// What the registry holds of one learning algorithm: its name, a line for help texts, the
// parameters it starts from, and its factory. Each algorithm defines its entry in its own
// source file as NAMEEntry(); src/ltt/learn/learners.def lists the built-in ones, and
// programs built on ltt may add their own at run time.
//
// The list lives in the learning layer, below the registry, because the domains' own
// students (built below the registry too) are made by name through it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/learner.h"

namespace ltt {

struct LearnerEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Learner>(int num_features, const LearnerParams& params,
                                         ValueForm form)>
      make;
  // the parameters of the reference code for this algorithm
  LearnerParams defaults = {};
};

// The entry of a learner class built as T(num_features, params, form), whose defaults are
// LearnerParams' own but for its trace decay.
template <typename T>
LearnerEntry LinearLearnerEntry(std::string name, std::string summary, double lambda) {
  LearnerParams defaults;
  defaults.lambda = lambda;
  return {std::move(name), std::move(summary),
          [](int num_features, const LearnerParams& params, ValueForm form) {
            return std::make_unique<T>(num_features, params, form);
          },
          defaults};
}

// The built-in algorithms of learners.def, then those registered at run time.
const std::vector<LearnerEntry>& LearnerEntries();
std::vector<std::string> LearnerNames();
// `owner` begins the error ("learner", "experiments/a.toml:3: learner").
const LearnerEntry& FindLearnerEntry(const std::string& name, const std::string& owner);
// Adds an algorithm after the built-in ones; throws when the name is taken. Not thread-safe:
// register before any run starts.
void RegisterLearner(LearnerEntry entry);

}  // namespace ltt
