// ltt simulate: play N games with a simple Pac-Man controller and summarise the scores.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "ltt/domains/pacman/engine/state_string.h"
#include "progress.h"
#include "seed_option.h"

namespace ltt::cli {
namespace {

struct SimulateOptions {
  std::string pacman = "first-legal";
  std::string ghosts = "standard";
  std::string rules = "paper";
  long games = 1000;
  std::uint64_t seed = 1;
  bool json = false;
  std::string dump_states;  // file for every decision state's state string, or empty
};

// At most this many games may be dumped: about 1,000 states of ~150 bytes each per game.
constexpr long kMostDumpedGames = 100;

void RunSimulate(const SimulateOptions& o) {
  const Game game(Maze::A(), Rules::Named(o.rules));
  const auto ghosts = MakeGhostController(o.ghosts);
  auto pacman = MakePacmanController(o.pacman);
  std::vector<double> scores, lengths;
  scores.reserve(static_cast<std::size_t>(std::min(o.games, 1L << 16)));
  long caught = 0, cleared = 0, time_limit = 0, steps = 0;
  Progress progress("simulate", o.games);
  const auto start = std::chrono::steady_clock::now();
  if (!o.dump_states.empty() && o.games > kMostDumpedGames)
    throw Error("--dump-states with --games " + std::to_string(o.games) + ": at most " +
                std::to_string(kMostDumpedGames) + " games can be dumped");
  std::string dumped;
  std::function<void(const GameState&)> dump;
  long game_index = 0;
  if (!o.dump_states.empty())
    dump = [&](const GameState& state) {
      dumped += std::to_string(game_index) + " " + std::to_string(state.total_time) + " " +
                FormatState(game.maze(), state) + "\n";
    };
  for (long g = 0; g < o.games; ++g) {
    game_index = g;
    const GameOutcome out = PlayGame(game, *ghosts, *pacman,
                                     GameSeeds::For(o.seed, static_cast<std::uint64_t>(g)), dump);
    scores.push_back(out.score);
    lengths.push_back(out.length);
    steps += out.length;
    caught += out.end == GameEnd::kCaught;
    cleared += out.end == GameEnd::kCleared;
    time_limit += out.end == GameEnd::kTimeLimit;
    progress.Update(g + 1);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.dump_states.empty())
    WriteTextFileAtomically(o.dump_states,
                            "# game step state: one line per decision; give the state to "
                            "ltt inspect --state\n" +
                                dumped,
                            "state dump");
  const Summary s = Summarize(scores);
  const Summary len = Summarize(lengths);
  // a run shorter than this is mostly start-up and clock noise: no speed is claimed for it
  constexpr double kShortestTimed = 0.1;
  const bool timed = seconds >= kShortestTimed;
  const double sps = timed ? static_cast<double>(steps) / seconds : 0.0;
  if (o.json) {
    nlohmann::json j = {
        {"games", o.games},
        {"pacman", o.pacman},
        {"ghosts", o.ghosts},
        {"rules", o.rules},
        {"seed", o.seed},
        {"mean_score", s.mean},
        {"sd_score", s.sd},
        {"median_score", s.median},
        {"min_score", s.min},
        {"max_score", s.max},
        {"mean_length", len.mean},
        {"steps", steps},
        {"steps_per_second", timed ? nlohmann::json(sps) : nlohmann::json(nullptr)},
        {"endings", {{"caught", caught}, {"cleared", cleared}, {"time_limit", time_limit}}}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("games         {}  (pacman {}, ghosts {}, rules {}, seed {})\n", o.games, o.pacman,
             o.ghosts, o.rules, o.seed);
  fmt::print("score         mean {:.2f}  sd {:.2f}  median {:.1f}  min {:.0f}  max {:.0f}\n",
             s.mean, s.sd, s.median, s.min, s.max);
  fmt::print("length        mean {:.1f} steps\n", len.mean);
  fmt::print("endings       caught {}  cleared {}  time limit {}\n", caught, cleared, time_limit);
  if (timed)
    fmt::print("speed         {:.0f} steps/s ({} steps in {:.3f} s)\n", sps, steps, seconds);
  else
    fmt::print("speed         too short to time ({} steps in {:.3f} s; more --games time it)\n",
               steps, seconds);
}

}  // namespace

void AddSimulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Play games with a simple Pac-Man controller");
  cmd->add_option("--pacman", opts->pacman, "Pac-Man controller")
      ->check(CLI::IsMember({"first-legal", "random-legal", "random-enum"}))
      ->capture_default_str();
  cmd->add_option("--ghosts", opts->ghosts, "Ghost controller")
      ->check(CLI::IsMember({"standard", "random"}))
      ->capture_default_str();
  cmd->add_option("--rules", opts->rules, "Rule preset")
      ->check(CLI::IsMember({"paper", "human-study"}))
      ->capture_default_str();
  // every game's score and length are kept for the median: 16 bytes a game, 160 MB at most
  cmd->add_option("--games", opts->games, "Number of games")
      ->check(CLI::Range(1L, 10000000L))
      ->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Root seed (game g uses streams derived from it)")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->add_option("--dump-states", opts->dump_states,
                  "Write every decision state (game, step, state string) to this file, for "
                  "ltt inspect --state; at most 100 games");
  cmd->callback([opts] { RunSimulate(*opts); });
}

}  // namespace ltt::cli
