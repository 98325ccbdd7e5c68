// ltt bench: steps per second of named workloads, on one thread unless --threads says more
// for the workloads that can use them (vec-random).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/domains/mountain_car/mountain_car_student.h"
#include "ltt/domains/pacman/engine/playout.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/teach/advised_student.h"
#include "ltt/teach/importance_advising.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/vec/vector_environment.h"

namespace ltt::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> workloads;
  std::string domain;  // empty: every domain
  double seconds = 1.0;
  long steps = 0;   // > 0: play whole games until this many steps, whatever the time
  int threads = 1;  // for vec-random
  bool json = false;
};

// A workload's rate by the wall clock, and the processor time (all threads) per step. On a
// shared machine other processes stretch the wall time of a run but hardly its processor
// time, so the latter compares two builds more steadily.
struct Rate {
  double steps_per_second = 0;
  double cpu_ns_per_step = 0;
  long steps = 0;  // steps taken (0 where the workload does not count them: vec-random)
};

// How long a workload runs: for `seconds`, or, with `steps` > 0, for that many steps (whole
// games, so slightly more), the same games every time: under an instruction counter such as
// valgrind, two step counts give the instructions per step without the start-up's.
struct Limit {
  double seconds = 1.0;
  long steps = 0;
};

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Times `run` (which returns steps per second by the wall clock) by processor time too.
Rate Timed(const std::function<double()>& run) {
  using Clock = std::chrono::steady_clock;
  const double cpu = CpuSeconds();
  const auto start = Clock::now();
  const double sps = run();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return {sps, (CpuSeconds() - cpu) * 1e9 / (sps * wall)};
}

// Runs `play_one(g)` (one whole game, returning its steps) until the limit is reached.
Rate StepsPerSecond(const Limit& limit, const std::function<long(std::uint64_t)>& play_one) {
  long steps = 0;
  Rate rate = Timed([&] {
    using Clock = std::chrono::steady_clock;
    std::uint64_t g = 0;
    const auto start = Clock::now();
    double elapsed = 0;
    if (limit.steps > 0) {
      while (steps < limit.steps) steps += play_one(g++);
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } else {
      do {
        for (int batch = 0; batch < 16; ++batch) steps += play_one(g++);
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      } while (elapsed < limit.seconds);
    }
    return static_cast<double>(steps) / elapsed;
  });
  rate.steps = steps;
  return rate;
}

struct Workload {
  std::string name, description;
  std::function<Rate(const Limit&)> run;
  std::string domain = "pacman";
};

