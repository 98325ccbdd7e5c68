// What every game of one `ltt play` server shares: the rules, the ghosts, the teacher
// condition and the acting policy that decides what a hint says, and, when an agent plays
// instead of a person, its policy. Built once at start-up (files read, specs checked) and
// then only read, so every session's thread may use it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/engine/ghosts.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/teacher_file.h"

namespace ltt::play {

// hint: the hint is only drawn, the player decides; obey: a hint takes control of that
// step, as advice does for an agent.
enum class HintMode { kHint, kObey };

struct PlayConfig {
  std::shared_ptr<const Game> game;
  std::shared_ptr<const GhostController> ghosts;
  std::string rules_name = "paper";
  TeacherSpec teacher = ParseTeacherSpec("none");
  std::optional<TeacherFile> learned_teacher;  // read once for qteach-off, qteach-on, zimmer
  std::optional<Policy> acting;                // what a hint says; required unless teacher none
  std::optional<Policy> agent;                 // an agent plays (greedily) instead of a person
  std::string agent_name;                      // how the agent is named in the records
  int budget = 50;                             // hints per game
  HintMode mode = HintMode::kHint;
  int hint_steps = 10;  // steps a hint stays drawn (and may be followed)
  std::uint64_t seed = 1;
  std::string player = "anonymous";

  bool advising() const { return teacher.name != "none"; }
  // The arm a game is stored under: the teacher as written, "/obey" when hints take
  // control, "agent/" in front when an agent played (an arm is one condition).
  std::string Condition() const;
};

// Checks the parts against each other (a teacher without an acting policy, a learned
// teacher trained on other acting features, ...); throws ltt::Error naming the value.
void ValidatePlayConfig(const PlayConfig& config);

// "hint" or "obey"; throws ltt::Error naming the value otherwise.
HintMode ParseHintMode(const std::string& name);
std::string HintModeName(HintMode mode);

}  // namespace ltt::play
