// The gridworld's rules: an every-step random simulation that checks every invariant, and
// golden trajectories without slip (known cells, bumps, the goal, the damaging cell, the
// step limit), the slip's draws coming from the episode seed, and the feature views.
#include "ltt/domains/gridworld/gridworld.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/domains/gridworld/gridworld_environment.h"

namespace ltt {
namespace {

using L = GridworldLayout;
constexpr int kUp = 0, kRight = 1, kDown = 2, kLeft = 3;

TEST(GridworldTest, TheLayout) {
  int walls = 0;
  for (int i = 0; i < L::kCells; ++i) walls += IsWall(CellAt(i)) ? 1 : 0;
  EXPECT_EQ(walls, 5);
  for (int row = 2; row <= 6; ++row) EXPECT_TRUE(IsWall({row, 4}));
  EXPECT_FALSE(IsWall({1, 4}));
  EXPECT_FALSE(IsWall({7, 4}));
  EXPECT_EQ(KindOf(L::kStart), CellKind::kStart);
  EXPECT_EQ(KindOf({0, 9}), CellKind::kGoal);
  EXPECT_EQ(KindOf({4, 5}), CellKind::kDamage);
  EXPECT_EQ(ArrivalReward({0, 9}), 100.0);
  EXPECT_EQ(ArrivalReward({4, 5}), -100.0);
  EXPECT_EQ(ArrivalReward({4, 6}), -1.0);
  for (int i = 0; i < L::kCells; ++i) EXPECT_EQ(CellIndex(CellAt(i)), i);
}

// Random play, checked before and after every step.
TEST(GridworldTest, RandomSimulationKeepsEveryInvariant) {
  GridworldEnvironment env;
  Rng actions(5);
  Observation table, coords;
  int goals = 0, damaged = 0, truncated = 0;
  for (int episode = 0; episode < 3000; ++episode) {
    env.Reset(static_cast<std::uint64_t>(episode));
    ASSERT_EQ(env.cell(), L::kStart);
    ASSERT_EQ(env.episode_steps(), 0);
    ASSERT_FALSE(env.terminal());
    double total = 0.0;
    while (!env.terminal()) {
      env.Observe(GridworldEnvironment::kTableView, table);
      ASSERT_EQ(table.num_actions(), 4);
      ASSERT_TRUE(table.sparse());
      ASSERT_EQ(table.num_features(), 400);
      ASSERT_EQ(table.active_per_row(), 1);
      for (int a = 0; a < 4; ++a) {
        ASSERT_EQ(table.action(a), a);
        ASSERT_EQ(table.active(a)[0], CellIndex(env.cell()) * 4 + a);
      }
      env.Observe(GridworldEnvironment::kCoordsView, coords);
      ASSERT_FALSE(coords.sparse());
      ASSERT_EQ(coords.num_features(), 20);
      for (int a = 0; a < 4; ++a) {
        ASSERT_EQ(coords.action(a), a);
        for (int f = 0; f < 20; ++f) {
          const double v = coords.features(a)[static_cast<std::size_t>(f)];
          ASSERT_TRUE(v >= 0.0 && v <= 1.0);
          if (f / 5 != a) {
            ASSERT_EQ(v, 0.0) << "another action's block";
          }
        }
        ASSERT_EQ(coords.features(a)[static_cast<std::size_t>(a * 5 + 4)], 1.0);
      }
      const double r = env.Step(static_cast<int>(actions.Below(4)));
      ASSERT_TRUE(std::isfinite(r));
      ASSERT_TRUE(r == -1.0 || r == 100.0 || r == -100.0) << r;
      total += r;
      const GridCell c = env.cell();
      ASSERT_TRUE(InGrid(c));
      ASSERT_FALSE(IsWall(c));
      ASSERT_EQ(r == 100.0, c == L::kGoal);
      ASSERT_EQ(r == -100.0, c == L::kDamage);
      ASSERT_LE(env.episode_steps(), L::kMaxSteps);
      // the episode ends exactly at the goal, the damaging cell or the 100th step
      ASSERT_EQ(env.terminal(),
                c == L::kGoal || c == L::kDamage || env.episode_steps() == L::kMaxSteps);
    }
    ASSERT_EQ(total, env.episode_return());
    if (env.cell() == L::kGoal)
      ++goals;
    else if (env.cell() == L::kDamage)
      ++damaged;
    else
      ++truncated;
  }
  // random play meets all three ends
  EXPECT_GT(goals, 0);
  EXPECT_GT(damaged, 0);
  EXPECT_GT(truncated, 0);
}

struct Visit {
  GridCell cell;
  double reward;
};

std::vector<Visit> Play(GridworldEnvironment& env, const std::vector<int>& moves) {
  std::vector<Visit> visits;
  for (int m : moves) {
    const double r = env.Step(m);
    visits.push_back({env.cell(), r});
  }
  return visits;
}

TEST(GridworldTest, GoldenMovesWithoutSlip) {
  GridworldEnvironment env(0.0);
  env.Reset(1);
  // the border: down and left from the bottom-left corner stay put
  const std::vector<Visit> v =
      Play(env, {kDown, kLeft, kRight, kRight, kRight, kRight, kUp, kUp, kUp, kLeft, kRight});
  const std::vector<GridCell> expected = {
      {9, 0}, {9, 0}, {9, 1}, {9, 2}, {9, 3}, {9, 4}, {8, 4}, {7, 4}, {7, 4} /* wall (6,4) */,
      {7, 3}, {7, 4}};
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i].cell, expected[i]) << "step " << i;
    EXPECT_EQ(v[i].reward, -1.0);
  }
  EXPECT_FALSE(env.last_slipped());
  // round the wall's lower end and up into the damaging cell
  const std::vector<Visit> end = Play(env, {kRight, kUp, kUp, kUp});
  EXPECT_EQ(end.back().cell, (GridCell{4, 5}));
  EXPECT_EQ(end.back().reward, -100.0);
  EXPECT_TRUE(env.terminal());
  EXPECT_EQ(env.episode_steps(), 15);
  EXPECT_EQ(env.episode_return(), -14.0 - 100.0);
}

