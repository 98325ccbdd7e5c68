// The exact optimal action values of the gridworld, for the teacher's acting policy: value
// iteration over the known dynamics, slip included,
//   Q(s, a) = sum over directions d of P(d | a) [r(s') + gamma V(s')],  s' = move(s, d),
//   P(d | a) = (1 - slip) [d = a] + slip / 4,  V(s') = max_a Q(s', a), 0 at goal and damage,
// swept until no value changes by more than `tolerance`. The 100-step truncation is not part
// of the state, so these are the values of the untruncated task; the optimal route is far
// shorter than 100 steps, so the two agree where it matters.
#pragma once

#include <vector>

#include "ltt/domains/gridworld/gridworld.h"
#include "ltt/teach/acting_policy.h"

namespace ltt {

struct GridworldOptimum {
  // Q*(cell, action) at GridworldEnvironment::TableIndex(cell, action); 0 in walls, at the
  // goal and the damaging cell (never decided in)
  std::vector<double> q;
  int sweeps = 0;
  double last_change = 0;  // the largest change of the final sweep
};

// Throws ltt::Error for slip outside [0, 1], gamma outside [0, 1) or tolerance <= 0.
GridworldOptimum SolveGridworld(double slip = GridworldLayout::kDefaultSlip, double gamma = 0.95,
                                double tolerance = 1e-12);

// Q* as a frozen acting policy over the "table" view: its advice is an optimal move (the
// first of equally good ones) and its gaps are in the domain's reward units.
ActingPolicy MakeGridworldActingPolicy(double slip = GridworldLayout::kDefaultSlip,
                                       double gamma = 0.95);

}  // namespace ltt