std::vector<Workload> AllWorkloads(int threads) {
  std::vector<Workload> all;
  all.push_back(
      {"engine", "standard ghosts, uniformly random legal Pac-Man moves", [](const Limit& limit) {
         const Game game(Maze::A());
         StandardGhosts ghosts;
         RandomLegalPacman pacman;
         return StepsPerSecond(limit, [&](std::uint64_t g) {
           return static_cast<long>(PlayGame(game, ghosts, pacman, GameSeeds::For(1, g)).length);
         });
       }});
  // learning steps with feature extraction for every legal move; epsilon 0.05
  auto learning = [](const std::string& features, bool learn) {
    return [features, learn](const Limit& limit) {
      auto game = std::make_shared<const Game>(Maze::A());
      PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {features});
      auto learner = MakeLearner("sarsa", env.ViewSize(0), LearnerParams::Defaults("sarsa"));
      Student student(*learner, 0);
      Rng rng(1);
      if (!learn) {  // a trained-looking policy: warm up, then play greedily
        TrainingProtocol warm;
        warm.episodes = 30;
        warm.eval_every = 0;
        Train(env, student, warm, RunSeeds{9}, rng);
      }
      return StepsPerSecond(limit, [&](std::uint64_t g) {
        return static_cast<long>(
            RunEpisode(env, student, /*test=*/!learn, DeriveSeed(5, g), rng).length);
      });
    };
  };
  all.push_back({"sarsa-custom", "Sarsa(lambda) learning, custom features, epsilon 0.05",
                 learning("custom", true)});
  all.push_back({"sarsa-depth", "Sarsa(lambda) learning, depth features, epsilon 0.05",
                 learning("depth", true)});
  all.push_back(
      {"eval-custom", "greedy play without learning, custom features", learning("custom", false)});
  // a custom-feature Sarsa student whose teacher is consulted at every decision: the acting
  // policy's features and values are computed each step (an endless budget keeps advice
  // possible); compare with sarsa-custom for the cost of teaching
  all.push_back(
      {"teach-custom", "Sarsa(lambda) custom student, importance advising consulted every step",
       [](const Limit& limit) {
         auto game = std::make_shared<const Game>(Maze::A());
         PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {"custom"});
         auto learner = MakeLearner("sarsa", env.ViewSize(0), LearnerParams::Defaults("sarsa"));
         LinearQ q(7);
         q.SetWeights(1500.0, {74.0, 36.0, 28.0, 33.0, 147.0, 57.0, 144.0});
         ActingPolicy acting(q, 0);
         ThresholdOptions threshold;
         threshold.threshold = 200;
         ImportanceAdvising teacher(threshold);
         Budget budget(1 << 30);
         AdvisedStudent advised(*learner, 0, acting, teacher, budget, false);
         Rng rng(1);
         return StepsPerSecond(limit, [&](std::uint64_t g) {
           return static_cast<long>(
               RunEpisode(env, advised, /*test=*/false, DeriveSeed(5, g), rng).length);
         });
       }});
  // the same student and acting policy with a learned teacher that is training: consulted at
  // every decision and updating its own value each time (a new session, with a full budget,
  // whenever the budget runs out, as in teacher training); compare with teach-custom for the
  // cost of the teacher's update
  auto learned_teaching = [](TeacherKind kind) {
    return [kind](const Limit& limit) {
      auto game = std::make_shared<const Game>(Maze::A());
      PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), {"custom"});
      auto learner = MakeLearner("sarsa", env.ViewSize(0), LearnerParams::Defaults("sarsa"));
      LinearQ q(7);
      q.SetWeights(1500.0, {74.0, 36.0, 28.0, 33.0, 147.0, 57.0, 144.0});
      ActingPolicy acting(q, 0);
      LearnedTeacherConfig config = DefaultTeachingConfig(kind);
      config.acting_features = 7;
      config.gap_scale = 20.0;  // fixed here: training would measure it first
      config.intention_known = kind == TeacherKind::kZimmer;  // Zimmer's state holds it
      const auto teacher = MakeLearnedTeacher(config);
      teacher->SetTraining(true, 0.1);
      std::optional<Budget> budget;
      std::optional<AdvisedStudent> advised;
      Rng rng(1);
      return StepsPerSecond(limit, [&](std::uint64_t g) {
        if (!budget || budget->exhausted()) {
          if (advised) advised->StopTeaching();
          teacher->BeginSession();
          budget.emplace(config.budget);
          advised.emplace(*learner, 0, acting, *teacher, *budget, teacher->needs_intention());
        }
        return static_cast<long>(
            RunEpisode(env, *advised, /*test=*/false, DeriveSeed(5, g), rng).length);
      });
    };
  };
  all.push_back({"teach-qteach",
                 "Sarsa(lambda) custom student, Q-Teaching (afterstate form) training every step",
                 learned_teaching(TeacherKind::kQTeachOff)});
  all.push_back({"teach-zimmer",
                 "Sarsa(lambda) custom student, Zimmer's teacher (tiled form) training every step",
                 learned_teaching(TeacherKind::kZimmer)});
  // Zimmer's tile-coded student learning, 8 tilings x 3 actions evaluated per step
  all.push_back({"sarsa-tiles", "Sarsa(lambda) learning, Mountain Car tile coding, epsilon 0.05",
                 [](const Limit& limit) {
                   MountainCarEnvironment env;
                   auto learner = MakeMountainCarStudent(env);
                   Student student(*learner, 0);
                   Rng rng(1);
                   return StepsPerSecond(limit, [&](std::uint64_t g) {
                     return static_cast<long>(
                         RunEpisode(env, student, /*test=*/false, DeriveSeed(5, g), rng).length);
                   });
                 },
                 "mountain-car"});
  // the gridworld's tabular student: one active feature per action, a Q-table in effect
  all.push_back({"sarsa-table", "Sarsa(lambda) learning, gridworld one-hot table, epsilon 0.1",
                 [](const Limit& limit) {
                   GridworldEnvironment env;
                   auto learner = MakeGridworldStudent(env);
                   Student student(*learner, 0);
                   Rng rng(1);
                   return StepsPerSecond(limit, [&](std::uint64_t g) {
                     return static_cast<long>(
                         RunEpisode(env, student, /*test=*/false, DeriveSeed(5, g), rng).length);
                   });
                 },
                 "gridworld"});
  // the vector environment under a uniformly random legal action per environment: what
  // python/bench_vec.py times through Python beside this same loop
  all.push_back(
      {"vec-random", "64 Pac-Man environments, custom features, random legal actions (--threads)",
       [threads](const Limit& limit) {
         VectorEnvironment vec(MakeDomain("pacman"), "custom", 64, threads, 1);
         Rng rng(1);
         return Timed([&] { return RandomPolicyStepsPerSecond(vec, rng, limit.seconds); });
       }});
  return all;
}

