// ltt optimal-teacher: the exact optimum of the off-student teaching objective over a gap
// file (src/ltt/teach/optimal_teaching.h), next to Early Advising and the best constant
// threshold. ltt teaching-task: learned teachers trained and measured on the teaching-only
// task over the same gaps, against that optimum.
#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/teach/gap_file.h"
#include "ltt/teach/gap_stream_task.h"
#include "ltt/teach/optimal_teaching.h"
#include "ltt/teach/teaching_defaults.h"
#include "ltt/teach/teaching_state.h"
#include "seed_option.h"
#include "teaching_flags.h"

namespace ltt::cli {
namespace {

struct OptimalOptions {
  std::string gaps;
  int budget = kDefaultBudget;
  double gamma = 0.9999;
  int decisions_per_episode = 0;
  bool json = false;
};

void RunOptimal(const OptimalOptions& o) {
  const std::vector<double> gaps = ReadGapFile(o.gaps);
  const OptimalTeaching r = SolveOptimalTeaching(gaps, o.budget, o.gamma);
  const double n = o.decisions_per_episode;
  if (o.json) {
    nlohmann::json j = {{"gaps", o.gaps},
                        {"count", gaps.size()},
                        {"budget", o.budget},
                        {"teacher_gamma", o.gamma},
                        {"optimal_return", r.optimal_return},
                        {"early_return", r.early_return},
                        {"early_share", r.early_share},
                        {"finish_decisions", r.finish_decisions},
                        {"thresholds", r.thresholds},
                        {"best_constant_threshold", r.best_constant.threshold},
                        {"best_constant_return", r.best_constant.value},
                        {"best_constant_share", r.best_constant.share},
                        {"best_constant_finish_decisions", r.best_constant.finish_decisions}};
    if (n > 0) {
      j["decisions_per_episode"] = o.decisions_per_episode;
      j["finish_episodes"] = r.finish_decisions / n;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{} gaps from {}, budget {}, teacher gamma {}\n", gaps.size(), o.gaps, o.budget,
             o.gamma);
  fmt::print("optimal return      {:.2f}\n", r.optimal_return);
  fmt::print("early advising      {:.2f} ({:.1f} % of the optimum)\n", r.early_return,
             100 * r.early_share);
  fmt::print(
      "best constant gap   >= {:.2f}: {:.2f} ({:.1f} % of the optimum), finish {:.0f} "
      "decisions\n",
      r.best_constant.threshold, r.best_constant.value, 100 * r.best_constant.share,
      r.best_constant.finish_decisions);
  fmt::print("optimal finish      {:.0f} decisions", r.finish_decisions);
  if (n > 0)
    fmt::print(" ({:.1f} episodes of {})", r.finish_decisions / n, o.decisions_per_episode);
  fmt::print("\nthresholds c_b      b = B: {:.2f}   b = B/2: {:.2f}   b = 1: {:.2f}\n",
             r.thresholds.front(), r.thresholds[r.thresholds.size() / 2], r.thresholds.back());
}

struct TaskOptions {
  std::string gaps;
  GapTaskSetup setup;
  LearnedTeacherConfig teacher;
  std::string value_form = "afterstate", gap_feature = "auto";
  const CLI::App* command = nullptr;
  int seeds = 5;
  std::uint64_t seed = 1;
  bool json = false;
};

void RunTask(TaskOptions o) {
  const std::vector<double> gaps = ReadGapFile(o.gaps);
  // ltt train-teacher's defaults for off-student Q-Teaching, unless a flag says otherwise
  LearnedTeacherConfig c = DefaultTeachingConfig(TeacherKind::kQTeachOff);
  ApplyGivenTeachingFlags(*o.command, o.teacher, o.value_form, c);
  if (o.gap_feature == "auto") {
    // as training measures it: the mean gap, here over the whole file
    c.gap_scale = MeanGapScale(gaps);
  } else {
    c.gap_scale = std::stod(o.gap_feature);
  }
  c.intention_known = false;
  c.budget = o.setup.budget;
  c.horizon = o.setup.horizon;
  c.acting_state = false;  // no student state in this task
  o.teacher = c;
  const OptimalTeaching best = SolveOptimalTeaching(gaps, o.setup.budget, o.teacher.params.gamma);
  std::vector<double> shares, finishes, lasted;
  for (int k = 0; k < o.seeds; ++k) {
    const std::unique_ptr<LearnedTeacher> teacher = MakeLearnedTeacher(o.teacher);
    const GapTaskResult r = TrainOnGapTask(*teacher, gaps, o.setup,
                                           DeriveSeed(o.seed, static_cast<std::uint64_t>(k), 41));
    shares.push_back(r.mean_return / best.optimal_return);
    finishes.push_back(r.mean_finish_decisions / best.finish_decisions);
    lasted.push_back(r.lasted_share);
  }
  const Summary share = Summarize(shares), finish = Summarize(finishes);
  if (o.json) {
    std::cout << nlohmann::json({{"gaps", o.gaps},
                                 {"budget", o.setup.budget},
                                 {"teacher_gamma", o.teacher.params.gamma},
                                 {"budget_tiles", o.teacher.budget_tiles},
                                 {"value_form", o.value_form},
                                 {"gap_feature", o.teacher.gap_scale},
                                 {"sessions", o.setup.sessions},
                                 {"optimal_return", best.optimal_return},
                                 {"optimal_finish_decisions", best.finish_decisions},
                                 {"early_share", best.early_share},
                                 {"share", shares},
                                 {"finish_ratio", finishes},
                                 {"lasted", lasted},
                                 {"mean_share", share.mean},
                                 {"mean_finish_ratio", finish.mean}})
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print("teaching-only task: {} gaps, budget {}, teacher gamma {}, {} sessions, {} seeds\n",
             gaps.size(), o.setup.budget, o.teacher.params.gamma, o.setup.sessions, o.seeds);
  fmt::print("optimum: return {:.1f}, finish {:.0f} decisions; early advising {:.1f} %\n",
             best.optimal_return, best.finish_decisions, 100 * best.early_share);
  fmt::print("{:>6} {:>12} {:>14}\n", "seed", "share %", "finish / opt");
  for (int k = 0; k < o.seeds; ++k)
    fmt::print("{:>6} {:>12.1f} {:>14.2f}\n", k, 100 * shares[static_cast<std::size_t>(k)],
               finishes[static_cast<std::size_t>(k)]);
  fmt::print("{:>6} {:>12.1f} {:>14.2f}   (min share {:.1f} %)\n", "mean", 100 * share.mean,
             finish.mean, 100 * *std::min_element(shares.begin(), shares.end()));
}

}  // namespace

void AddOptimalTeacher(CLI::App& app) {
  auto o = std::make_shared<OptimalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimal-teacher",
      "The exact optimum of the off-student teaching objective over a gap file (i.i.d. gaps)");
  cmd->add_option("--gaps", o->gaps, "Gap file: one gap per line (ltt gaps --write FILE)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--budget", o->budget, "Advice budget B")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--teacher-gamma", o->gamma, "The teacher's discount per student decision")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  cmd->add_option("--decisions-per-episode", o->decisions_per_episode,
                  "Student decisions per episode, to give the finish in episodes")
      ->check(CLI::Range(1, 100000000));
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunOptimal(*o); });
}

