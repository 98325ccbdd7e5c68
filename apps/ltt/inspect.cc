// ltt inspect: draw a state given as a reference state string and list its legal moves.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ltt/game/game.h"
#include "ltt/game/render.h"
#include "ltt/game/state_string.h"

namespace ltt::cli {
namespace {

struct InspectOptions {
  std::string state;
  bool json = false;
};

void RunInspect(const InspectOptions& o) {
  const Game game(Maze::A());
  const Maze& maze = game.maze();
  const GameState s = ParseState(maze, o.state);
  const MoveList& legal = game.LegalMoves(s);
  static const char* const kGhostNames[kNumGhosts] = {"BLINKY", "PINKY", "INKY", "SUE"};
  if (o.json) {
    nlohmann::json j;
    j["legal"] = nlohmann::json::array();
    for (Move m : legal) j["legal"].push_back(MoveName(m));
    j["pacman"] = {{"node", s.pacman_node}, {"x", maze.x(s.pacman_node)},
                   {"y", maze.y(s.pacman_node)}, {"last_move", MoveName(s.pacman_last_move)}};
    j["score"] = s.score;
    j["time"] = s.total_time;
    j["pills_left"] = s.pills_left();
    j["power_pills_left"] = s.power_pills_left();
    j["ghosts"] = nlohmann::json::array();
    for (int g = 0; g < kNumGhosts; ++g) {
      const GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
      j["ghosts"].push_back({{"name", kGhostNames[g]},
                             {"node", ghost.node},
                             {"edible_time", ghost.edible_time},
                             {"lair_time", ghost.lair_time},
                             {"last_move", MoveName(ghost.last_move)},
                             {"distance", maze.distance(s.pacman_node, ghost.node)}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << DrawState(maze, s);
  std::cout << "time " << s.total_time << "  score " << s.score << "  pills left "
            << s.pills_left() << "  power pills left " << s.power_pills_left() << "\n";
  std::cout << "Ms. Pac-Man (M) on node " << s.pacman_node << " (x " << maze.x(s.pacman_node)
            << ", y " << maze.y(s.pacman_node) << "), last move " << MoveName(s.pacman_last_move)
            << "\n";
  for (int g = 0; g < kNumGhosts; ++g) {
    const GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    std::cout << kGhostNames[g] << " (" << "BPIS"[g] << ") node " << ghost.node << ", last move "
              << MoveName(ghost.last_move);
    if (ghost.in_lair()) std::cout << ", in the lair for " << ghost.lair_time << " more steps";
    if (ghost.edible()) std::cout << ", edible for " << ghost.edible_time << " steps";
    std::cout << "\n";
  }
  std::cout << "legal moves:";
  for (Move m : legal) std::cout << " " << MoveName(m);
  std::cout << "\n";
}

}  // namespace

void AddInspect(CLI::App& app) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Draw a game state and list its legal moves");
  cmd->add_option("--state", opts->state, "Reference state string (28 comma-separated fields)")
      ->required();
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts] { RunInspect(*opts); });
}

}  // namespace ltt::cli
