// Writes the gridworld advice maps: for each teacher spec, T teaching trials (budget B, E
// episodes) and the advised cells summed over them. Files in the output folder:
//   advice_map.csv   teacher,row,col,kind,count (scripts/plot_gridworld.py draws it)
//   curves.csv       the mean learning curve of each teacher
//   advice_map.txt   the text heat maps and a summary table, also printed
// Usage: ltt_gridworld_advice_map --out DIR [--trials 30] [--episodes 200] [--budget 50]
//        [--teacher SPEC ...]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "advice_map_study/advice_map_output.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/domains/gridworld/value_iteration.h"

namespace {

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw ltt::Error("cannot write " + path.string());
}

// The score of the teacher's own policy, Q* followed greedily: the best a student can reach.
ltt::Summary OptimalScore(const ltt::AdviceMapSetup& setup, int games) {
  ltt::GridworldEnvironment env(setup.slip);
  const ltt::ActingPolicy acting =
      ltt::MakeGridworldActingPolicy(setup.slip, ltt::GridworldStudentParams().gamma);
  ltt::Observation obs;
  std::vector<double> scores;
  for (int g = 0; g < games; ++g) {
    env.Reset(ltt::DeriveSeed(setup.seed, static_cast<std::uint64_t>(g), 41));
    while (!env.terminal()) {
      env.Observe(acting.view(), obs);
      env.Step(obs.action(acting.Evaluate(obs).best));
    }
    scores.push_back(env.episode_return());
  }
  return ltt::Summarize(scores);
}

// Q*'s gap max_a Q - min_a Q in every cell: what Importance Advising and Mistake Correcting
// compare with their threshold.
std::string GapMap(const ltt::AdviceMapSetup& setup) {
  using L = ltt::GridworldLayout;
  const ltt::GridworldOptimum opt =
      ltt::SolveGridworld(setup.slip, ltt::GridworldStudentParams().gamma);
  std::string out = "Q* gap (max - min over the four moves) per cell:\n     ";
  for (int col = 0; col < L::kCols; ++col) out += fmt::format("{:>6}", col);
  out += '\n';
  for (int row = 0; row < L::kRows; ++row) {
    out += fmt::format("{:>5}", row);
    for (int col = 0; col < L::kCols; ++col) {
      const ltt::GridCell c{row, col};
      const ltt::CellKind kind = ltt::KindOf(c);
      if (kind == ltt::CellKind::kWall || ltt::IsTerminalCell(c)) {
        out += fmt::format("{:>6}", kind == ltt::CellKind::kWall   ? "#"
                                    : kind == ltt::CellKind::kGoal ? "G"
                                                                   : "X");
        continue;
      }
      const auto b = opt.q.begin() + ltt::GridworldEnvironment::TableIndex(c, 0);
      out += fmt::format("{:>6.1f}", *std::max_element(b, b + 4) - *std::min_element(b, b + 4));
    }
    out += '\n';
  }
  return out;
}

// Each trial uses the same seeds under every teacher, so trial numbers pair up: the mean
// difference to the first teacher's and its 95% interval (normal approximation).
std::string PairedDifference(const std::vector<double>& x, const std::vector<double>& base) {
  if (&x == &base || x.size() < 2 || x.size() != base.size()) return "";
  std::vector<double> d;
  for (std::size_t t = 0; t < x.size(); ++t) d.push_back(x[t] - base[t]);
  const ltt::Summary s = ltt::Summarize(d);
  const double half = 1.96 * s.sd / std::sqrt(static_cast<double>(d.size()));
  return fmt::format("{:+.2f} ± {:.2f}", s.mean, half);
}

std::vector<double> Damaged(const ltt::AdviceMapResult& r) {
  return {r.trial_damaged.begin(), r.trial_damaged.end()};
}

