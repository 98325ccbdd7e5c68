// Play configurations for the play tests: maze A, the standard ghosts, the shipped acting
// policy, and a teacher given by its spec.
#pragma once

#include <memory>
#include <string>

#include "play/play_config.h"

namespace ltt::play::testing {

inline std::string ActingPolicyPath() {
  return std::string(LTT_SOURCE_DIR) + "/data/policies/paper-acting-custom-q.policy";
}

inline std::shared_ptr<PlayConfig> TestConfig(const std::string& teacher, int budget = 50,
                                              HintMode mode = HintMode::kHint) {
  auto c = std::make_shared<PlayConfig>();
  c->game = std::make_shared<const Game>(Maze::A());
  c->ghosts = std::make_shared<StandardGhosts>();
  c->teacher = ParseTeacherSpec(teacher);
  if (c->advising()) c->acting = ReadPolicy(ActingPolicyPath());
  c->budget = budget;
  c->mode = mode;
  c->seed = 5;
  c->player = "tester";
  ValidatePlayConfig(*c);
  return c;
}

}  // namespace ltt::play::testing
