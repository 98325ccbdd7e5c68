// ltt replay: replay recorded trajectories and report the first divergence.
#include <iostream>

#include "commands.h"
#include "ltt/domains/pacman/engine/engine_replay.h"
#include "ltt/domains/pacman/learner_replay.h"
#include "usage_errors.h"

namespace ltt::cli {
namespace {

struct ReplayOptions {
  std::string engine;
  std::string learner;
};

int RunLearnerReplay(const std::string& path) {
  const Game game(Maze::A());
  const LearnerReplayResult r = ReplayLearner(game, ReadLearnerTrajectory(path), path);
  for (const std::string& m : r.mismatches) std::cout << m << "\n";
  if (!r.mismatches.empty()) {
    std::cout << r.mismatches.size() << " mismatches in " << r.steps << " steps\n";
    return kExitDifference;
  }
  std::cout << r.steps << " steps matched (" << r.weight_checks << " weight checks)\n";
  return 0;
}

int RunReplay(const ReplayOptions& o) {
  if (!o.learner.empty()) return RunLearnerReplay(o.learner);
  const Game game(Maze::A());
  const auto runs = ReadEngineTrajectories(o.engine);
  const EngineReplayResult result = ReplayEngine(game, runs);
  if (result.mismatch) {
    const ReplayMismatch& m = *result.mismatch;
    std::cout << o.engine << ":" << m.line << ": mismatch in '" << m.trajectory << "' at step "
              << m.step << " (after " << result.steps_matched << " matched steps)\n"
              << "expected " << m.expected << " game_over=" << m.expected_game_over << "\n"
              << "actual   " << m.actual << " game_over=" << m.actual_game_over << "\n";
    return kExitDifference;
  }
  std::cout << result.steps_matched << " steps matched\n";
  return 0;
}

}  // namespace

void AddReplay(CLI::App& app) {
  auto opts = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "Replay recorded reference trajectories exactly");
  cmd->add_option("--engine", opts->engine, "Engine trajectory file (TRAJECTORY/START/STEP/END)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--learner", opts->learner,
                  "Learner trajectory file (engine + features + learner)")
      ->check(CLI::ExistingFile)
      ->excludes("--engine");
  cmd->callback([opts, cmd] {
    if (opts->engine.empty() && opts->learner.empty())
      throw CLI::RequiredError("--engine or --learner");
    ExitCode() = RunReplay(*opts);
    (void)cmd;
  });
}

}  // namespace ltt::cli
