// Facts of maze A (the reference framework's maze), checked on the built-in maze.
#include "ltt/domains/pacman/engine/maze.h"

#include <gtest/gtest.h>

#include <vector>

namespace ltt {
namespace {

class MazeATest : public ::testing::Test {
 protected:
  const Maze& maze = *Maze::A();
};

TEST_F(MazeATest, Sizes) {
  EXPECT_EQ(maze.name(), "a");
  EXPECT_EQ(maze.num_nodes(), 1293);
  EXPECT_EQ(maze.num_pills(), 220);
  EXPECT_EQ(maze.num_power_pills(), 4);
  EXPECT_EQ(maze.junctions().size(), 38u);
}

TEST_F(MazeATest, Degrees) {
  int deg[5] = {0, 0, 0, 0, 0};
  for (int n = 0; n < maze.num_nodes(); ++n) ++deg[maze.num_neighbours(n)];
  EXPECT_EQ(deg[0], 1);  // the lair
  EXPECT_EQ(deg[1], 0);  // no dead ends
  EXPECT_EQ(deg[2], 1254);
  EXPECT_EQ(deg[3], 32);
  EXPECT_EQ(deg[4], 6);
}

TEST_F(MazeATest, StartsAndLair) {
  EXPECT_EQ(maze.pacman_start(), 978);
  EXPECT_EQ(maze.x(978), 54);
  EXPECT_EQ(maze.y(978), 92);
  EXPECT_EQ(maze.neighbour(978, Move::kRight), 979);
  EXPECT_EQ(maze.neighbour(978, Move::kLeft), 977);
  EXPECT_EQ(maze.neighbour(978, Move::kUp), kNoNode);
  EXPECT_EQ(maze.pill_index(978), -1);
  EXPECT_EQ(maze.lair(), 1292);
  EXPECT_EQ(maze.x(1292), 50);
  EXPECT_EQ(maze.y(1292), 56);
  EXPECT_TRUE(maze.legal(1292).empty());
  EXPECT_EQ(maze.ghost_start(), 498);
  EXPECT_EQ(maze.x(498), 54);
  EXPECT_EQ(maze.y(498), 44);
  EXPECT_EQ(maze.neighbour(498, Move::kRight), 499);
  EXPECT_EQ(maze.neighbour(498, Move::kLeft), 497);
  EXPECT_FALSE(maze.is_junction(498));
}

TEST_F(MazeATest, PowerPillsAndTunnels) {
  const int nodes[] = {97, 102, 1143, 1148};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(maze.power_pill_node(k), nodes[k]);
    EXPECT_EQ(maze.power_pill_index(nodes[k]), k);
    EXPECT_EQ(maze.pill_index(nodes[k]), -1);
  }
  EXPECT_EQ(maze.neighbour(336, Move::kLeft), 411);
  EXPECT_EQ(maze.neighbour(411, Move::kRight), 336);
  EXPECT_EQ(maze.neighbour(679, Move::kLeft), 765);
  EXPECT_EQ(maze.neighbour(765, Move::kRight), 679);
  EXPECT_EQ(maze.x(336), 0);
  EXPECT_EQ(maze.y(336), 32);
  EXPECT_EQ(maze.x(765), 108);
  EXPECT_EQ(maze.y(765), 68);
}

TEST_F(MazeATest, JunctionList) {
  const std::vector<int> expected = {153, 165, 177,  189,  201,  213,  225,  237, 348, 361,
                                     386, 399, 456,  480,  516,  540,  598,  599, 691, 716,
                                     728, 753, 810,  834,  859,  883,  936,  948, 960, 972,
                                     984, 996, 1008, 1020, 1211, 1223, 1259, 1271};
  EXPECT_EQ(maze.junctions(), expected);
}

TEST_F(MazeATest, GraphIsSymmetricAndPillsFollowNodeOrder) {
  for (int n = 0; n < maze.num_nodes(); ++n)
    for (Move d : kDirections) {
      const int b = maze.neighbour(n, d);
      if (b != kNoNode) {
        EXPECT_EQ(maze.neighbour(b, Opposite(d)), n);
      }
    }
  int last = -1;
  for (int k = 0; k < maze.num_pills(); ++k) {
    EXPECT_GT(maze.pill_node(k), last);
    last = maze.pill_node(k);
    EXPECT_EQ(maze.power_pill_index(last), -1);
  }
}

TEST_F(MazeATest, Distances) {
  EXPECT_EQ(maze.max_distance(), 196);
  EXPECT_EQ(maze.distance(978, 978), 0);
  EXPECT_EQ(maze.distance(978, 979), 1);
  EXPECT_EQ(maze.distance(978, 1292), -1);
  EXPECT_EQ(maze.distance(1292, 1292), 0);
  EXPECT_EQ(maze.distance(336, 411), 1);  // through the tunnel
  for (int a = 0; a < maze.num_nodes(); a += 97)
    for (int b = 0; b < maze.num_nodes(); b += 89) {
      EXPECT_EQ(maze.distance(a, b), maze.distance(b, a));
    }
}

TEST_F(MazeATest, LegalMovesInDirectionOrder) {
  const MoveList& at_start = maze.legal(978);
  ASSERT_EQ(at_start.size(), 2);
  EXPECT_EQ(at_start[0], Move::kRight);
  EXPECT_EQ(at_start[1], Move::kLeft);
  const MoveList& no_reverse = maze.legal(978, Move::kLeft);  // entered moving LEFT
  ASSERT_EQ(no_reverse.size(), 1);
  EXPECT_EQ(no_reverse[0], Move::kLeft);
  EXPECT_EQ(maze.legal(978, Move::kNeutral).size(), 2);
  for (int j : maze.junctions()) {
    EXPECT_GE(maze.legal(j).size(), 3);
  }
}

TEST_F(MazeATest, GreedyMovesBreakTiesInDirectionOrder) {
  // from 498 (LEFT 497, RIGHT 499) towards a target straight below the middle, both
  // sides are equally far by symmetry only when the target is on the axis
  const int target = 978;
  const Move towards = maze.GreedyMove(498, target, Move::kNeutral, true);
  const int d_right = maze.distance(499, target), d_left = maze.distance(497, target);
  if (d_right == d_left) {
    EXPECT_EQ(towards, Move::kRight);
  } else
    EXPECT_EQ(towards, d_right < d_left ? Move::kRight : Move::kLeft);
  // never the reverse of the last move
  EXPECT_EQ(maze.GreedyMove(498, 497, Move::kRight, true), Move::kRight);
}

}  // namespace
}  // namespace ltt