std::string SummaryTable(const std::vector<ltt::AdviceMapResult>& results,
                         const ltt::AdviceMapSetup& setup) {
  using L = ltt::GridworldLayout;
  constexpr int kOptimalGames = 10000;
  const ltt::Summary optimal = OptimalScore(setup, kOptimalGames);
  std::string out = fmt::format(
      "{} trials per teacher, budget {}, {} training episodes, greedy evaluation of {} games "
      "every {} episodes, slip {}; score = mean of a trial's evaluation points after "
      "training began. Q* followed greedily scores {:.2f} (sd {:.2f}, {} games).\n\n",
      setup.trials, setup.budget, setup.protocol.episodes, setup.protocol.eval_games,
      setup.protocol.eval_every, setup.slip, optimal.mean, optimal.sd, kOptimalGames);
  const ltt::AdviceMapResult& base = results.front();
  const std::vector<double> base_damaged = Damaged(base);
  out += fmt::format("{:<16} {:>8} {:>7} {:>6} {:>15} {:>7} {:>7} {:>8} {:>15} {:>6} {:>7} {:>8}\n",
                     "teacher", "advice/t", "score", "sd", "vs " + base.teacher, "first", "train",
                     "damaged", "vs " + base.teacher, "start", "dmg<=1", "goal<=1");
  for (const ltt::AdviceMapResult& r : results) {
    const ltt::Summary s = ltt::Summarize(r.trial_scores);
    const ltt::Summary train = ltt::Summarize(r.trial_training_scores);
    const std::vector<double> damaged = Damaged(r);
    const double first = r.mean_curve.size() > 1 ? r.mean_curve[1].mean_score : 0.0;
    const long at_start = r.counts[static_cast<std::size_t>(ltt::CellIndex(L::kStart))];
    const double start_share =
        r.advice_used == 0 ? 0.0
                           : static_cast<double>(at_start) / static_cast<double>(r.advice_used);
    out += fmt::format(
        "{:<16} {:>8.1f} {:>7.2f} {:>6.2f} {:>15} {:>7.2f} {:>7.2f} {:>8.2f} {:>15} {:>5.0f}% "
        "{:>6.0f}% {:>7.0f}%\n",
        r.teacher, static_cast<double>(r.advice_used) / r.trials, s.mean, s.sd,
        &r == &base ? "" : PairedDifference(r.trial_scores, base.trial_scores), first, train.mean,
        ltt::Summarize(damaged).mean, &r == &base ? "" : PairedDifference(damaged, base_damaged),
        100.0 * start_share, 100.0 * ltt::ShareNear(r.counts, L::kDamage, 1),
        100.0 * ltt::ShareNear(r.counts, L::kGoal, 1));
  }
  // where the student went, and when it was damaged
  constexpr int kEarly = 20;
  out +=
      fmt::format("\n{:<16} {:>12} {:>12} {:>12} {:>14} {:>14} {:>14}\n", "teacher", "budget out",
                  "out at ep", "decisions/t", "beside dmg/t", fmt::format("dmg ep 1-{}", kEarly),
                  fmt::format("dmg ep {}-{}", kEarly + 1, setup.protocol.episodes));
  for (const ltt::AdviceMapResult& r : results) {
    long all = 0, beside = 0;
    for (int i = 0; i < L::kCells; ++i) {
      const ltt::GridCell c = ltt::CellAt(i);
      const long n = r.visits[static_cast<std::size_t>(i)];
      all += n;
      if (std::abs(c.row - L::kDamage.row) + std::abs(c.col - L::kDamage.col) == 1) beside += n;
    }
    long early = 0, late = 0;
    for (std::size_t e = 0; e < r.damaged_by_episode.size(); ++e)
      (e < kEarly ? early : late) += r.damaged_by_episode[e];
    const auto per_trial = [&r](long total) { return static_cast<double>(total) / r.trials; };
    std::vector<double> finish;
    for (int f : r.trial_budget_finish)
      if (f > 0) finish.push_back(f);
    const std::string out_at =
        finish.empty() ? "-" : fmt::format("{:.1f}", ltt::Summarize(finish).median);
    out += fmt::format("{:<16} {:>11.1f}% {:>12} {:>12.1f} {:>14.1f} {:>14.2f} {:>14.2f}\n",
                       r.teacher, 100.0 * static_cast<double>(finish.size()) / r.trials, out_at,
                       per_trial(all), per_trial(beside), per_trial(early), per_trial(late));
  }
  out +=
      "\nadvice/t: advice used per trial; score: a trial's mean greedy score over its "
      "evaluation points after training began, averaged over the trials; sd: of the trial "
      "scores; vs: the paired mean difference to the first teacher, with its 95% interval; "
      "first: mean greedy score after the first evaluation block; train: mean "
      "training-episode score; damaged: training episodes per trial that ended in the "
      "damaging cell; start, dmg<=1, goal<=1: share of the advice at the start, within one "
      "step of the damaging cell, within one step of the goal; budget out: share of the trials "
      "whose budget ran out; out at ep: the median training "
      "episode in which it did; decisions/t: the student's training "
      "decisions per trial; beside dmg/t: those in the three open cells next to the "
      "damaging cell; dmg ep: training episodes per trial that ended in the damaging cell, "
      "early and late in training\n";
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
      ->check(CLI::Range(1, 100000000));
  app.add_option("--episodes", setup.protocol.episodes, "training episodes per trial")
      ->check(CLI::Range(1, 100000000));
  app.add_option("--budget", setup.budget, "advice budget per trial")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--eval-every", setup.protocol.eval_every, "episodes between evaluations");
  app.add_option("--eval-games", setup.protocol.eval_games, "greedy games per evaluation");
  app.add_option("--seed", setup.seed, "root seed of the trials");
  app.add_option("--teacher", teachers,
                 "teacher specs (default: none early importance:t=20 mistake:t=20)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<ltt::AdviceMapResult> results;
    std::string maps, visit_maps;
    for (const std::string& spec : teachers) {
      results.push_back(ltt::RunAdviceMap(spec, setup));
      maps += ltt::AdviceMapText(results.back()) + "\n";
      visit_maps += ltt::VisitMapText(results.back()) + "\n";
    }
    const std::string text =
        maps + visit_maps + GapMap(setup) + "\n" + SummaryTable(results, setup);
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
