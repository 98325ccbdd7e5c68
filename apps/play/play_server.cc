#include "play/play_server.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <mutex>
#include <regex>
#include <string_view>

#include "ltt/core/error.h"
#include "play/guarded_http.h"
#include "play/play_page.inc"
#include "play/state_json.h"

namespace ltt::play {
namespace {

using httplib::Request;
using httplib::Response;
using Clock = std::chrono::steady_clock;

constexpr const char* kJson = "application/json";
// a game id in a path: 32 hex digits (SessionTable::NewId); anything else matches no route
constexpr const char* kId = "([0-9a-f]{32})";
// room for a request's line and headers beside its body (ServerOptions::max_body)
constexpr std::size_t kHeaderBytes = 64 * 1024;

void SendJson(Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(), kJson);
}

void SendError(Response& res, int status, const std::string& message) {
  SendJson(res, status, {{"error", message}});
}

std::string ReasonOf(int status) {
  switch (status) {
    case 404:
      return "not found: this server has only its page (/) and its /api/ routes";
    case 405:
      return "method not allowed";
    case 413:
      return "request too large";
    case 408:
      return "request timed out (sent too slowly)";
    case 411:
      return "length required";
    case 400:
      return "bad request";
    case 415:
      return "unsupported media type";
    default:
      return "error " + std::to_string(status);
  }
}

// The body of a POST as a JSON object; on failure answers 415 or 400 and returns nullopt.
std::optional<nlohmann::json> JsonBody(const Request& req, Response& res, std::size_t max_body,
                                       bool may_be_empty) {
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind(kJson, 0) != 0) {
    SendError(res, 415, "expected Content-Type application/json");
    return std::nullopt;
  }
  // a chunked body is not capped by httplib's payload_max_length: the bytes a connection
  // reads are (GuardedServer), and here the body itself
  if (req.body.size() > max_body) {
    SendError(res, 413, "request body larger than " + std::to_string(max_body) + " bytes");
    return std::nullopt;
  }
  if (req.body.empty()) {
    if (may_be_empty) return nlohmann::json::object();
    SendError(res, 400, "expected a JSON object in the body");
    return std::nullopt;
  }
  nlohmann::json j = nlohmann::json::parse(req.body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    SendError(res, 400, "the body is not a JSON object");
    return std::nullopt;
  }
  return j;
}

bool LowerEquals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return true;
}

// A dotted quad of four decimal parts 0..255 without leading zeros ("127.0.0.1"); its first
// part in `first`.
bool IsDottedQuad(std::string_view s, int* first) {
  int parts = 0;
  std::size_t i = 0;
  while (parts < 4) {
    const std::size_t start = i;
    int value = 0;
    while (i < s.size() && i - start < 3 && s[i] >= '0' && s[i] <= '9')
      value = value * 10 + (s[i++] - '0');
    const std::size_t digits = i - start;
    if (digits == 0 || (digits > 1 && s[start] == '0') || value > 255) return false;
    if (parts == 0) *first = value;
    ++parts;
    if (parts < 4) {
      if (i >= s.size() || s[i] != '.') return false;
      ++i;
    }
  }
  return i == s.size();
}

}  // namespace

bool IsLoopbackHost(const std::string& host) {
  if (LowerEquals(host, "localhost")) return true;
  int first = -1;
  if (IsDottedQuad(host, &first)) return first == 127;
  in6_addr six{};
  return inet_pton(AF_INET6, host.c_str(), &six) == 1 && IN6_IS_ADDR_LOOPBACK(&six);
}

bool IsLoopbackHostHeader(const std::string& header, int port) {
  std::string name, port_text;
  if (!header.empty() && header[0] == '[') {
    const auto end = header.find(']');
    if (end == std::string::npos) return false;
    name = header.substr(1, end - 1);
    if (name.find(':') == std::string::npos) return false;  // only IPv6 goes in brackets
    const std::string rest = header.substr(end + 1);
    if (!rest.empty() && rest[0] != ':') return false;
    port_text = rest.empty() ? "" : rest.substr(1);
    if (rest == ":") return false;
  } else {
    const auto colon = header.find(':');
    name = header.substr(0, colon);
    if (colon != std::string::npos) {
      port_text = header.substr(colon + 1);
      if (port_text.empty()) return false;
    }
    if (name.find(':') != std::string::npos) return false;
  }
  if (port_text.empty()) {
    if (port != 80) return false;  // a browser leaves out only the default port
  } else {
    if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos ||
        (port_text.size() > 1 && port_text[0] == '0') || std::stoi(port_text) != port)
      return false;
  }
  return IsLoopbackHost(name);
}