void AddTeachingTask(CLI::App& app) {
  auto o = std::make_shared<TaskOptions>();
  o->teacher = DefaultTeachingConfig(TeacherKind::kQTeachOff);
  CLI::App* cmd = app.add_subcommand(
      "teaching-task",
      "Train off-student Q-Teaching on i.i.d. gaps (no student) and compare with the optimum");
  o->command = cmd;
  cmd->add_option("--gaps", o->gaps, "Gap file: one gap per line (ltt gaps --write FILE)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--budget", o->setup.budget, "Advice budget B")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--decisions-per-episode", o->setup.decisions_per_episode,
                  "Decisions per student episode (the episode feature f3)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--horizon", o->setup.horizon, "Episodes after which a session ends")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--sessions", o->setup.sessions, "Training sessions")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--eval-sessions", o->setup.eval_sessions, "Greedy sessions measured")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--epsilon", o->setup.epsilon_start, "Initial exploration (decays to 0)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--teacher-alpha", o->teacher.params.alpha, "Teacher's learning rate")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--teacher-gamma", o->teacher.params.gamma, "Teacher's discount per decision")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  cmd->add_option("--teacher-lambda", o->teacher.params.lambda, "Teacher's trace decay")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--gap-feature", o->gap_feature,
                  "Gap feature scale: auto (the file's mean gap), a number, or 0 (none)")
      ->check(CLI::TypeValidator<double>() | CLI::IsMember({"auto"}))
      ->capture_default_str();
  cmd->add_option("--budget-tiles", o->teacher.budget_tiles,
                  "Tiles over b/B (the afterstate value's, or f2's hats; 0: one linear f2)")
      ->check(CLI::Range(0, kMaxBudgetTiles))
      ->capture_default_str();
  cmd->add_option("--value-form", o->value_form, "afterstate, separate or shared")
      ->check(CLI::IsMember({"afterstate", "separate", "shared"}))
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "Teachers trained, each from its own seed")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunTask(*o); });
}

}  // namespace ltt::cli
