// The game's constants (the reference code's values; docs/decisions.md, "Game rules"). The
// defaults are the paper-era configuration the project reproduces; HumanStudy() is the later
// fork.
#pragma once

#include <array>
#include <string>

namespace ltt {

struct Rules {
  int pill_score = 10;               // per pill
  int power_pill_score = 50;         // per power pill
  int ghost_score = 200;             // per ghost eaten
  bool ghost_score_doubles = false;  // the paper's text says doubling; the code never doubles
  int edible_time = 200;             // steps a ghost stays edible after a power pill (level 0)
  std::array<int, 4> initial_lair_times = {40, 60, 80, 100};  // BLINKY, PINKY, INKY, SUE
  int common_lair_time = 40;                                  // steps in the lair after being eaten
  int eat_distance = 2;           // contact when the shortest-path distance is at most this
  int lives = 1;                  // one life: a capture ends the game
  int level_limit = 2000;         // steps; the level (and game) ends when reached
  double level_end_bonus = 0.5;   // share of the value of what is left, added at level end
  int move_enumeration_size = 5;  // UP RIGHT DOWN LEFT NEUTRAL (12 in the human study)

  static Rules Paper() { return Rules{}; }
  // The human-study fork: 5000-step limit and the 12-value move enumeration.
  static Rules HumanStudy() {
    Rules r;
    r.level_limit = 5000;
    r.move_enumeration_size = 12;
    return r;
  }
  // "paper" or "human-study"; throws ltt::Error naming the value otherwise.
  static Rules Named(const std::string& name);

  // Throws ltt::Error naming the first field that is out of range.
  void Validate() const;
};

}  // namespace ltt