namespace {

bool ValidPlayer(const std::string& p) {
  if (p.empty() || p.size() > 64) return false;
  for (const char c : p)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
      return false;
  return true;
}

// The limits of every connection (guarded_http.h): a request may be as large as its body
// limit plus room for the request line and headers (a browser's cookies and all).
ConnectionLimits LimitsOf(const ServerOptions& o) {
  ConnectionLimits l;
  l.read_timeout = std::chrono::milliseconds(o.read_timeout_ms);
  l.request_timeout = std::chrono::milliseconds(o.request_timeout_ms);
  l.write_timeout = std::chrono::milliseconds(o.request_timeout_ms);
  l.keep_alive = std::chrono::milliseconds(o.keep_alive_ms);
  l.max_request_bytes = o.max_body + kHeaderBytes;
  l.max_threads = static_cast<std::size_t>(o.max_threads);
  return l;
}

}  // namespace

struct PlayServer::Impl {
  explicit Impl(const ConnectionLimits& limits) : http(limits) {}
  GuardedServer http;
  mutable std::mutex pace_mutex;
  PaceStats pace;
};

PlayServer::PlayServer(std::shared_ptr<const PlayConfig> config, ServerOptions options,
                       StudyStore* store)
    : config_(config),
      options_([&] {
        options.table.step_ms = options.step_ms;
        return options;
      }()),
      store_(store),
      table_(config, options_.table, store),
      impl_(std::make_unique<Impl>(LimitsOf(options_))) {
  ConfigureConnections();
  RoutePages();
  RouteNewGames();
  RouteGameControls();
}

// Limits, headers and error answers of every connection.
void PlayServer::ConfigureConnections() {
  httplib::Server& http = impl_->http;
  // a kept-alive connection holds a worker thread while it lasts (a page keeps one or two
  // open): the workers grow with the connections, and slow ones are cut off (guarded_http.h)
  http.set_payload_max_length(options_.max_body);
  http.set_tcp_nodelay(true);  // a small answer must not wait for the last one's ACK
  http.set_keep_alive_max_count(100000);
  const bool loopback = IsLoopbackHost(options_.host);
  http.set_pre_routing_handler([this, loopback](const Request& req, Response& res) {
    // port_ is the bound port (options_.port may be 0: any free one)
    if (loopback && !IsLoopbackHostHeader(req.get_header_value("Host"), port_)) {
      if (ConnectionState* c = CurrentConnection()) c->close = true;  // its body is unread
      SendError(res, 403,
                "this server answers only requests to a loopback host name (localhost, "
                "127.x.y.z or [::1]) with its port " +
                    std::to_string(port_));
      return httplib::Server::HandlerResponse::Handled;
    }
    // a compressed body would be inflated past every limit: the page never sends one
    if (req.has_header("Content-Encoding")) {
      if (ConnectionState* c = CurrentConnection()) c->close = true;
      SendError(res, 415, "a compressed request body (Content-Encoding) is not accepted");
      return httplib::Server::HandlerResponse::Handled;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  http.set_error_handler(httplib::Server::HandlerWithResponse([](const Request&, Response& res) {
    // httplib says 400 for a body it could not read: say why when the connection knows
    if (const ConnectionState* c = CurrentConnection(); c && res.status == 400) {
      if (c->over_limit) res.status = 413;
      if (c->timed_out) res.status = 408;
    }
    if (const ConnectionState* c = CurrentConnection();
        c && (c->over_limit || c->timed_out || c->close))
      res.set_header("Connection", "close");
    if (res.body.empty()) SendError(res, res.status, ReasonOf(res.status));
    return httplib::Server::HandlerResponse::Handled;
  }));
  http.set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = std::string("internal error: ") + e.what();
    } catch (...) {
    }
    SendError(res, 500, what);
  });
}

