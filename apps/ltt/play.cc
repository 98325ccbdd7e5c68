// ltt play: Ms. Pac-Man in the browser, served from this machine, with a teacher's hints
// for a person (or a trained agent) playing, and every game kept in a human-study store.
#include <fmt/core.h>
#include <pthread.h>

#include <atomic>
#include <cctype>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "play/play_server.h"
#include "play/study_store.h"
#include "seed_option.h"
#include "usage_errors.h"

namespace ltt::cli {
namespace {

struct PlayOptions {
  std::string host = "127.0.0.1", teacher = "none", acting_policy, policy, mode = "hint";
  std::string store, player = "anonymous", rules = "paper";
  int port = 8765, step_ms = 40, budget = 50, max_sessions = 64, hint_steps = 10;
  double idle_seconds = 60;
  std::uint64_t seed = 1;
  bool manual = false;
};

std::shared_ptr<const play::PlayConfig> MakeConfig(const PlayOptions& o) {
  auto c = std::make_shared<play::PlayConfig>();
  c->rules_name = o.rules;
  c->game = std::make_shared<const Game>(Maze::A(), Rules::Named(o.rules));
  c->ghosts = std::make_shared<StandardGhosts>();
  c->teacher = ParseTeacherSpec(o.teacher);
  // every file is checked against Pac-Man (and the teacher file against the acting policy)
  // once, here, naming it, before the server starts
  const std::shared_ptr<const Domain> pacman = MakeDomain("pacman");
  if (c->advising()) {
    if (o.acting_policy.empty())
      throw Error("--teacher " + o.teacher + " needs --acting-policy FILE (what a hint says)");
    c->acting = ReadPolicy(o.acting_policy, {}, FileDomains());
    CheckPolicyFits(*pacman, *c->acting, o.acting_policy);
  }
  if (c->teacher.learned()) {
    const std::string path = c->teacher.Get("policy", "");
    if (path.empty())
      throw Error("teacher '" + o.teacher + "': a learned teacher needs policy=FILE");
    c->learned_teacher = ReadTeacherFile(path);
    CheckTeacherFileFits(*pacman, *c->learned_teacher, *c->acting, path);
  }
  if (!o.policy.empty()) {
    c->agent = ReadPolicy(o.policy, {}, FileDomains());
    CheckPolicyFits(*pacman, *c->agent, o.policy);
    c->agent_name = std::filesystem::path(o.policy).stem().string();
  }
  c->budget = o.budget;
  c->mode = play::ParseHintMode(o.mode);
  c->hint_steps = o.hint_steps;
  c->seed = o.seed;
  c->player = o.player;
  play::ValidatePlayConfig(*c);
  return c;
}

void RunPlay(const PlayOptions& o) {
  const auto config = MakeConfig(o);
  if (!play::IsLoopbackHost(o.host))
    std::cerr << "ltt: warning: --host " << o.host
              << " is not a loopback address: anyone who can reach this machine on port " << o.port
              << " can play, and write games to the store\n";
  // SIGINT and SIGTERM are taken by one thread that stops the server, so the games still
  // running are stored before ltt exits; blocked before any other thread starts
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::unique_ptr<play::StudyStore> store;
  if (!o.store.empty())
    store = std::make_unique<play::StudyStore>(o.store, LTT_VERSION, LTT_GIT_COMMIT);
  play::ServerOptions so;
  so.host = o.host;
  so.port = o.port;
  so.step_ms = o.step_ms;
  so.manual = o.manual;
  so.table.max_sessions = o.max_sessions;
  so.table.idle_seconds = o.idle_seconds;
  play::PlayServer server(config, so, store.get());
  const int port = server.Bind();
  const std::string shown = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
  fmt::print("ltt play: http://{}:{}/\n", shown, port);
  fmt::print("condition {} ({} mode{}), {} steps of {} ms{}; {}\n", config->Condition(), o.mode,
             config->advising() ? fmt::format(", {} hints a game", o.budget) : "",
             o.manual ? "manual" : "paced", o.step_ms, config->agent ? ", an agent plays" : "",
             store ? "games stored in " + o.store : "games not recorded (no --store)");
  fmt::print("Ctrl-C stops the server\n");
  std::cout.flush();

  // every signal asks the server to stop (a Ctrl-C before it listens is repeated by the next);
  // once Run returns, one more signal from here lets the waiter go
  std::atomic<bool> done{false};
  std::thread waiter([&server, &done, signals] {
    while (!done) {
      int signal = 0;
      sigwait(&signals, &signal);
      server.Stop();
    }
  });
  server.Run();
  done = true;
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  server.table().AbandonAll("server stopped");
  const long played = server.table().games_started();
  if (store) {
    store->Flush();
    fmt::print("stopped: {} games, {} stored in {}{}\n", played, store->written(), o.store,
               store->errors() ? fmt::format(", {} NOT stored (see above)", store->errors()) : "");
    if (store->errors()) ExitCode() = kExitBadInput;
  } else {
    fmt::print("stopped: {} games (not recorded)\n", played);
  }
}

}  // namespace

void AddPlay(CLI::App& app) {
  auto o = std::make_shared<PlayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "play", "Play Ms. Pac-Man in the browser with a teacher's hints (a local web server)");
  cmd->add_option("--host", o->host, "Address to listen on (a non-loopback one is warned about)")
      ->capture_default_str();
  cmd->add_option("--port", o->port, "Port to listen on (0: any free port, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--step-ms", o->step_ms, "Milliseconds per game step")
      ->check(CLI::Range(5, 10000))
      ->capture_default_str();
  cmd->add_option("--teacher", o->teacher,
                  "none, early, every[:n=4], importance[:t=200], mistake[:t=100], "
                  "predictive[:t=200], qteach-off|qteach-on|zimmer:policy=FILE")
      ->capture_default_str();
  cmd->add_option("--acting-policy", o->acting_policy,
                  "The teacher's acting policy: what a hint says")
      ->check(CLI::ExistingFile);
  cmd->add_option("--budget", o->budget, "Hints per game")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--mode", o->mode, "hint: the player decides; obey: a hint takes control")
      ->check(CLI::IsMember({"hint", "obey"}))
      ->capture_default_str();
  cmd->add_option("--hint-steps", o->hint_steps, "Steps a hint stays drawn (and can be followed)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--policy", o->policy, "An agent plays this policy (people watch)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--store", o->store, "Human-study store (SQLite) that keeps every game");
  cmd->add_option("--player", o->player, "Player id recorded with each game")
      ->check([](const std::string& p) -> std::string {
        if (p.empty() || p.size() > 64) return "a player id has 1 to 64 characters";
        for (const char c : p)
          if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
            return "a player id has only letters, digits, '-', '_' and '.', got '" + Shorten(p) +
                   "'";
        return "";
      })
      ->capture_default_str();
  cmd->add_option("--rules", o->rules, "paper or human-study (5000-step games)")
      ->check(CLI::IsMember({"paper", "human-study"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed of the games (game k: its own seed from it)")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--max-sessions", o->max_sessions, "Games at once")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  cmd->add_option("--idle-seconds", o->idle_seconds,
                  "A game nobody polls for this long is ended (stored as abandoned)")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  cmd->add_flag("--manual-step", o->manual,
                "Games step only on POST /api/game/ID/step (tests; no pace)");
  cmd->callback([o] { RunPlay(*o); });
}

}  // namespace ltt::cli
