// The web server of `ltt play`: the one page and its JSON API, nothing else (no file is
// ever served from disk). Routes (docs/human-study.md has the full list):
//   GET  /                         the page (HTML, canvas and JavaScript, built in)
//   GET  /api/maze, /api/config    the maze's nodes and pills; the server's settings
//   POST /api/game                 a new game -> {id, state}           (503 when full)
//   GET  /api/game/ID/state        the game's state
//   POST /api/game/ID/key          {"key": "UP"|"RIGHT"|"DOWN"|"LEFT"} or {"paused": bool}
//   POST /api/game/ID/step         {"steps": n}: only in manual mode (tests step the game)
//   DELETE /api/game/ID            ends the game (stored as abandoned if not over)
//   GET  /api/stats                sessions, games, and how well the pace was kept
// Every error is a 4xx (5xx for a bug) with {"error": "..."}; a POST must be JSON
// (Content-Type application/json, so another web site cannot post to it from a form), and
// bodies over max_body bytes get 413, however they are sent (chunked too; a compressed body
// gets 415). Bound to loopback, it answers only requests whose Host is a loopback name or
// address with the served port: localhost (in any case), a dotted quad 127.x.y.z or [::1]
// (so a web page cannot reach it by rebinding a DNS name such as 127.attacker.example).
// A request must arrive within request_timeout_ms of its first byte (a slow or stalled
// client is cut off and its connection closed), and every connection gets a worker of its
// own, so slow clients never hold up the others (guarded_http.h).
#pragma once

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "play/session_table.h"

namespace ltt::play {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;         // 0: any free port
  int step_ms = 40;     // one step of every game this often
  bool manual = false;  // no pace: games step only on POST .../step (tests)
  std::size_t max_body = 4096;
  int read_timeout_ms = 2000;     // the longest wait for a request's next byte
  int request_timeout_ms = 5000;  // a whole request (and a whole answer)
  int keep_alive_ms = 5000;       // an idle kept-alive connection is closed after this
  int max_threads = 512;          // connections served at once (more wait for a worker)
  TableOptions table;             // its step_ms is set from step_ms
};

// How well the pace was kept: a tick is late when it ends after its deadline plus step_ms,
// that is when some game waited more than one step for its next.
struct PaceStats {
  long ticks = 0, late_ticks = 0, steps = 0;
  double max_tick_ms = 0, max_lateness_ms = 0;
};

// True for "localhost" (in any case), a dotted quad 127.x.y.z (four decimal parts of 0..255,
// no leading zeros) and the IPv6 loopback address ("::1"); "127.attacker.example" is no
// loopback host.
bool IsLoopbackHost(const std::string& host);
// A Host header naming a loopback host with `port` ("127.0.0.1:8765", "LOCALHOST:8765",
// "[::1]:8765"; no port only when `port` is 80).
bool IsLoopbackHostHeader(const std::string& header, int port);

class PlayServer {
 public:
  // `store` may be null; it must outlive the server.
  PlayServer(std::shared_ptr<const PlayConfig> config, ServerOptions options, StudyStore* store);
  ~PlayServer();  // stops, abandons and stores the running games
  PlayServer(const PlayServer&) = delete;
  PlayServer& operator=(const PlayServer&) = delete;

  // Binds the listening socket; returns the port. Throws ltt::Error naming host and port.
  int Bind();
  // Serves until Stop() (from another thread or a signal's waiter); the pace keeper and the
  // idle sweeper run beside it.
  void Run();
  // Bind() then Run() on a background thread (for tests); returns the port.
  int Start();
  void Stop();

  int port() const { return port_; }
  SessionTable& table() { return table_; }
  PaceStats pace() const;
  nlohmann::json StatsJson() const;

 private:
  struct Impl;
  // the constructor's stages: the HTTP server's settings, then its routes
  void ConfigureConnections();
  void RoutePages();
  void RouteNewGames();
  void RouteGameControls();
  void Keep();  // the pace keeper and idle sweeper

  std::shared_ptr<const PlayConfig> config_;
  ServerOptions options_;
  StudyStore* store_;
  SessionTable table_;
  std::unique_ptr<Impl> impl_;
  int port_ = -1;
  std::atomic<bool> stopping_{false};
  std::thread keeper_, background_;
};

}  // namespace ltt::play