// The page, the maze, the configuration and the statistics.
void PlayServer::RoutePages() {
  httplib::Server& http = impl_->http;
  http.Get("/", [](const Request&, Response& res) {
    res.set_header("Content-Security-Policy",
                   "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                   "connect-src 'self'; img-src 'self' data:");
    res.set_content(std::string(kPlayPage), "text/html; charset=utf-8");
  });
  const nlohmann::json maze = MazeJson(config_->game->maze());
  http.Get("/api/maze", [maze](const Request&, Response& res) { SendJson(res, 200, maze); });
  http.Get("/api/config", [this](const Request&, Response& res) {
    const PlayConfig& c = *config_;
    SendJson(res, 200,
             {{"teacher", c.teacher.text},
              {"mode", HintModeName(c.mode)},
              {"condition", c.Condition()},
              {"budget", c.advising() ? nlohmann::json(c.budget) : nlohmann::json(nullptr)},
              {"step_ms", options_.step_ms},
              {"manual", options_.manual},
              {"agent", c.agent ? nlohmann::json(c.agent_name) : nlohmann::json(nullptr)},
              {"player", c.player},
              {"hint_steps", c.hint_steps},
              {"recording", store_ != nullptr}});
  });
  http.Get("/api/stats",
           [this](const Request&, Response& res) { SendJson(res, 200, StatsJson()); });
}

// Starting a game and reading its state.
void PlayServer::RouteNewGames() {
  httplib::Server& http = impl_->http;
  http.Post("/api/game", [this](const Request& req, Response& res) {
    const auto body = JsonBody(req, res, options_.max_body, true);
    if (!body) return;
    std::string player;
    if (body->contains("player")) {
      const nlohmann::json& p = (*body)["player"];
      if (!p.is_string() || !ValidPlayer(p.get<std::string>()))
        return SendError(res, 400, "player: expected 1 to 64 letters, digits, '-', '_' or '.'");
      player = p.get<std::string>();
    }
    const auto id = table_.Create(player);
    if (!id)
      return SendError(res, 503,
                       "too many games at once (--max-sessions " +
                           std::to_string(options_.table.max_sessions) + "): try again later");
    nlohmann::json state;
    table_.With(*id, [&](PlaySession& s) { state = StateJson(s); });
    SendJson(res, 201, {{"id", *id}, {"state", state}});
  });

  http.Get(std::string("/api/game/") + kId + "/state", [this](const Request& req, Response& res) {
    nlohmann::json state;
    if (!table_.With(req.matches[1], [&](PlaySession& s) { state = StateJson(s); }))
      return SendError(res, 404, "no such game (it ended long ago or never existed)");
    SendJson(res, 200, state);
  });
}

// Keys, pauses, manual steps and leaving a game.
void PlayServer::RouteGameControls() {
  httplib::Server& http = impl_->http;
  http.Post(std::string("/api/game/") + kId + "/key", [this](const Request& req, Response& res) {
    const auto body = JsonBody(req, res, options_.max_body, false);
    if (!body) return;
    std::optional<Move> key;
    std::optional<bool> paused;
    if (body->contains("key")) {
      const nlohmann::json& k = (*body)["key"];
      const std::optional<Move> m = k.is_string() ? ParseMove(k.get<std::string>()) : std::nullopt;
      if (!m || !IsDirection(*m))
        return SendError(res, 400, "key: expected \"UP\", \"RIGHT\", \"DOWN\" or \"LEFT\"");
      key = *m;
    }
    if (body->contains("paused")) {
      const nlohmann::json& p = (*body)["paused"];
      if (!p.is_boolean()) return SendError(res, 400, "paused: expected true or false");
      paused = p.get<bool>();
    }
    if (!key && !paused) return SendError(res, 400, "expected \"key\" or \"paused\"");
    nlohmann::json state;
    const bool found = table_.With(req.matches[1], [&](PlaySession& s) {
      if (key && !s.config().agent) s.SetKey(*key);  // an agent's moves are its own
      if (paused) s.SetPaused(*paused);
      state = StateJson(s);
    });
    if (!found) return SendError(res, 404, "no such game");
    SendJson(res, 200, state);
  });

  http.Post(std::string("/api/game/") + kId + "/step", [this](const Request& req, Response& res) {
    if (!options_.manual)
      return SendError(res, 403, "games step at the server's pace; /step is for --manual-step");
    const auto body = JsonBody(req, res, options_.max_body, true);
    if (!body) return;
    int steps = 1;
    if (body->contains("steps")) {
      const nlohmann::json& n = (*body)["steps"];
      if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > 100000)
        return SendError(res, 400, "steps: expected an integer from 1 to 100000");
      steps = n.get<int>();
    }
    nlohmann::json state;
    int done = 0;
    const bool found = table_.With(req.matches[1], [&](PlaySession& s) {
      while (done < steps && s.Step()) ++done;
      state = StateJson(s);
    });
    if (!found) return SendError(res, 404, "no such game");
    {
      std::lock_guard lock(impl_->pace_mutex);
      impl_->pace.steps += done;
    }
    state["stepped"] = done;
    SendJson(res, 200, state);
  });

  http.Delete(std::string("/api/game/") + kId, [this](const Request& req, Response& res) {
    if (!table_.Remove(req.matches[1], "left")) return SendError(res, 404, "no such game");
    SendJson(res, 200, {{"ended", true}});
  });
}

