// The exact acting policy: Q* satisfies the Bellman optimality equation (checked with a
// backup written here, not the solver's), matches the closed form without slip, leads the
// robot from the start to the goal, and under slip keeps it off the damaging cell.
#include "ltt/domains/gridworld/value_iteration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ltt/core/error.h"
#include "ltt/domains/gridworld/gridworld_environment.h"

namespace ltt {
namespace {

using L = GridworldLayout;

double Q(const std::vector<double>& q, GridCell c, int a) {
  return q[static_cast<std::size_t>(GridworldEnvironment::TableIndex(c, a))];
}
double V(const std::vector<double>& q, GridCell c) {
  if (IsTerminalCell(c)) return 0.0;
  double best = Q(q, c, 0);
  for (int a = 1; a < 4; ++a) best = std::max(best, Q(q, c, a));
  return best;
}

// max over cells and actions of |Q(s,a) - E[r + gamma V(s')]|
double BellmanResidual(const std::vector<double>& q, double slip, double gamma) {
  double worst = 0.0;
  for (int i = 0; i < L::kCells; ++i) {
    const GridCell s = CellAt(i);
    if (IsWall(s) || IsTerminalCell(s)) continue;
    for (int a = 0; a < 4; ++a) {
      double expected = 0.0;
      for (int d = 0; d < 4; ++d) {
        const double p = (d == a ? 1.0 - slip : 0.0) + slip / 4.0;
        const GridCell next = GridMove(s, d);
        expected += p * (ArrivalReward(next) + gamma * V(q, next));
      }
      worst = std::max(worst, std::abs(Q(q, s, a) - expected));
    }
  }
  return worst;
}

TEST(GridworldValueIterationTest, QStarSatisfiesTheBellmanEquation) {
  for (double slip : {0.0, 0.1, 0.3}) {
    const GridworldOptimum opt = SolveGridworld(slip, 0.95);
    EXPECT_LE(opt.last_change, 1e-12);
    EXPECT_LT(BellmanResidual(opt.q, slip, 0.95), 1e-9) << "slip " << slip;
    // and a perturbed table does not
    std::vector<double> off = opt.q;
    off[static_cast<std::size_t>(GridworldEnvironment::TableIndex({5, 5}, 0))] += 1e-6;
    EXPECT_GT(BellmanResidual(off, slip, 0.95), 1e-7);
  }
}

// Without slip the best route takes 18 steps: 17 steps of -1, then +100.
TEST(GridworldValueIterationTest, WithoutSlipTheStartIsWorthTheShortestRoute) {
  const GridworldOptimum opt = SolveGridworld(0.0, 0.95);
  double value = 0.0, discount = 1.0;
  for (int k = 0; k < 17; ++k, discount *= 0.95) value -= discount;
  value += discount * 100.0;
  EXPECT_NEAR(V(opt.q, L::kStart), value, 1e-9);
  // next to the goal, stepping in is worth +100
  EXPECT_NEAR(Q(opt.q, {1, 9}, 0), 100.0, 1e-9);
  // walls, the goal and the damaging cell hold no values
  EXPECT_EQ(Q(opt.q, {3, 4}, 1), 0.0);
  EXPECT_EQ(Q(opt.q, L::kGoal, 2), 0.0);
  EXPECT_EQ(Q(opt.q, L::kDamage, 3), 0.0);
}

// Follows the acting policy's advice (its greedy action) in the environment.
struct Outcome {
  GridCell end;
  int steps = 0;
  bool damaged = false;
};

Outcome FollowGreedy(const ActingPolicy& acting, GridworldEnvironment& env, std::uint64_t seed) {
  env.Reset(seed);
  Observation obs;
  Outcome o;
  while (!env.terminal()) {
    env.Observe(acting.view(), obs);
    env.Step(obs.action(acting.Evaluate(obs).best));
    if (env.cell() == L::kDamage) o.damaged = true;
  }
  o.end = env.cell();
  o.steps = env.episode_steps();
  return o;
}

TEST(GridworldValueIterationTest, GreedyQStarReachesTheGoalWithoutSlip) {
  const ActingPolicy acting = MakeGridworldActingPolicy(0.0, 0.95);
  EXPECT_EQ(acting.view(), GridworldEnvironment::kTableView);
  EXPECT_FALSE(acting.q().has_bias());
  GridworldEnvironment env(0.0);
  const Outcome o = FollowGreedy(acting, env, 1);
  EXPECT_EQ(o.end, L::kGoal);
  EXPECT_EQ(o.steps, 18);
  EXPECT_FALSE(o.damaged);
  EXPECT_EQ(env.episode_return(), 83.0);
}

TEST(GridworldValueIterationTest, UnderSlipQStarStillReachesTheGoalAndAvoidsDamage) {
  const ActingPolicy acting = MakeGridworldActingPolicy(0.1, 0.95);
  GridworldEnvironment env(0.1);
  int goals = 0, damaged = 0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const Outcome o = FollowGreedy(acting, env, seed);
    goals += o.end == L::kGoal ? 1 : 0;
    damaged += o.damaged ? 1 : 0;
  }
  EXPECT_GE(goals, 995);
  EXPECT_LE(damaged, 5);
}

TEST(GridworldValueIterationTest, NextToTheDamageSteppingInIsTheWorstMove) {
  const GridworldOptimum opt = SolveGridworld(0.1, 0.95);
  // from the four neighbours of (4, 5): below, right, above (the wall is to its left)
  const struct {
    GridCell from;
    int into;
  } cases[] = {{{5, 5}, 0}, {{4, 6}, 3}, {{3, 5}, 2}};
  for (const auto& c : cases) {
    for (int a = 0; a < 4; ++a)
      if (a != c.into) {
        EXPECT_LT(Q(opt.q, c.from, c.into), Q(opt.q, c.from, a) - 50.0);
      }
  }
}

TEST(GridworldValueIterationTest, BadParametersAreRefused) {
  EXPECT_THROW(SolveGridworld(-0.1, 0.95), Error);
  EXPECT_THROW(SolveGridworld(0.1, 1.0), Error);
  EXPECT_THROW(SolveGridworld(0.1, 0.95, 0.0), Error);
}

}  // namespace
}  // namespace ltt
