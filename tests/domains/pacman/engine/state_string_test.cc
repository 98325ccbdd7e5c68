// State strings: exact round trips, and malformed strings that name the bad field.
#include "ltt/domains/pacman/engine/state_string.h"

#include <gtest/gtest.h>

#include <fstream>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "reference.h"

namespace ltt {
namespace {

const std::string kInitial =
    "0,0,0,0,0,978,LEFT,1,false,1292,0,40,NEUTRAL,1292,0,60,NEUTRAL,1292,0,80,NEUTRAL,1292,0,"
    "100,NEUTRAL," +
    std::string(220, '1') + ",1111,-1";

TEST(StateStringTest, InitialStateMatchesTheReferenceForm) {
  const Game game(Maze::A());
  EXPECT_EQ(FormatState(game.maze(), game.NewGame()), kInitial);
  EXPECT_EQ(ParseState(game.maze(), kInitial), game.NewGame());
}

TEST(StateStringTest, RoundTripAlongRandomGames) {
  const Game game(Maze::A());
  StandardGhosts ghosts;
  RandomLegalPacman pacman;
  for (std::uint64_t g = 0; g < 5; ++g) {
    const GameSeeds seeds = GameSeeds::For(11, g);
    Rng engine(seeds.engine), ghost_rng(seeds.ghosts), pac_rng(seeds.pacman);
    GameState s = game.NewGame();
    while (!s.game_over) {
      const std::string text = FormatState(game.maze(), s);
      GameState back = ParseState(game.maze(), text);
      back.game_over = s.game_over;
      ASSERT_EQ(back, s) << text;
      ASSERT_EQ(FormatState(game.maze(), back), text);
      game.Step(s, pacman.Decide(game, s, pac_rng), ghosts.Decide(game, s, ghost_rng), engine);
    }
  }
}

TEST(StateStringTest, RoundTripOfEveryReferenceState) {
  const Maze& maze = *Maze::A();
  std::ifstream in(testing::ReferenceFile("feature-vectors-full.txt"));
  ASSERT_TRUE(in);
  int states = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("STATE ", 0) != 0) continue;
    const std::string text = line.substr(6);
    EXPECT_EQ(FormatState(maze, ParseState(maze, text)), text);
    ++states;
  }
  EXPECT_GT(states, 200);
}

std::string StateErrorOf(const std::string& text) {
  try {
    ParseState(*Maze::A(), text);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(StateStringTest, MalformedStringsNameTheField) {
  EXPECT_EQ(StateErrorOf("0,0,0"), "state string: 3 comma-separated fields, expected 28");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "978,LEFT", "978,SIDEWAYS")),
            "state string field 7 (Pac-Man last move): 'SIDEWAYS': expected one of UP, "
            "RIGHT, DOWN, LEFT, NEUTRAL");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "978,", "97x,")),
            "state string field 6 (Pac-Man node): '97x': expected an integer in 0..1292");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "978,", "5000,")),
            "state string field 6 (Pac-Man node): '5000': expected an integer in 0..1292");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "false", "maybe")),
            "state string field 9 (extra-life flag): 'maybe': expected true or false");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, ",1111,", ",111,")),
            "state string field 27 (power pills): '111': expected 4 characters of 0 or 1 (got 3)");
  EXPECT_NE(StateErrorOf(Replace(kInitial, "1292,0,60", "1292,-3,60")).find("PINKY edible time"),
            std::string::npos);
  EXPECT_NE(StateErrorOf(Replace(kInitial, "1292,0,40", "17,0,40")).find("BLINKY node"),
            std::string::npos);
  std::string pills = kInitial;
  pills[pills.find(std::string(220, '1')) + 5] = '2';
  EXPECT_NE(StateErrorOf(pills).find("field 26 (pills)"), std::string::npos);
}

// Strings whose fields parse but describe a state the game never makes and the engine cannot
// step: each is refused naming the field and its value. (A ghost on the lair with lair time 0
// was stepped off the lair, which has no neighbours, onto node -1.)
TEST(StateStringTest, StatesTheEngineCannotStepNameTheField) {
  const Maze& maze = *Maze::A();
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "1292,0,40,", "1292,0,0,")),
            "state string field 12 (BLINKY lair time): '0': expected a lair time above 0 while the "
            "ghost is on the lair node 1292 (a ghost leaves the lair when its time reaches 0)");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "1292,0,60,", "1292,5,60,")),
            "state string field 15 (PINKY edible time): '5': expected 0 while the ghost is in "
            "the lair (lair time above 0)");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "1292,0,80,NEUTRAL", "1292,0,80,UP")),
            "state string field 21 (INKY last move): 'UP': expected NEUTRAL while the ghost is in "
            "the lair (lair time above 0)");
  const std::string start = std::to_string(maze.ghost_start());
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "1292,0,100,NEUTRAL", "978,0,0,NEUTRAL")),
            "state string field 25 (SUE last move): 'NEUTRAL': expected a direction: NEUTRAL only "
            "on the ghost start " +
                start + ", where a ghost leaves the lair (this ghost is on node 978)");
  EXPECT_NO_THROW(
      ParseState(maze, Replace(kInitial, "1292,0,100,NEUTRAL", start + ",0,0,NEUTRAL")));
  // a last move the ghost cannot have arrived by: a power pill would reverse it off the maze
  int node = -1;
  Move move = Move::kNeutral;
  for (int n = 0; n < maze.num_nodes() && node < 0; ++n)
    for (Move d : kDirections)
      if (n != maze.lair() && maze.neighbour(n, d) == kNoNode) {
        node = n;
        move = Opposite(d);
        break;
      }
  ASSERT_GE(node, 0);
  const std::string ghost = std::to_string(node) + ",0,0," + std::string(MoveName(move));
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "1292,0,40,NEUTRAL", ghost)),
            "state string field 13 (BLINKY last move): '" + std::string(MoveName(move)) +
                "': expected a move the ghost can have arrived on node " + std::to_string(node) +
                " by (no node lies " + std::string(MoveName(Opposite(move))) + " of it)");
  // bounded before it is split into fields; long values are quoted shortened
  EXPECT_EQ(StateErrorOf(std::string(100000, ',')),
            "state string: 100000 characters, more than the 560 of the longest state of this "
            "maze");
  EXPECT_EQ(StateErrorOf(Replace(kInitial, "978,", std::string(200, '9') + ",")),
            "state string field 6 (Pac-Man node): '" + std::string(40, '9') +
                "…': expected an integer in 0..1292");
}

}  // namespace
}  // namespace ltt
