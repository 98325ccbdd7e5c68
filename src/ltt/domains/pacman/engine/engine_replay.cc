#include "ltt/domains/pacman/engine/engine_replay.h"

#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/engine/state_string.h"

namespace ltt {
namespace {

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw Error(path + ":" + std::to_string(line) + ": " + what);
}

Move ParseCommand(const std::string& path, int line, const std::string& word) {
  if (word == "-") return Move::kNeutral;
  const auto m = ParseMove(word);
  if (!m) Fail(path, line, "'" + Shorten(word) + "' is not a move name");
  return *m;
}

}  // namespace

std::vector<EngineTrajectory> ReadEngineTrajectories(const std::string& path) {
  // read whole, bounded: a device or a huge file is refused rather than read until memory ends
  std::istringstream in(ReadTextFile(path, "trajectory file", kMaxTrajectoryBytes));
  std::vector<EngineTrajectory> runs;
  EngineTrajectory* open = nullptr;
  bool started = false;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "TRAJECTORY") {
      if (open) Fail(path, line_no, "TRAJECTORY before the previous one's END");
      runs.emplace_back();
      open = &runs.back();
      std::getline(words >> std::ws, open->title);
      started = false;
    } else if (keyword == "START") {
      if (!open || started) Fail(path, line_no, "START outside a TRAJECTORY or given twice");
      words >> open->start_state;
      if (open->start_state.empty()) Fail(path, line_no, "START without a state string");
      started = true;
    } else if (keyword == "STEP") {
      if (!open || !started) Fail(path, line_no, "STEP before START");
      EngineStep step;
      step.line = line_no;
      std::string pac, ghosts, over;
      if (!(words >> pac >> ghosts >> step.expected_state >> over))
        Fail(path, line_no, "expected 'STEP <pacman> <g;g;g;g> <state> <0|1>'");
      step.pacman = ParseCommand(path, line_no, pac);
      std::istringstream g(ghosts);
      std::string one;
      int k = 0;
      while (std::getline(g, one, ';')) {
        if (k >= kNumGhosts) Fail(path, line_no, "more than four ghost commands");
        step.ghosts[static_cast<std::size_t>(k++)] = ParseCommand(path, line_no, one);
      }
      if (k != kNumGhosts) Fail(path, line_no, "expected four ghost commands separated by ';'");
      if (over != "0" && over != "1")
        Fail(path, line_no, "game-over flag '" + Shorten(over) + "': expected 0 or 1");
      step.expected_game_over = over == "1";
      open->steps.push_back(std::move(step));
    } else if (keyword == "END") {
      if (!open) Fail(path, line_no, "END without TRAJECTORY");
      open = nullptr;
    } else {
      Fail(path, line_no,
           "unknown line '" + Shorten(keyword) + "' (expected TRAJECTORY, START, STEP or END)");
    }
  }
  if (open) Fail(path, line_no, "trajectory '" + open->title + "' has no END");
  return runs;
}

EngineReplayResult ReplayEngine(const Game& game, const std::vector<EngineTrajectory>& runs) {
  EngineReplayResult result;
  Rng unused_rng(0);  // the recordings never reach the engine's random fallback
  for (const EngineTrajectory& run : runs) {
    GameState state = ParseState(game.maze(), run.start_state);
    int index = 0;
    for (const EngineStep& step : run.steps) {
      ++index;
      game.Step(state, step.pacman, step.ghosts, unused_rng);
      const std::string actual = FormatState(game.maze(), state);
      if (actual != step.expected_state || state.game_over != step.expected_game_over) {
        result.mismatch = ReplayMismatch{run.title,           index,  step.line,
                                         step.expected_state, actual, step.expected_game_over,
                                         state.game_over};
        return result;
      }
      ++result.steps_matched;
    }
  }
  return result;
}

}  // namespace ltt
