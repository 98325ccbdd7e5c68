#include "play/game_record.h"

#include <sstream>

#include "ltt/core/error.h"
#include "ltt/store/summaries.h"

namespace ltt::play {

TrialRecord ToTrialRecord(const GameRecord& g, int trial) {
  TrialRecord r;
  r.arm = g.condition;
  r.trial = trial;
  r.seed = g.seed;
  r.failed = !g.complete;
  if (!g.complete)
    r.error = "game abandoned after " + std::to_string(g.length) + " steps: " + g.ending;
  // one "evaluation point" and one "episode": the game itself, so the curve-based numbers
  // of stats and export (AUC, curves.csv, episodes.csv) hold the game's score
  r.curve.push_back({1, static_cast<double>(g.score), 0.0, g.hints});
  r.episodes.push_back({0, static_cast<double>(g.score), g.length, g.hints});
  const bool budget_spent = g.budget > 0 && g.hints >= g.budget;
  TrialSummary summary;
  summary.panel = "play";
  summary.student = g.student;
  summary.teacher = g.teacher;
  summary.average_score = g.score;
  summary.mean_training_score = g.score;
  summary.advice_used = g.hints;
  if (budget_spent) summary.budget_finish_episode = 0;
  GameFields& game = summary.game.emplace();
  game.mode = g.mode;
  game.player = g.player;
  game.rules = g.rules;
  game.score = g.score;
  game.length = g.length;
  game.budget = g.budget;
  game.hints_followed = g.hints_followed;
  game.ending = g.ending;
  game.step_ms = g.step_ms;
  r.summary = summary.ToJson();
  r.seconds = g.seconds;
  return r;
}

std::string StepsArtifactName(const std::string& arm, int trial) {
  return kStepsArtifactPrefix + arm + "/" + std::to_string(trial);
}

std::string StepsText(const GameRecord& g) {
  std::string out = "step\tkey\tmove\thint\tfollowed\tstate\n";
  out.reserve(out.size() + g.steps.size() * 400);
  for (const StepRecord& s : g.steps) {
    out += std::to_string(s.step);
    out += '\t';
    out += MoveName(s.key);
    out += '\t';
    out += MoveName(s.move);
    out += '\t';
    out += s.hint ? std::string(MoveName(*s.hint)) : "-";
    out += '\t';
    out += s.hint ? (s.followed ? "1" : "0") : "-";
    out += '\t';
    out += s.state;
    out += '\n';
  }
  return out;
}

std::vector<StepRecord> ParseStepsText(const std::string& text) {
  std::vector<StepRecord> steps;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("step\t", 0) != 0)
    throw Error("steps text: no header line");
  for (int n = 2; std::getline(in, line); ++n) {
    std::vector<std::string> f;
    std::size_t start = 0;
    for (int k = 0; k < 5; ++k) {
      const std::size_t tab = line.find('\t', start);
      if (tab == std::string::npos)
        throw Error("steps text line " + std::to_string(n) + ": expected 6 tab-separated fields");
      f.push_back(line.substr(start, tab - start));
      start = tab + 1;
    }
    f.push_back(line.substr(start));
    StepRecord s;
    s.step = std::stoi(f[0]);
    const auto key = ParseMove(f[1]), move = ParseMove(f[2]);
    if (!key || !move) throw Error("steps text line " + std::to_string(n) + ": bad move name");
    s.key = *key;
    s.move = *move;
    if (f[3] != "-") {
      const auto hint = ParseMove(f[3]);
      if (!hint) throw Error("steps text line " + std::to_string(n) + ": bad hint '" + f[3] + "'");
      s.hint = *hint;
      s.followed = f[4] == "1";
    }
    s.state = f[5];
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace ltt::play
