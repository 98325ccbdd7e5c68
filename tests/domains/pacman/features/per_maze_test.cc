// The per-maze table cache: one table per maze, shared by every caller and thread, and a
// fresh one for a new maze even where an old one lived.
#include "ltt/domains/pacman/features/per_maze.h"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "ltt/domains/pacman/features/corridor_map.h"

namespace ltt {
namespace {

constexpr const char* kTinyMaze =
    "@name tiny\n"
    "#######\n"
    "#P_._G#\n"
    "#_#_#o#\n"
    "#_____#\n"
    "#######\n"
    "L######\n";

TEST(PerMazeTest, OneTablePerMaze) {
  const auto a = Maze::A();
  const auto tiny = Maze::Parse(kTinyMaze, "tiny.maze");
  const auto first = PerMaze<CorridorMap>(a);
  EXPECT_EQ(PerMaze<CorridorMap>(a), first);
  EXPECT_NE(PerMaze<CorridorMap>(tiny), first);
  EXPECT_EQ(PerMaze<CorridorMap>(tiny), PerMaze<CorridorMap>(tiny));
}

TEST(PerMazeTest, ANewMazeGetsItsOwnTable) {
  auto maze = Maze::Parse(kTinyMaze, "tiny.maze");
  std::weak_ptr<const CorridorMap> old = PerMaze<CorridorMap>(maze);
  maze = Maze::Parse(kTinyMaze, "tiny.maze");  // the old maze dies, maybe at the same address
  const auto fresh = PerMaze<CorridorMap>(maze);
  EXPECT_TRUE(old.expired());  // dropped with its maze
  EXPECT_EQ(PerMaze<CorridorMap>(maze), fresh);
}

TEST(PerMazeTest, ThreadsShareOneTable) {
  const auto maze = Maze::Parse(kTinyMaze, "tiny.maze");
  std::vector<std::shared_ptr<const CorridorMap>> seen(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] { seen[t] = PerMaze<CorridorMap>(maze); });
  for (std::thread& t : threads) t.join();
  for (const auto& s : seen) EXPECT_EQ(s, seen.front());
}

}  // namespace
}  // namespace ltt
