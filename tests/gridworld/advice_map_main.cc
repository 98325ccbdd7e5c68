// Writes the gridworld advice maps: for each teacher spec, T teaching trials (budget B, E
// episodes) and the advised cells summed over them. Files in the output folder:
//   advice_map.csv   teacher,row,col,kind,count (scripts/plot_gridworld.py draws it)
//   curves.csv       the mean learning curve of each teacher
//   advice_map.txt   the text heat maps and a summary table, also printed
// Usage: ltt_gridworld_advice_map --out DIR [--trials 30] [--episodes 200] [--budget 50]
//        [--teacher SPEC ...]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/gridworld/advice_map_output.h"

namespace {

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw ltt::Error("cannot write " + path.string());
}

std::string SummaryTable(const std::vector<ltt::AdviceMapResult>& results,
                         const ltt::AdviceMapSetup& setup) {
  using L = ltt::GridworldLayout;
  std::string out = fmt::format(
      "{} trials per teacher, budget {}, {} training episodes, greedy evaluation of {} games "
      "every {} episodes, slip {}; score = mean of a trial's evaluation points after "
      "training began (best possible about 75: 83 without slip)\n\n",
      setup.trials, setup.budget, setup.protocol.episodes, setup.protocol.eval_games,
      setup.protocol.eval_every, setup.slip);
  out += fmt::format("{:<18} {:>8} {:>8} {:>7} {:>8} {:>8} {:>8} {:>9} {:>9}\n", "teacher",
                     "advice/t", "score", "sd", "first", "train", "start", "dmg<=1", "goal<=1");
  for (const ltt::AdviceMapResult& r : results) {
    const ltt::Summary s = ltt::Summarize(r.trial_scores);
    const ltt::Summary train = ltt::Summarize(r.trial_training_scores);
    const double first = r.mean_curve.size() > 1 ? r.mean_curve[1].mean_score : 0.0;
    const long at_start = r.counts[static_cast<std::size_t>(ltt::CellIndex(L::kStart))];
    const double start_share =
        r.advice_used == 0 ? 0.0
                           : static_cast<double>(at_start) / static_cast<double>(r.advice_used);
    out += fmt::format(
        "{:<18} {:>8.1f} {:>8.2f} {:>7.2f} {:>8.2f} {:>8.2f} {:>7.0f}% {:>8.0f}% {:>8.0f}%\n",
        r.teacher, static_cast<double>(r.advice_used) / r.trials, s.mean, s.sd, first, train.mean,
        100.0 * start_share, 100.0 * ltt::ShareNear(r.counts, L::kDamage, 1),
        100.0 * ltt::ShareNear(r.counts, L::kGoal, 1));
  }
  out +=
      "\nadvice/t: advice used per trial; sd: of the trial scores; first: mean greedy score "
      "after the first evaluation block; train: mean training-episode score; start, dmg<=1, "
      "goal<=1: share of the advice at the start, within one step of the damaging cell, "
      "within one step of the goal\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where teachers spend their advice in the gridworld"};
  std::string out_dir;
  ltt::AdviceMapSetup setup;
  setup.trials = 30;
  std::vector<std::string> teachers = {"none", "early", "importance:t=20", "mistake:t=20"};
  app.add_option("--out", out_dir, "output folder (created)")->required();
  app.add_option("--trials", setup.trials, "teaching trials per teacher")
      ->check(CLI::PositiveNumber);
  app.add_option("--episodes", setup.protocol.episodes, "training episodes per trial")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget", setup.budget, "advice budget per trial")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--eval-every", setup.protocol.eval_every, "episodes between evaluations");
  app.add_option("--eval-games", setup.protocol.eval_games, "greedy games per evaluation");
  app.add_option("--seed", setup.seed, "root seed of the trials");
  app.add_option("--teacher", teachers,
                 "teacher specs (default: none early importance:t=20 mistake:t=20)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<ltt::AdviceMapResult> results;
    std::string maps;
    for (const std::string& spec : teachers) {
      results.push_back(ltt::RunAdviceMap(spec, setup));
      maps += ltt::AdviceMapText(results.back()) + "\n";
    }
    const std::string text = maps + SummaryTable(results, setup);
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path dir(out_dir);
    WriteFile(dir / "advice_map.csv", ltt::AdviceMapCsv(results));
    WriteFile(dir / "curves.csv", ltt::AdviceCurvesCsv(results));
    WriteFile(dir / "advice_map.txt", text);
    std::cout << text;
  } catch (const std::exception& e) {
    std::cerr << "ltt_gridworld_advice_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