PlayServer::~PlayServer() {
  Stop();
  if (background_.joinable()) background_.join();
  if (keeper_.joinable()) keeper_.join();
  table_.AbandonAll("server stopped");
}

int PlayServer::Bind() {
  httplib::Server& http = impl_->http;
  const int port = options_.port == 0
                       ? http.bind_to_any_port(options_.host)
                       : (http.bind_to_port(options_.host, options_.port) ? options_.port : -1);
  if (port < 0)
    throw Error("cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                " (address in use, not an address of this machine, or not allowed)");
  port_ = port;
  return port;
}

void PlayServer::Run() {
  if (port_ < 0) Bind();
  keeper_ = std::thread([this] { Keep(); });
  if (!stopping_) impl_->http.listen_after_bind();
  stopping_ = true;
  keeper_.join();
}

int PlayServer::Start() {
  const int port = Bind();
  background_ = std::thread([this] { Run(); });
  // the server is ready once it listens; Stop() before then would be lost
  while (!impl_->http.is_running() && !stopping_)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return port;
}

void PlayServer::Stop() {
  stopping_ = true;
  impl_->http.stop();
}

void PlayServer::Keep() {
  const auto step = std::chrono::milliseconds(options_.step_ms);
  auto deadline = Clock::now() + step;
  auto next_sweep = Clock::now() + std::chrono::seconds(1);
  while (!stopping_) {
    if (options_.manual) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } else {
      std::this_thread::sleep_until(deadline);
      const auto start = Clock::now();
      const int stepped = table_.Tick();
      const auto end = Clock::now();
      const double tick_ms = std::chrono::duration<double, std::milli>(end - start).count();
      const double late_ms = std::chrono::duration<double, std::milli>(end - deadline).count();
      {
        std::lock_guard lock(impl_->pace_mutex);
        PaceStats& p = impl_->pace;
        ++p.ticks;
        p.steps += stepped;
        p.max_tick_ms = std::max(p.max_tick_ms, tick_ms);
        p.max_lateness_ms = std::max(p.max_lateness_ms, late_ms);
        if (end > deadline + step) ++p.late_ticks;
      }
      deadline += step;
      // behind by more than a step (the machine was suspended, say): start the pace again
      // rather than running a burst of steps no one could follow
      if (Clock::now() > deadline + step) deadline = Clock::now() + step;
    }
    if (Clock::now() >= next_sweep) {
      table_.ExpireIdle();
      next_sweep = Clock::now() + std::chrono::seconds(1);
    }
  }
}

PaceStats PlayServer::pace() const {
  std::lock_guard lock(impl_->pace_mutex);
  return impl_->pace;
}

nlohmann::json PlayServer::StatsJson() const {
  const PaceStats p = pace();
  nlohmann::json j = {{"sessions", table_.size()},
                      {"max_sessions", options_.table.max_sessions},
                      {"games_started", table_.games_started()},
                      {"games_ended", table_.games_ended()},
                      {"step_ms", options_.step_ms},
                      {"manual", options_.manual},
                      {"ticks", p.ticks},
                      {"late_ticks", p.late_ticks},
                      {"steps", p.steps},
                      {"max_tick_ms", p.max_tick_ms},
                      {"max_lateness_ms", p.max_lateness_ms}};
  if (store_) {
    j["games_stored"] = store_->written();
    j["store_errors"] = store_->errors();
  } else {
    j["games_stored"] = nullptr;
    j["store_errors"] = nullptr;
  }
  return j;
}

}  // namespace ltt::play
