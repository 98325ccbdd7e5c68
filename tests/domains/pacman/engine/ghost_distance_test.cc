// Shortest paths, the ghost distance g(a, b, L) and the junction table against the
// reference recordings (tests/data/reference).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "ltt/domains/pacman/engine/maze.h"
#include "reference.h"

namespace ltt {
namespace {

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(GhostDistanceTest, EveryReferenceQuery) {
  const Maze& maze = *Maze::A();
  const auto rows = ReadCsv(testing::ReferenceFile("ghost-distances-maze-a.csv"));
  ASSERT_EQ(rows.size(), 3155u);
  int deviating = 0;
  for (const auto& r : rows) {
    const int from = std::stoi(r[0]), to = std::stoi(r[2]);
    const Move last = *ParseMove(r[1]);
    EXPECT_EQ(maze.ghost_distance(from, to, last), std::stoi(r[3]))
        << from << " " << r[1] << " " << to;
    EXPECT_EQ(maze.distance(from, to), std::stoi(r[5])) << from << " " << to;
    deviating += std::stoi(r[3]) != std::stoi(r[4]);
  }
  EXPECT_GE(deviating, 400);  // the file deliberately holds deviating triples
}

TEST(GhostDistanceTest, JunctionTableMatchesReference) {
  const Maze& maze = *Maze::A();
  const auto rows = ReadCsv(testing::ReferenceFile("junction-paths-maze-a.csv"));
  ASSERT_EQ(rows.size(), 4560u);
  for (const auto& r : rows) {
    const int j = std::stoi(r[0]), k = std::stoi(r[2]);
    const Move m = *ParseMove(r[1]);
    EXPECT_EQ(maze.junction_distance(j, m, k), std::stoi(r[3])) << j << " " << r[1] << " " << k;
    EXPECT_EQ(maze.exact_junction_distance(j, m, k), std::stoi(r[4]))
        << j << " " << r[1] << " " << k;
  }
}

TEST(GhostDistanceTest, SixInexactReferenceEntriesAreKept) {
  const Maze& maze = *Maze::A();
  struct Entry {
    int j;
    Move m;
    int k, reference, exact;
  };
  const Entry entries[] = {{348, Move::kUp, 348, 104, 96},    {399, Move::kUp, 399, 104, 96},
                           {691, Move::kDown, 691, 120, 96},  {691, Move::kDown, 753, 132, 121},
                           {753, Move::kDown, 691, 132, 121}, {753, Move::kDown, 753, 120, 96}};
  for (const Entry& e : entries) {
    EXPECT_EQ(maze.junction_distance(e.j, e.m, e.k), e.reference);
    EXPECT_EQ(maze.exact_junction_distance(e.j, e.m, e.k), e.exact);
  }
}

TEST(GhostDistanceTest, BasicProperties) {
  const Maze& maze = *Maze::A();
  EXPECT_EQ(maze.ghost_distance(498, 498, Move::kNeutral), 0);
  EXPECT_EQ(maze.ghost_distance(1292, 978, Move::kNeutral), 0);  // the lair has no neighbours
  // a ghost just out of the lair is assumed to go RIGHT, its first legal move
  EXPECT_EQ(maze.ghost_distance(498, 499, Move::kNeutral), 1);
  // never shorter than the shortest path
  for (int a = 0; a < 1292; a += 37)
    for (int b = 0; b < 1292; b += 41)
      for (Move last : kDirections)
        if (maze.neighbour(a, Opposite(last)) != kNoNode || maze.is_junction(a)) {
          EXPECT_GE(maze.ghost_distance(a, b, last), maze.distance(a, b));
        }
}

}  // namespace
}  // namespace ltt
