// ltt watch: one game with a saved policy, drawn frame by frame in the terminal, with the
// policy's Q-value of each legal move at every step. With --teacher (and its acting policy
// and budget, as `ltt teach` takes them) a teacher advises the policy while it plays: advised
// steps are marked and the budget left is shown. Colour only on a terminal without NO_COLOR.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/render.h"
#include "ltt/domains/pacman/pacman_environment.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"
#include "ltt/teach/acting_policy.h"
#include "ltt/teach/advising_session.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/teaching_defaults.h"
#include "seed_option.h"

namespace ltt::cli {
namespace {

struct WatchOptions {
  std::string policy;
  std::uint64_t seed = 1;
  double speed = 10.0;  // frames per second
  int max_steps = 0;    // 0: the whole game
  std::string teacher = "none", acting_policy, intention = "unknown";
  int budget = kDefaultBudget;
};

// ANSI colours, or nothing: escape codes in a file or a pipe are noise to whoever reads it.
struct Palette {
  std::string advised, chosen, reset;
};
Palette MakePalette(bool tty) {
  if (!tty || std::getenv("NO_COLOR") != nullptr) return {};
  return {"\033[1;33m", "\033[1;32m", "\033[0m"};
}

// "UP 12.3  LEFT 40.1*": each legal move's Q under the policy; * marks the move played.
std::string QLine(const Learner& learner, int played, const Palette& c) {
  const Observation& obs = learner.current();
  std::string line = "Q";
  for (int i = 0; i < obs.num_actions(); ++i) {
    const std::string cell = fmt::format("{} {:.1f}{}", MoveName(MoveFromIndex(obs.action(i))),
                                         learner.cached_q(i), i == played ? "*" : "");
    line += "  " + (i == played ? c.chosen + cell + c.reset : cell);
  }
  return line;
}

// The teacher and its acting policy, every file checked against Pac-Man and each other.
std::unique_ptr<Teacher> TeacherFor(const WatchOptions& o, const Domain& pacman,
                                    std::optional<Policy>& acting) {
  const TeacherSpec spec = ParseTeacherSpec(o.teacher);  // fail early on a bad name
  if (spec.name == "none") return nullptr;
  if (o.acting_policy.empty())
    throw Error("--teacher " + o.teacher + " needs --acting-policy FILE");
  acting = ReadPolicy(o.acting_policy, {}, FileDomains());
  CheckPolicyFits(pacman, *acting, o.acting_policy);
  std::optional<TeacherFile> learned;
  if (spec.learned()) {
    const std::string path = spec.Get("policy", "");
    if (path.empty())
      throw Error("teacher '" + o.teacher + "': a learned teacher needs policy=FILE");
    learned = ReadTeacherFile(path);
    CheckTeacherFileFits(pacman, *learned, *acting, path);
  }
  std::unique_ptr<Teacher> teacher = MakeTeacher(spec, learned ? &*learned : nullptr);
  if (teacher->needs_intention() && o.intention != "known")
    throw Error("--teacher " + o.teacher +
                " needs the student's intended move: use --intention known");
  return teacher;
}

void RunWatch(const WatchOptions& o) {
  // watch plays Pac-Man: every file is checked against it before the game starts
  const std::shared_ptr<const Domain> pacman = MakeDomain("pacman");
  const Policy policy = ReadPolicy(o.policy, {}, FileDomains());
  CheckPolicyFits(*pacman, policy, o.policy);
  std::optional<Policy> acting_file;
  std::unique_ptr<Teacher> teacher = TeacherFor(o, *pacman, acting_file);
  std::vector<std::string> views{policy.features};
  if (teacher && acting_file->features != policy.features) views.push_back(acting_file->features);
  auto game = std::make_shared<const Game>(Maze::A());
  PacmanEnvironment env(game, std::make_shared<StandardGhosts>(), views);
  auto learner = MakeLearner(policy.algorithm == "unknown" ? "q" : policy.algorithm,
                             env.ViewSize(0), policy.params);
  policy.ApplyTo(*learner);
  std::optional<ActingPolicy> acting;
  if (acting_file) {
    LinearQ q(static_cast<int>(acting_file->weights.size()));
    q.SetWeights(acting_file->bias, acting_file->weights);
    acting.emplace(std::move(q), env.ViewIndex(acting_file->features), acting_file->params.gamma);
    // a learned teacher reads the acting policy's features: they must be the ones it learned on
    if (const auto* learned = dynamic_cast<const LearnedTeacher*>(teacher.get());
        learned && learned->config().acting_features != env.ViewSize(acting->view()))
      throw Error("--teacher " + o.teacher + ": trained with " +
                  std::to_string(learned->config().acting_features) +
                  " acting features, the acting policy " + o.acting_policy + " has " +
                  std::to_string(env.ViewSize(acting->view())));
  }
  Rng rng(o.seed);
  Rng teacher_rng(DeriveSeed(o.seed, 0, 17));
  Observation obs, acting_obs;
  env.Reset(DeriveSeed(o.seed, 0, 16));
  env.Observe(0, obs);
  learner->StartEpisode(obs, /*test=*/true, rng);
  const bool tty = isatty(STDOUT_FILENO) != 0;
  const Palette colour = MakePalette(tty);
  const auto frame = std::chrono::duration<double>(o.speed > 0 ? 1.0 / o.speed : 0.0);
  // the teacher is asked while budget is left, as in training, through the same session
  Budget budget(o.budget);
  std::optional<AdvisingSession> session;
  if (teacher) {
    session.emplace(*teacher, budget, o.intention == "known");
    session->BeginEpisode(0, /*evaluation=*/false);
  }
  while (!env.terminal() && (o.max_steps == 0 || env.episode_steps() < o.max_steps)) {
    bool advised = false;
    if (session && session->NextDecision() != AdvisingSession::Role::kNone) {
      env.Observe(acting->view(), acting_obs);
      const ActingValues values = acting->Evaluate(acting_obs);
      std::optional<int> intended;
      if (session->intention_known()) intended = learner->chosen();
      if (session->Decide(acting_obs, values, intended, {}, teacher_rng)) {
        advised = true;
        learner->Override(values.best);
      }
      session->Executed(learner->executed());
    }
    const int played = learner->executed();
    const Move move = MoveFromIndex(learner->current().action(played));
    if (tty) std::cout << "\033[H\033[2J";
    std::cout << DrawState(game->maze(), env.state()) << "step " << env.episode_steps()
              << "  score " << env.state().score << "  next move " << MoveName(move);
    if (teacher) {
      if (advised)
        std::cout << "  " << colour.advised << "ADVISED (the policy chose "
                  << MoveName(MoveFromIndex(learner->current().action(learner->chosen()))) << ")"
                  << colour.reset;
      std::cout << "  budget left " << budget.remaining() << " of " << o.budget;
    }
    std::cout << "\n" << QLine(*learner, played, colour) << "\n";
    std::cout.flush();
    const double reward = env.Step(Index(move));
    if (session) session->AfterStep(reward, env.terminal());
    if (env.terminal()) {
      learner->AfterStep(reward, nullptr, rng);
    } else {
      env.Observe(0, obs);
      learner->AfterStep(reward, &obs, rng);
    }
    if (tty && o.speed > 0) std::this_thread::sleep_for(frame);
  }
  if (session) {
    session->EndEpisode(env.state().score);
    session->Stop();
  }
  const std::string advice = teacher ? fmt::format("; {} steps advised, budget left {} of {}",
                                                   budget.used(), budget.remaining(), o.budget)
                                     : std::string();
  if (!env.terminal()) {  // --max-steps ended it, not the game
    std::cout << "stopped at the step limit (--max-steps " << o.max_steps << ") after "
              << env.episode_steps() << " steps: score " << env.state().score
              << " (the game is not over)" << advice << "\n";
    return;
  }
  const StepEvents& ev = env.last_events();
  std::cout << "game over after " << env.episode_steps() << " steps: score " << env.state().score
            << (ev.caught          ? " (caught)"
                : ev.level_cleared ? " (level cleared)"
                : ev.time_limit    ? " (time limit)"
                                   : "")
            << advice << "\n";
}

}  // namespace

void AddWatch(CLI::App& app) {
  auto o = std::make_shared<WatchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "watch", "Play one game with a policy, frame by frame (optionally advised by a teacher)");
  cmd->add_option("--policy", o->policy, "Policy file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", o->seed, "Seed of the game")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "Frames per second on a terminal (0: as fast as possible)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "Stop after this many steps (0: whole game)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--teacher", o->teacher,
                  "A teacher advising the policy: none, early, every[:n=4], importance[:t=200], "
                  "mistake[:t=100], predictive[:t=200], qteach-off|qteach-on|zimmer:policy=FILE")
      ->capture_default_str();
  cmd->add_option("--acting-policy", o->acting_policy, "The teacher's acting policy (policy file)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--budget", o->budget, "Pieces of advice")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--intention", o->intention, "Does the policy announce its intended move?")
      ->check(CLI::IsMember({"known", "unknown"}))
      ->capture_default_str();
  cmd->callback([o] { RunWatch(*o); });
}

}  // namespace ltt::cli
