#include "play/play_config.h"

#include "ltt/core/error.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"

namespace ltt::play {

std::string PlayConfig::Condition() const {
  std::string c = teacher.text;
  if (advising() && mode == HintMode::kObey) c += "/obey";
  return agent ? "agent/" + c : c;
}

void ValidatePlayConfig(const PlayConfig& c) {
  if (!c.game || !c.ghosts) throw Error("play: no game or no ghosts configured");
  if (c.budget < 0) throw Error("play: budget " + std::to_string(c.budget) + ", expected >= 0");
  if (c.hint_steps < 1)
    throw Error("play: hint steps " + std::to_string(c.hint_steps) + ", expected >= 1");
  if (c.advising() && !c.acting)
    throw Error("teacher '" + c.teacher.text +
                "' needs an acting policy (--acting-policy FILE): it says what a hint is");
  // the games are Pac-Man's: a policy or teacher file of another domain is refused here,
  // before the server starts, naming what it is for
  const std::shared_ptr<const Domain> pacman = MakeDomain("pacman");
  for (const std::optional<Policy>* p : {&c.acting, &c.agent}) {
    if (!*p) continue;
    CheckPolicyFits(*pacman, **p, p == &c.acting ? "acting policy" : "agent policy");
    const int size = FeatureSetSize((*p)->features);
    if (static_cast<int>((*p)->weights.size()) != size)
      throw Error("policy over " + (*p)->features + " features has " +
                  std::to_string((*p)->weights.size()) + " weights, expected " +
                  std::to_string(size));
  }
  if (c.teacher.learned()) {
    if (!c.learned_teacher)
      throw Error("teacher '" + c.teacher.text + "': a learned teacher needs policy=FILE");
    CheckTeacherFileFits(*pacman, *c.learned_teacher, *c.acting,
                         "teacher '" + c.teacher.text + "'");
    if (c.learned_teacher->acting_features != c.acting->features)
      throw Error("teacher '" + c.teacher.text + "' was trained with an acting policy over " +
                  c.learned_teacher->acting_features + " features, the acting policy has " +
                  c.acting->features + " features");
  }
  // a teacher's parameters are read when it is made: make one now, so that a bad value
  // (importance:t=x) is an error at start-up, not in the first game
  MakeTeacher(c.teacher, c.learned_teacher ? &*c.learned_teacher : nullptr);
}

HintMode ParseHintMode(const std::string& name) {
  if (name == "hint") return HintMode::kHint;
  if (name == "obey") return HintMode::kObey;
  throw Error("mode '" + Shorten(name) + "': expected hint or obey");
}

std::string HintModeName(HintMode mode) { return mode == HintMode::kObey ? "obey" : "hint"; }

}  // namespace ltt::play