TEST(GridworldTest, WallsBlockFromBothSides) {
  GridworldEnvironment env(0.0);
  env.Reset(1);
  // up to (4, 0), right to (4, 3), and the fourth move right bumps the wall at (4, 4)
  Play(env, {kUp, kUp, kUp, kUp, kUp, kRight, kRight, kRight, kRight});
  EXPECT_EQ(env.cell(), (GridCell{4, 3}));
  // over the wall's top to (3, 5); left bumps the wall from the other side
  Play(env, {kUp, kUp, kUp, kRight, kRight, kDown, kDown, kLeft});
  EXPECT_EQ(env.cell(), (GridCell{3, 5}));
  EXPECT_EQ(env.episode_return(), -17.0);
}

TEST(GridworldTest, TheShortestRouteScores83) {
  GridworldEnvironment env(0.0);
  env.Reset(1);
  for (int i = 0; i < 9; ++i) env.Step(kRight);
  for (int i = 0; i < 9; ++i) env.Step(kUp);
  EXPECT_EQ(env.cell(), L::kGoal);
  EXPECT_TRUE(env.terminal());
  EXPECT_EQ(env.episode_return(), 100.0 - 17.0);
}

TEST(GridworldTest, TheEpisodeIsTruncatedAt100Steps) {
  GridworldEnvironment env(0.0);
  env.Reset(1);
  for (int i = 0; i < 99; ++i) env.Step(kDown);
  EXPECT_FALSE(env.terminal());
  env.Step(kDown);
  EXPECT_TRUE(env.terminal());
  EXPECT_EQ(env.episode_steps(), 100);
  EXPECT_EQ(env.episode_return(), -100.0);
  EXPECT_EQ(env.cell(), L::kStart);
  env.Reset(2);
  EXPECT_FALSE(env.terminal());
  EXPECT_EQ(env.episode_return(), 0.0);
}

struct Trace {
  std::vector<int> cells;
  std::vector<int> slips;
};

Trace Drive(double slip, std::uint64_t seed, int steps) {
  GridworldEnvironment env(slip);
  env.Reset(seed);
  Trace t;
  for (int i = 0; i < steps && !env.terminal(); ++i) {
    env.Step(i % 2 == 0 ? kRight : kUp);
    t.cells.push_back(CellIndex(env.cell()));
    t.slips.push_back(env.last_slipped() ? env.last_direction() : -1);
  }
  return t;
}

TEST(GridworldTest, TheSameSeedGivesTheSameSlips) {
  const Trace a = Drive(0.5, 42, 16), b = Drive(0.5, 42, 16), c = Drive(0.5, 43, 16);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.slips, b.slips);
  EXPECT_NE(a.slips, c.slips);
  // the slips' draws do not depend on the actions: another action sequence under the same
  // seed slips at the same steps
  GridworldEnvironment env(0.5);
  env.Reset(42);
  for (std::size_t i = 0; i < a.slips.size(); ++i) {
    env.Step(kLeft);
    EXPECT_EQ(env.last_slipped(), a.slips[i] >= 0) << "step " << i;
  }
}

TEST(GridworldTest, SlipHappensOneStepInTenInEveryDirection) {
  GridworldEnvironment env;  // the default slip, 0.1
  EXPECT_EQ(env.slip(), 0.1);
  long steps = 0, slips = 0;
  std::array<long, 4> directions{};
  for (std::uint64_t seed = 0; steps < 100000; ++seed) {
    env.Reset(seed);
    while (!env.terminal()) {
      env.Step(kDown);  // bumps the border: the robot stays near the start
      ++steps;
      if (env.last_slipped()) {
        ++slips;
        ++directions[static_cast<std::size_t>(env.last_direction())];
      } else {
        ASSERT_EQ(env.last_direction(), kDown);
      }
    }
  }
  const double rate = static_cast<double>(slips) / static_cast<double>(steps);
  EXPECT_NEAR(rate, 0.1, 0.005);  // about 5 standard errors
  for (long n : directions)
    EXPECT_NEAR(static_cast<double>(n) / static_cast<double>(slips), 0.25, 0.02);
}

TEST(GridworldTest, ViewsAndBadSlip) {
  GridworldEnvironment env;
  EXPECT_EQ(env.ViewIndex("table"), 0);
  EXPECT_EQ(env.ViewIndex("coords"), 1);
  EXPECT_EQ(env.ViewIndex("tiles"), -1);
  EXPECT_EQ(env.ViewSize(0), 400);
  EXPECT_EQ(env.ViewSize(1), 20);
  EXPECT_THROW(GridworldEnvironment(-0.1), Error);
  EXPECT_THROW(GridworldEnvironment(1.5), Error);
  EXPECT_THROW(GridworldEnvironment(std::nan("")), Error);
  // coords at the start: row 9 of 9, col 0, 18 steps from the goal, 10 from the damage
  env.Reset(0);
  Observation obs;
  env.Observe(1, obs);
  const auto f = obs.features(2);
  EXPECT_EQ(f[10], 1.0);
  EXPECT_EQ(f[11], 0.0);
  EXPECT_EQ(f[12], 1.0);
  EXPECT_DOUBLE_EQ(f[13], 10.0 / 18.0);
  EXPECT_EQ(f[14], 1.0);
}

}  // namespace
}  // namespace ltt
