// The maze loader: a tiny maze parses into the expected graph; bad files are rejected
// with file:line:col and what is wrong.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {
namespace {

constexpr const char* kTiny =
    "# a comment\n"
    "@name tiny\n"
    "#######\n"
    "#P_._G#\n"
    "#_#_#o#\n"
    "#_____#\n"
    "#######\n"
    "L######\n";

std::string ErrorOf(const std::string& text) {
  try {
    Maze::Parse(text, "bad.maze");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(MazeTextTest, TinyMazeGraph) {
  const auto maze = Maze::Parse(kTiny, "tiny.maze");
  EXPECT_EQ(maze->name(), "tiny");
  // row 1: 0..4, row 2: 5 6 7, row 3: 8..12, lair 13
  EXPECT_EQ(maze->num_nodes(), 14);
  EXPECT_EQ(maze->pacman_start(), 0);
  EXPECT_EQ(maze->ghost_start(), 4);
  EXPECT_EQ(maze->lair(), 13);
  EXPECT_EQ(maze->num_pills(), 1);
  EXPECT_EQ(maze->pill_node(0), 2);
  EXPECT_EQ(maze->power_pill_node(0), 7);
  EXPECT_EQ(maze->neighbour(0, Move::kRight), 1);
  EXPECT_EQ(maze->neighbour(0, Move::kDown), 5);
  EXPECT_EQ(maze->neighbour(2, Move::kDown), 6);
  EXPECT_TRUE(maze->is_junction(2));
  EXPECT_TRUE(maze->is_junction(10));
  EXPECT_EQ(maze->junctions().size(), 2u);
  EXPECT_TRUE(maze->legal(13).empty());
  EXPECT_EQ(maze->distance(0, 12), 6);
}

TEST(MazeTextTest, TunnelRowsWrap) {
  const auto maze = Maze::Parse(
      "#####\n"
      "#P_G#\n"
      "#_#_#\n"
      "_____\n"
      "#_#_#\n"
      "#___#\n"
      "L####\n",
      "wrap.maze");
  const int left_end = maze->NodeAt(0, 3), right_end = maze->NodeAt(4, 3);
  EXPECT_EQ(maze->neighbour(left_end, Move::kLeft), right_end);
  EXPECT_EQ(maze->neighbour(right_end, Move::kRight), left_end);
  EXPECT_EQ(maze->neighbour(maze->NodeAt(1, 1), Move::kLeft), kNoNode);  // not a wrapping row
}

TEST(MazeTextTest, UnknownCharacter) {
  EXPECT_EQ(ErrorOf("#######\n#P_x_G#\n#_____#\n#######\nL######\n"),
            "bad.maze:2:4: unknown character 'x' (expected one of # _ . o P G L)");
}

TEST(MazeTextTest, RaggedRow) {
  EXPECT_EQ(ErrorOf("#######\n#P___G#\n#_____##\n#######\nL######\n"),
            "bad.maze:3:8: row has 8 cells, expected 7 (the width of the first row)");
}

TEST(MazeTextTest, MissingStartGhostStartOrLair) {
  EXPECT_EQ(ErrorOf("#######\n#____G#\n#_____#\n#######\nL######\n"),
            "bad.maze:1:1: no Pac-Man start 'P' in the grid");
  EXPECT_EQ(ErrorOf("#######\n#P____#\n#_____#\n#######\nL######\n"),
            "bad.maze:1:1: no ghost start 'G' in the grid");
  EXPECT_EQ(ErrorOf("#######\n#P___G#\n#_____#\n#######\n#######\n"),
            "bad.maze:1:1: no ghost lair 'L' in the grid");
}

TEST(MazeTextTest, DuplicateStart) {
  EXPECT_EQ(ErrorOf("#######\n#P__PG#\n#_____#\n#######\nL######\n"),
            "bad.maze:2:5: second Pac-Man start 'P' (a maze has one)");
}

TEST(MazeTextTest, UnreachableCorridorCell) {
  EXPECT_EQ(ErrorOf("#######\n#P___G#\n#_____#\n#######\n#_#####\nL######\n"),
            "bad.maze:5:2: corridor cell not reachable from the Pac-Man start");
}

TEST(MazeTextTest, BadDirectives) {
  EXPECT_EQ(ErrorOf("@colour red\n#######\n#P_._G#\n#_#_#o#\n#_____#\n#######\nL######\n"),
            "bad.maze:1:2: unknown directive 'colour' (expected name or junction-path)");
  EXPECT_EQ(
      ErrorOf("@junction-path 1 UP 2 5\n#######\n#P_._G#\n#_#_#o#\n#_____#\n#######\nL######\n"),
      "bad.maze:1:1: junction-path: 1 is not a junction node");
}

TEST(MazeTextTest, TooManyJunctions) {
  // an open 24 x 24 field: its junction tables would take minutes and gigabytes to build
  std::string text = "P" + std::string(23, '_') + "\n";
  for (int r = 1; r < 23; ++r) text += "#" + std::string(23, '_') + "\n";
  text += "#G" + std::string(21, '_') + "L\n";
  EXPECT_NE(ErrorOf(text).find("junctions (cells with three or four neighbours), at most 500"),
            std::string::npos)
      << ErrorOf(text);
}

TEST(MazeTextTest, EmptyFileAndMissingFile) {
  EXPECT_EQ(ErrorOf("# only a comment\n"), "bad.maze:1:1: no grid rows");
  try {
    Maze::LoadFile("/nonexistent/ltt.maze");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/ltt.maze: cannot open maze file");
  }
}

}  // namespace
}  // namespace ltt
