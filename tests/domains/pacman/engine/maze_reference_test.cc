// The built-in maze A against the reference framework's own graph file, node by node.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "ltt/domains/pacman/engine/maze.h"
#include "reference.h"

namespace ltt {
namespace {

TEST(MazeReferenceTest, IdenticalToReferenceGraph) {
  LTT_REQUIRE_FRAMEWORK();
  std::ifstream in(testing::FrameworkFile("a.txt"));
  ASSERT_TRUE(in);
  const Maze& maze = *Maze::A();
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  std::string name;
  int start, lair, ghost_start, nodes, pills, powers, junctions;
  header >> name >> start >> lair >> ghost_start >> nodes >> pills >> powers >> junctions;
  EXPECT_EQ(start, maze.pacman_start());
  EXPECT_EQ(lair, maze.lair());
  EXPECT_EQ(ghost_start, maze.ghost_start());
  EXPECT_EQ(nodes, maze.num_nodes());
  EXPECT_EQ(pills, maze.num_pills());
  EXPECT_EQ(powers, maze.num_power_pills());
  EXPECT_EQ(junctions, static_cast<int>(maze.junctions().size()));
  int count = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream row(line);
    int index, x, y, up, right, down, left, pill, power;
    row >> index >> x >> y >> up >> right >> down >> left >> pill >> power;
    ASSERT_LT(index, maze.num_nodes());
    EXPECT_EQ(maze.x(index), x) << "node " << index;
    EXPECT_EQ(maze.y(index), y) << "node " << index;
    EXPECT_EQ(maze.neighbour(index, Move::kUp), up) << "node " << index;
    EXPECT_EQ(maze.neighbour(index, Move::kRight), right) << "node " << index;
    EXPECT_EQ(maze.neighbour(index, Move::kDown), down) << "node " << index;
    EXPECT_EQ(maze.neighbour(index, Move::kLeft), left) << "node " << index;
    EXPECT_EQ(maze.pill_index(index), pill) << "node " << index;
    EXPECT_EQ(maze.power_pill_index(index), power) << "node " << index;
    ++count;
  }
  EXPECT_EQ(count, 1293);
}

}  // namespace
}  // namespace ltt
