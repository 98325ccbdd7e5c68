// ltt inspect: draw a state given as a reference state string and list its legal moves.
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "commands.h"
#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/engine/render.h"
#include "ltt/domains/pacman/engine/state_string.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"
#include "ltt/learn/linear_q.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"

namespace ltt::cli {
namespace {

struct InspectOptions {
  std::string state;
  std::string policy;
  bool json = false;
};

void RunInspect(const InspectOptions& o) {
  const Game game(Maze::A());
  const Maze& maze = game.maze();
  const GameState s = ParseState(maze, o.state);
  const MoveList& legal = game.LegalMoves(s);
  // per move: both feature vectors, and the policy's Q (over its own feature set)
  DepthFeatures depth(game.maze_ptr());
  CustomFeatures custom(game.maze_ptr());
  std::optional<Policy> policy;
  LinearQ q;
  if (!o.policy.empty()) {
    policy = ReadPolicy(o.policy, {}, FileDomains());
    // the state is Pac-Man's: another domain's policy would read past its features
    CheckPolicyFits(*MakeDomain("pacman"), *policy, o.policy);
    q = LinearQ(static_cast<int>(policy->weights.size()));
    q.SetWeights(policy->bias, policy->weights);
  }
  struct MoveFacts {
    Move move;
    std::vector<double> depth, custom;
    std::optional<double> q;
  };
  std::vector<MoveFacts> moves;
  for (Move m : legal) {
    MoveFacts f{m, std::vector<double>(16), std::vector<double>(7), std::nullopt};
    depth.Extract(s, m, f.depth);
    custom.Extract(s, m, f.custom);
    if (policy) f.q = q.Value(policy->features == "depth" ? f.depth : f.custom);
    moves.push_back(std::move(f));
  }
  static const char* const kGhostNames[kNumGhosts] = {"BLINKY", "PINKY", "INKY", "SUE"};
  if (o.json) {
    nlohmann::json j;
    j["legal"] = nlohmann::json::array();
    for (Move m : legal) j["legal"].push_back(MoveName(m));
    for (int i = 0; i < depth.size(); ++i)
      j["feature_names"]["depth"].push_back(depth.FeatureName(i));
    for (int i = 0; i < custom.size(); ++i)
      j["feature_names"]["custom"].push_back(custom.FeatureName(i));
    j["pacman"] = {{"node", s.pacman_node},
                   {"x", maze.x(s.pacman_node)},
                   {"y", maze.y(s.pacman_node)},
                   {"last_move", MoveName(s.pacman_last_move)}};
    j["moves"] = nlohmann::json::array();
    for (const MoveFacts& f : moves) {
      nlohmann::json m = {{"move", MoveName(f.move)}, {"depth", f.depth}, {"custom", f.custom}};
      m["q"] = f.q ? nlohmann::json(*f.q) : nlohmann::json(nullptr);
      j["moves"].push_back(m);
    }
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
  std::cout << "time " << s.total_time << "  score " << s.score << "  pills left " << s.pills_left()
            << "  power pills left " << s.power_pills_left() << "\n";
  std::cout << "Ms. Pac-Man (M) on node " << s.pacman_node << " (x " << maze.x(s.pacman_node)
            << ", y " << maze.y(s.pacman_node) << "), last move " << MoveName(s.pacman_last_move)
            << "\n";
  for (int g = 0; g < kNumGhosts; ++g) {
    const GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    std::cout << kGhostNames[g] << " ("
              << "BPIS"[g] << ") node " << ghost.node << ", last move "
              << MoveName(ghost.last_move);
    if (ghost.in_lair()) std::cout << ", in the lair for " << ghost.lair_time << " more steps";
    if (ghost.edible()) std::cout << ", edible for " << ghost.edible_time << " steps";
    std::cout << "\n";
  }
  std::cout << "legal moves:";
  for (Move m : legal) std::cout << " " << MoveName(m);
  std::cout << "\n";
  for (const MoveFacts& f : moves) {
    std::cout << "  " << MoveName(f.move) << "\n    depth ";
    for (std::size_t i = 0; i < f.depth.size(); ++i)
      std::cout << " " << depth.FeatureName(static_cast<int>(i)) << "=" << f.depth[i];
    std::cout << "\n    custom";
    for (std::size_t i = 0; i < f.custom.size(); ++i)
      std::cout << " " << custom.FeatureName(static_cast<int>(i)) << "=" << f.custom[i];
    if (f.q) std::cout << "\n    q " << *f.q;
    std::cout << "\n";
  }
}

}  // namespace

void AddInspect(CLI::App& app) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Draw a game state and list its legal moves");
  cmd->add_option("--state", opts->state, "Reference state string (28 comma-separated fields)")
      ->required();
  cmd->add_option("--policy", opts->policy, "Also give each move's Q under this policy")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts] { RunInspect(*opts); });
}

}  // namespace ltt::cli
