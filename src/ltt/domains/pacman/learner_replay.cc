#include "ltt/domains/pacman/learner_replay.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/engine/ghosts.h"
#include "ltt/domains/pacman/engine/state_string.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"

namespace ltt {
namespace {

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw Error(path + ":" + std::to_string(line) + ": " + what);
}

Move MoveOrFail(const std::string& path, int line, const std::string& text) {
  if (text == "-") return Move::kNeutral;
  const auto m = ParseMove(text);
  if (!m) Fail(path, line, "'" + Shorten(text) + "' is not a move name");
  return *m;
}

// The whole of `text` as an int; the reference's numbers never need more.
int IntOrFail(const std::string& path, int line, const std::string& what, const std::string& text) {
  int out = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || ptr != end)
    Fail(path, line, what + " '" + Shorten(text) + "' is not an integer");
  return out;
}

std::vector<double> Weights(const std::string& path, int line, const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string cell; std::getline(in, cell, ',');) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || errno == ERANGE)
      Fail(path, line, "weight '" + Shorten(cell) + "' is not a number");
    out.push_back(v);
  }
  return out;
}

std::string Join(const std::vector<double>& w) {
  std::string s;
  char buf[40];
  for (double v : w) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    if (!s.empty()) s.push_back(',');
    s.append(buf);
  }
  return s;
}

}  // namespace

LearnerTrajectory ReadLearnerTrajectory(const std::string& path) {
  // read whole, bounded: a device or a huge file is refused rather than read until memory ends
  std::istringstream in(ReadTextFile(path, "learner trajectory file", kMaxTrajectoryBytes));
  LearnerTrajectory t;
  LearnerEpisode* open = nullptr;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "#") {
      for (std::string kv; words >> kv;) {
        if (kv.rfind("alg=", 0) == 0) t.algorithm = kv.substr(4);
        if (kv.rfind("features=", 0) == 0) t.features = kv.substr(9);
      }
    } else if (key == "EPISODE") {
      std::string number, what;
      words >> number >> what;
      const int k = IntOrFail(path, line_no, "episode number", number);
      if (what == "START") {
        if (open) Fail(path, line_no, "EPISODE START before the previous END");
        t.episodes.emplace_back();
        open = &t.episodes.back();
        open->index = k;
        words >> open->start_state;
      } else if (what == "END") {
        if (!open) Fail(path, line_no, "EPISODE END without START");
        open = nullptr;
      } else {
        Fail(path, line_no, "expected 'EPISODE k START <state>' or 'EPISODE k END'");
      }
    } else if (key == "STEP") {
      if (!open) Fail(path, line_no, "STEP outside an episode");
      LearnerStep s;
      s.line = line_no;
      std::string t_text;
      words >> t_text;
      s.t = IntOrFail(path, line_no, "step number", t_text);
      bool have_choice = false, have_taken = false, have_score = false, have_pac = false;
      for (std::string kv; words >> kv;) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos)
          Fail(path, line_no, "'" + Shorten(kv) + "': expected key=value");
        const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
        if (k == "choice")
          s.choice = MoveOrFail(path, line_no, v), have_choice = true;
        else if (k == "taken")
          s.taken = MoveOrFail(path, line_no, v), have_taken = true;
        else if (k == "override" && (v == "0" || v == "1"))
          s.override_flag = v == "1";
        else if (k == "override")
          Fail(path, line_no, "override '" + Shorten(v) + "': expected 0 or 1");
        else if (k == "score")
          s.score = IntOrFail(path, line_no, "score", v), have_score = true;
        else if (k == "pac")
          s.pacman = IntOrFail(path, line_no, "pac", v), have_pac = true;
        else if (k == "w")
          s.weights = Weights(path, line_no, v);
        else if (k == "ghosts") {
          std::istringstream g(v);
          std::size_t i = 0;
          for (std::string one; std::getline(g, one, ';') && i < kNumGhosts;)
            s.ghosts[i++] = MoveOrFail(path, line_no, one);
          if (i != kNumGhosts) Fail(path, line_no, "expected four ghost commands");
        } else {
          Fail(path, line_no, "unknown field '" + Shorten(k) + "'");
        }
      }
      if (!have_choice || !have_taken || !have_score || !have_pac)
        Fail(path, line_no, "STEP needs choice=, taken=, score= and pac=");
      open->steps.push_back(std::move(s));
    } else if (key == "FINAL") {
      std::string kv;
      words >> kv;
      if (kv.rfind("w=", 0) != 0) Fail(path, line_no, "expected 'FINAL w=...'");
      t.final_weights = Weights(path, line_no, kv.substr(2));
      t.final_line = line_no;
    } else {
      Fail(path, line_no, "unknown line '" + Shorten(key) + "'");
    }
  }
  if (open) Fail(path, line_no, "episode without END");
  if (t.algorithm.empty() || t.features.empty())
    Fail(path, 1, "missing '# alg=... features=...' header");
  return t;
}

