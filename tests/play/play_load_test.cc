// Load: many players at once on one paced server over loopback, for a bounded time. Every
// client polls its game's state each step and presses a key now and then; a game that ends
// is followed by a new one. Passes when the pace was kept (every tick's work took under half
// a step, and at most 1 % of ticks ended a whole step late), 99 % of requests were answered
// within a step, none failed, and the store holds every game and every step.
// LTT_PLAY_LOAD_SECONDS (default 5) and LTT_PLAY_LOAD_SESSIONS (default 50) size it;
// LTT_PLAY_LOAD_CHECK_PACE=0 (sanitizer builds) checks only that nothing is lost.
#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>

#include "play/play_server.h"
#include "play_test_config.h"
#include "temp_dir.h"

namespace ltt::play {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double EnvNumber(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

struct ClientResult {
  long requests = 0, failures = 0, games = 0, evicted = 0;
  std::vector<double> latencies_ms;
  std::string first_failure;
};

ClientResult RunClient(int port, Clock::time_point until, int step_ms, unsigned seed) {
  ClientResult r;
  httplib::Client client("127.0.0.1", port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  Rng rng(seed);
  const char* keys[] = {"UP", "RIGHT", "DOWN", "LEFT"};
  std::string id;
  auto timed = [&](auto&& call) {
    const auto start = Clock::now();
    auto res = call();
    r.latencies_ms.push_back(
        std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    ++r.requests;
    if (res && res->status == 404) {
      // the game ended between two polls and its place went to someone's new game: it was
      // stored first (the store's count below says whether anything was lost)
      ++r.evicted;
      id.clear();
      return json();
    }
    if (!res || res->status >= 300) {
      ++r.failures;
      if (r.first_failure.empty())
        r.first_failure = res ? "status " + std::to_string(res->status) + " " + res->body
                              : "no answer: " + httplib::to_string(res.error());
      return json();
    }
    return json::parse(res->body);
  };
  while (Clock::now() < until) {
    if (id.empty()) {
      const json g = timed([&] { return client.Post("/api/game", "{}", "application/json"); });
      if (g.is_null()) break;
      id = g["id"];
      ++r.games;
    }
    const json s = timed([&] { return client.Get(("/api/game/" + id + "/state").c_str()); });
    if (id.empty()) continue;  // evicted
    if (s.is_null()) break;
    if (s["game_over"].get<bool>()) {
      id.clear();
      continue;
    }
    if (rng.Below(5) == 0) {
      const json body = {{"key", keys[rng.Below(4)]}};
      timed([&] {
        return client.Post(("/api/game/" + id + "/key").c_str(), body.dump(), "application/json");
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
  }
  if (!id.empty()) {
    // a game that ends just now is stored as finished, and its Delete is a 404 (evicted)
    timed([&] { return client.Delete(("/api/game/" + id).c_str()); });
  }
  return r;
}

TEST(PlayLoad, ManyPlayersAtOnceKeepThePaceAndLoseNothing) {
  const double seconds = EnvNumber("LTT_PLAY_LOAD_SECONDS", 5);
  const int sessions = static_cast<int>(EnvNumber("LTT_PLAY_LOAD_SESSIONS", 50));
  const int step_ms = 40;
  ltt::testing::TempDir dir;
  const std::string path = dir.File("load.db");
  std::vector<ClientResult> results(static_cast<std::size_t>(sessions));
  PaceStats pace;
  long games_started = 0;
  {
    StudyStore store(path, "test", "test");
    ServerOptions o;
    o.step_ms = step_ms;
    o.table.max_sessions = 64;
    auto server =
        std::make_unique<PlayServer>(testing::TestConfig("importance:t=200", 50), o, &store);
    const int port = server->Start();
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(seconds));
    std::vector<std::thread> threads;
    for (int i = 0; i < sessions; ++i) {
      threads.emplace_back([&, i] {
        // players arrive 10 ms apart: httplib's listen backlog is 5 connections
        std::this_thread::sleep_for(std::chrono::milliseconds(10 * i));
        results[static_cast<std::size_t>(i)] =
            RunClient(port, until, step_ms, static_cast<unsigned>(i + 1));
      });
    }
    for (auto& t : threads) t.join();
    pace = server->pace();
    games_started = server->table().games_started();
    server.reset();
    store.Flush();
    EXPECT_EQ(store.errors(), 0);
    EXPECT_EQ(store.written(), games_started);
  }
  long requests = 0, failures = 0, games = 0;
  std::vector<double> latencies;
  for (const ClientResult& r : results) {
    if (!r.first_failure.empty())
      std::printf("  a client's first failure: %s\n", r.first_failure.c_str());
    requests += r.requests;
    failures += r.failures;
    games += r.games;
    latencies.insert(latencies.end(), r.latencies_ms.begin(), r.latencies_ms.end());
  }
  std::sort(latencies.begin(), latencies.end());
  auto quantile = [&](double q) {
    return latencies.empty()
               ? 0.0
               : latencies[static_cast<std::size_t>(q * static_cast<double>(latencies.size() - 1))];
  };
  // what the store holds: one trial per game, one step line per step the server made
  const ResultStore read = ResultStore::OpenReadOnly(path);
  const std::vector<TrialRecord> trials = read.Load();
  long stored_steps = 0, summary_steps = 0;
  for (const TrialRecord& t : trials) {
    const auto text = read.GetArtifact(StepsArtifactName(t.arm, t.trial));
    ASSERT_TRUE(text.has_value()) << t.arm << " " << t.trial;
    stored_steps += static_cast<long>(std::count(text->begin(), text->end(), '\n')) - 1;
    summary_steps += t.summary["length"].get<long>();
  }
  std::printf(
      "load: %d sessions for %.0f s, step %d ms\n"
      "  requests %ld (%.0f/s), failed %ld; latency ms p50 %.2f p99 %.2f max %.2f\n"
      "  ticks %ld, late %ld, max tick %.2f ms, max lateness %.2f ms, steps %ld (%.0f/s)\n"
      "  games %ld started, %zu stored, %ld step rows stored\n",
      sessions, seconds, step_ms, requests, static_cast<double>(requests) / seconds, failures,
      quantile(0.5), quantile(0.99), latencies.empty() ? 0.0 : latencies.back(), pace.ticks,
      pace.late_ticks, pace.max_tick_ms, pace.max_lateness_ms, pace.steps,
      static_cast<double>(pace.steps) / seconds, games_started, trials.size(), stored_steps);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(games, games_started);
  EXPECT_EQ(static_cast<long>(trials.size()), games_started);
  EXPECT_EQ(stored_steps, pace.steps);
  EXPECT_EQ(summary_steps, pace.steps);
  // a sanitizer build is several times slower: it checks that nothing is lost, not the pace
  if (EnvNumber("LTT_PLAY_LOAD_CHECK_PACE", 1) == 0) return;
  // a tick's own work must fit a step with room to spare; a tick the operating system starts
  // late on a loaded machine (other builds on these 2 cores) is allowed once in 100
  EXPECT_LE(pace.late_ticks * 100, pace.ticks);
  EXPECT_LT(pace.max_tick_ms, step_ms / 2.0);
  EXPECT_LT(quantile(0.99), step_ms);
  EXPECT_GT(static_cast<double>(pace.ticks), seconds * 1000 / step_ms * 0.9);
}

}  // namespace
}  // namespace ltt::play