void RunBench(const BenchOptions& o) {
  const auto all = AllWorkloads(o.threads);
  std::vector<const Workload*> chosen;
  if (!o.domain.empty() &&
      std::none_of(all.begin(), all.end(), [&](const Workload& w) { return w.domain == o.domain; }))
    throw Error("bench: --domain '" + o.domain + "': expected " + NameList(DomainNames()));
  if (o.workloads.empty())
    for (const auto& w : all)
      if (o.domain.empty() || w.domain == o.domain) chosen.push_back(&w);
  for (const auto& name : o.workloads) {
    const Workload* found = nullptr;
    for (const auto& w : all)
      if (w.name == name) found = &w;
    if (!found) {
      std::string known;
      for (const auto& w : all) known += (known.empty() ? "" : ", ") + w.name;
      throw Error("bench: unknown workload '" + name + "' (expected one of " + known + ")");
    }
    chosen.push_back(found);
  }
  nlohmann::json j = {{"workloads", nlohmann::json::array()}};
  for (const Workload* w : chosen) {
    const Rate rate = w->run(Limit{o.seconds, o.steps});
    const double sps = rate.steps_per_second;
    // ns per step beside the rate: what a change saves reads directly off it
    const double ns = 1e9 / sps;
    if (o.json)
      j["workloads"].push_back({{"name", w->name},
                                {"steps_per_second", sps},
                                {"ns_per_step", ns},
                                {"cpu_ns_per_step", rate.cpu_ns_per_step},
                                {"steps", rate.steps},
                                {"description", w->description}});
    else
      fmt::print(
          "{:<14} {:>14.0f} steps/s {:>9.1f} ns/step {:>9.1f} cpu ns/step {:>11} steps   ({})\n",
          w->name, sps, ns, rate.cpu_ns_per_step, rate.steps, w->description);
  }
  if (o.json) std::cout << j.dump(2) << "\n";
}

}  // namespace

void AddBench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time named workloads (steps per second, one thread unless --threads)");
  cmd->add_option("workloads", opts->workloads, "Workloads to run (default: all)");
  cmd->add_option("--seconds", opts->seconds, "Minimum time per workload")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--steps", opts->steps,
                  "Play whole games until this many steps instead of timing by --seconds: the "
                  "same games every run (vec-random: by --seconds only)")
      ->check(CLI::Range(1L, 1L << 40));
  cmd->add_option("--threads", opts->threads, "Worker threads of vec-random")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--domain", opts->domain,
                  "Only this domain's workloads (" + NameList(DomainNames()) + ")");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts] { RunBench(*opts); });
}

}  // namespace ltt::cli
