// Students by name: "ALGORITHM:FEATURES[:key=value,...]", e.g. "sarsa:depth" (the paper's
// low-asymptote student), "sarsa:custom" (high-asymptote), "sarsa:custom:gamma=0.2".
// Keys: alpha, epsilon, gamma, lambda, beta. Defaults are the reference code's.
#pragma once

#include <string>

#include "ltt/learn/learner.h"

namespace ltt {

struct StudentSpec {
  std::string algorithm = "sarsa";
  std::string features = "custom";
  LearnerParams params = LearnerParams::Defaults("sarsa");
  std::string text;

  // Throws ltt::Error naming the spec, the bad part and what was expected.
  static StudentSpec Parse(const std::string& text);
};

}  // namespace ltt
