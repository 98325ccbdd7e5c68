// ltt gaps: the distribution of an acting policy's importance gaps
// gap(s) = max_a Q(s,a) - min_a Q(s,a) over the states a student visits
// while it trains (advised or not), or over the acting policy's own greedy games. The gaps
// are what every threshold of Importance Advising and Mistake Correcting is compared with.
#include <fmt/core.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "ltt/core/distribution.h"
#include "ltt/core/error.h"
#include "ltt/core/number.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"
#include "ltt/teach/gap_file.h"
#include "seed_option.h"

namespace ltt::cli {
namespace {

struct GapsOptions {
  std::string acting_policy, student = "sarsa:depth", teacher = "none", intention = "unknown";
  std::string over = "25,50,100,200";
  std::string write;  // a gap file of every recorded gap, when set
  int budget = kDefaultBudget, episodes = 20;
  std::uint64_t seed = 1;
  bool json = false;
};

constexpr double kProbabilities[] = {0.10, 0.25, 0.50, 0.75, 0.90, 0.99};
constexpr const char* kQuantileNames[] = {"p10", "p25", "p50", "p75", "p90", "p99"};

std::vector<double> ParseThresholds(const std::string& text) {
  auto fail = [&](const std::string& what) {
    throw Error("--over '" + Shorten(text) + "': " + what +
                " (expected comma-separated gap thresholds, e.g. 25,50,100,200)");
  };
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    const std::optional<double> v = ParseStrictNumber(part);
    if (!v) fail("'" + Shorten(part) + "' is not a number");
    out.push_back(*v);
  }
  if (out.empty() || (!text.empty() && text.back() == ',')) fail("an empty threshold");
  return out;
}

void RunGaps(const GapsOptions& o) {
  const std::vector<double> thresholds = ParseThresholds(o.over);
  const bool self = o.student == "self";
  const std::shared_ptr<const Domain> pacman = MakeDomain("pacman");  // gaps plays Pac-Man
  StudentSpec student;
  if (!self) {
    try {
      student = StudentSpec::Parse(o.student, *pacman);
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + " (or --student self: the policy's own greedy games)");
    }
  }
  const TeacherSpec spec = ParseTeacherSpec(o.teacher);
  if (self && spec.name != "none")
    throw Error("--teacher " + o.teacher +
                ": --student self plays the acting policy's own games, "
                "which no teacher advises");
  const Policy policy = ReadPolicy(o.acting_policy, {}, FileDomains());
  CheckPolicyFits(*pacman, policy, o.acting_policy);
  if (!o.write.empty()) {
    CheckNotSameFile(o.write, "gap file", {{o.acting_policy, "acting policy"}});
    CheckWritable(o.write, "gap file");
  }
  std::vector<double> gaps;
  double mean_score = 0.0;
  int advice = 0;
  if (self) {
    auto game = std::make_shared<const Game>(Maze::A());
    PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {policy.features});
    auto learner = MakeLearner(policy.algorithm == "unknown" ? "q" : policy.algorithm,
                               env.ViewSize(0), policy.params);
    policy.ApplyTo(*learner);
    mean_score = Evaluate(env, *learner, 0, o.episodes, o.seed, &gaps).mean;
  } else {
    TrialSpec c;
    c.domain = pacman;
    c.student = student;
    c.teacher = o.teacher;
    c.acting = &policy;
    c.budget = o.budget;
    c.intention = ParseIntention(o.intention);
    c.protocol.episodes = o.episodes;
    c.protocol.eval_every = 0;  // the gaps come from the training decisions only
    c.gaps = &gaps;
    const TeachingTrialResult r = RunTrial(c, o.seed);
    if (r.diverged)
      throw Error(fmt::format("training diverged (NaN or infinite weight) in episode {} (seed {})",
                              r.diverged_episode, o.seed));
    mean_score = r.mean_training_score;
    advice = r.advice_used;
  }
  if (!o.write.empty()) WriteGapFile(o.write, gaps);
  const Distribution d = Describe(gaps, kProbabilities, thresholds);
  if (o.json) {
    nlohmann::json j = {{"acting_policy", o.acting_policy},
                        {"features", policy.features},
                        {"student", o.student},
                        {"teacher", o.teacher},
                        {"intention", o.intention},
                        {"budget", self ? 0 : o.budget},
                        {"episodes", o.episodes},
                        {"seed", o.seed},
                        {"mean_score", mean_score},
                        {"advice_used", advice},
                        {"count", d.count},
                        {"mean", d.mean},
                        {"min", d.min}};
    for (std::size_t i = 0; i < d.quantiles.size(); ++i) j[kQuantileNames[i]] = d.quantiles[i];
    j["max"] = d.max;
    nlohmann::json over = nlohmann::json::array();
    for (std::size_t i = 0; i < thresholds.size(); ++i)
      over.push_back({{"threshold", thresholds[i]}, {"share", d.shares[i]}});
    j["over"] = over;
    std::cout << j.dump(2) << "\n";
    return;
  }
  if (self)
    fmt::print(
        "acting policy {} ({} features), its own {} greedy games, seed {}: mean score {:.1f}\n",
        o.acting_policy, policy.features, o.episodes, o.seed, mean_score);
  else
    fmt::print(
        "acting policy {} ({} features), student {} taught by {} (intention {}, budget {}), "
        "{} training episodes, seed {}: mean training score {:.1f}, advice used {}\n",
        o.acting_policy, policy.features, o.student, o.teacher, o.intention, o.budget, o.episodes,
        o.seed, mean_score, advice);
  fmt::print("gap over {} states  mean {:.2f}  min {:.2f}  max {:.2f}\n", d.count, d.mean, d.min,
             d.max);
  std::string line = "quantiles";
  for (std::size_t i = 0; i < d.quantiles.size(); ++i)
    line += fmt::format("  {} {:.2f}", kQuantileNames[i], d.quantiles[i]);
  fmt::print("{}\n", line);
  line = "share of states with gap >";
  for (std::size_t i = 0; i < thresholds.size(); ++i)
    line += fmt::format("  {}: {:.4f}", thresholds[i], d.shares[i]);
  fmt::print("{}\n", line);
}

}  // namespace

void AddGaps(CLI::App& app) {
  auto o = std::make_shared<GapsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gaps", "Distribution of an acting policy's Q-gaps over the states a student visits");
  cmd->add_option("--acting-policy", o->acting_policy, "The acting policy (policy file)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--student", o->student,
                  "ALGORITHM:FEATURES[:k=v,...] trained for --episodes, or self: the acting "
                  "policy's own greedy games")
      ->capture_default_str();
  cmd->add_option("--teacher", o->teacher, "The student's teacher (as for ltt teach)")
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "Pieces of advice")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--intention", o->intention, "Does the student announce its intended move?")
      ->check(CLI::IsMember({"known", "unknown"}))
      ->capture_default_str();
  // every visited state's gap is kept for the quantiles (8 bytes a step, up to 2000 steps an
  // episode): bounded so the collection stays under about 320 MB
  cmd->add_option("--episodes", o->episodes, "Training episodes (self: greedy games)")
      ->check(CLI::Range(1, 20000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--over", o->over, "Thresholds t for the share of states with gap > t")
      ->capture_default_str();
  cmd->add_option("--write", o->write,
                  "Also write every gap, one per line, to this gap file (for ltt "
                  "optimal-teacher and ltt teaching-task)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunGaps(*o); });
}

}  // namespace ltt::cli
