// Students by name: "ALGORITHM:VIEW[:key=value,...]", e.g. "sarsa:depth" (the paper's
// low-asymptote student), "sarsa:custom" (high-asymptote), "sarsa:custom:gamma=0.2", or
// "sarsa:tiles" on Mountain Car. Algorithms are the registry's; views are the domain's.
// Keys: the learner parameters (learn/learner_param_schema.h). Defaults are the domain's
// for the algorithm (on Pac-Man, the reference code's).
#pragma once

#include <string>

#include "ltt/learn/domain.h"
#include "ltt/learn/learner.h"

namespace ltt {

struct StudentSpec {
  std::string algorithm = "sarsa";
  std::string features = "custom";  // the view
  LearnerParams params = LearnerParams::Defaults("sarsa");
  ValueForm form;  // the domain's for this view
  std::string text;

  // Throws ltt::Error naming the spec, the bad part and what was expected. The views and
  // the default parameters are the domain's: there is no implicit one.
  static StudentSpec Parse(const std::string& text, const Domain& domain);
};

}  // namespace ltt
