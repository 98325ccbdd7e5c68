#include "ltt/domains/pacman/engine/rules.h"

#include "ltt/core/error.h"

namespace ltt {

Rules Rules::Named(const std::string& name) {
  if (name == "paper") return Paper();
  if (name == "human-study") return HumanStudy();
  throw Error("rules '" + name + "': expected 'paper' or 'human-study'");
}

void Rules::Validate() const {
  auto require = [](bool ok, const char* field, const std::string& expected) {
    if (!ok) throw Error(std::string("rules.") + field + ": expected " + expected);
  };
  require(pill_score >= 0, "pill_score", ">= 0");
  require(power_pill_score >= 0, "power_pill_score", ">= 0");
  require(ghost_score >= 0, "ghost_score", ">= 0");
  require(edible_time >= 0 && edible_time < 30000, "edible_time", "0..29999");
  // at least 1: a ghost is on the lair node only while its lair time is positive (a ghost put
  // there with time 0 would be stepped off the lair, which has no neighbours, to node -1)
  for (int t : initial_lair_times)
    require(t >= 1 && t < 30000, "initial_lair_times", "values in 1..29999");
  require(common_lair_time >= 1 && common_lair_time < 30000, "common_lair_time", "1..29999");
  require(eat_distance >= 0, "eat_distance", ">= 0");
  require(lives >= 1, "lives", ">= 1");
  require(level_limit >= 1, "level_limit", ">= 1");
  require(level_end_bonus >= 0.0, "level_end_bonus", ">= 0");
  require(move_enumeration_size == 5 || move_enumeration_size == 12, "move_enumeration_size",
          "5 or 12");
}

}  // namespace ltt