LearnerReplayResult ReplayLearner(const Game& game_ref, const LearnerTrajectory& trajectory,
                                  const std::string& source) {
  // the recording's settings: zero weights, alpha 0.001, gamma 0.999, no exploration
  LearnerParams params = LearnerParams::Defaults(trajectory.algorithm);
  params.epsilon = 0.0;
  auto game = std::make_shared<const Game>(game_ref.maze_ptr(), game_ref.rules());
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {trajectory.features});
  auto learner = MakeLearner(trajectory.algorithm, env.ViewSize(0), params);
  Rng rng(0);
  Observation obs;
  LearnerReplayResult result;
  auto mismatch = [&](int line, const std::string& what) {
    result.mismatches.push_back(source + ":" + std::to_string(line) + ": " + what);
  };
  for (const LearnerEpisode& episode : trajectory.episodes) {
    env.ResetTo(ParseState(game->maze(), episode.start_state), 0);
    env.Observe(0, obs);
    learner->StartEpisode(obs, /*test=*/false, rng);
    int taken_so_far = 0;
    for (const LearnerStep& step : episode.steps) {
      // the learner has ended its episode: a step more would step a finished game
      if (env.terminal()) {
        mismatch(step.line,
                 "the recording goes on after the game ended (game over one step "
                 "earlier)");
        return result;
      }
      ++result.steps;
      const Observation& cur = learner->current();
      const Move choice = MoveFromIndex(cur.action(learner->chosen()));
      if (choice != step.choice)
        mismatch(step.line, "choice " + std::string(MoveName(choice)) + ", recorded " +
                                std::string(MoveName(step.choice)));
      // the recording's override rule, applied to our own choice
      int executed = learner->chosen();
      const bool overridden = taken_so_far % 5 == 4 && cur.num_actions() > 1;
      if (overridden) executed = (executed + 1) % cur.num_actions();
      if (overridden != step.override_flag)
        mismatch(step.line, std::string("override ") + (overridden ? "1" : "0") + ", recorded " +
                                (step.override_flag ? "1" : "0"));
      const int recorded = cur.IndexOf(Index(step.taken));
      if (recorded < 0) {
        mismatch(step.line,
                 "recorded move " + std::string(MoveName(step.taken)) + " is not legal here");
        return result;
      }
      if (recorded != executed)
        mismatch(step.line, "taken " + std::string(MoveName(MoveFromIndex(cur.action(executed)))) +
                                ", recorded " + std::string(MoveName(step.taken)));
      // stay on the recorded path whatever we chose, so later steps remain comparable
      if (recorded != learner->chosen()) learner->Override(recorded);
      const StepEvents ev = env.StepWith(step.taken, step.ghosts);
      ++taken_so_far;
      if (env.state().score != step.score || env.state().pacman_node != step.pacman) {
        mismatch(step.line, "engine: score " + std::to_string(env.state().score) + " pac " +
                                std::to_string(env.state().pacman_node) + ", recorded score " +
                                std::to_string(step.score) + " pac " + std::to_string(step.pacman));
        return result;
      }
      if (env.terminal()) {
        learner->AfterStep(ev.reward, nullptr, rng);
      } else {
        env.Observe(0, obs);
        learner->AfterStep(ev.reward, &obs, rng);
      }
      if (!step.weights.empty()) {
        ++result.weight_checks;
        const std::vector<double> w = learner->q().AllWeights();
        if (w != step.weights)
          mismatch(step.line, "weights " + Join(w) + ", recorded " + Join(step.weights));
      }
    }
    if (!env.terminal())
      mismatch(episode.steps.empty() ? 0 : episode.steps.back().line,
               "episode did not end where the recording ends");
  }
  if (!trajectory.final_weights.empty()) {
    ++result.weight_checks;
    const std::vector<double> w = learner->q().AllWeights();
    if (w != trajectory.final_weights)
      mismatch(trajectory.final_line,
               "final weights " + Join(w) + ", recorded " + Join(trajectory.final_weights));
  }
  return result;
}

}  // namespace ltt
