// The JSON API over loopback: a server in this process in manual mode (games step only when
// the test asks), driven with httplib's client, so every case is fast and deterministic.
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "play/play_server.h"
#include "play_test_config.h"
#include "temp_dir.h"

namespace ltt::play {
namespace {

using nlohmann::json;
using testing::TestConfig;

struct Server {
  explicit Server(std::shared_ptr<PlayConfig> config, bool manual = true, int max_sessions = 8,
                  StudyStore* store = nullptr,
                  const std::function<void(ServerOptions&)>& tweak = {}) {
    ServerOptions o;
    o.manual = manual;
    o.table.max_sessions = max_sessions;
    if (tweak) tweak(o);
    server = std::make_unique<PlayServer>(config, o, store);
    port = server->Start();
    client = std::make_unique<httplib::Client>("127.0.0.1", port);
  }
  json Post(const std::string& path, const json& body, int expect = 200) {
    auto res = client->Post(path.c_str(), body.dump(), "application/json");
    EXPECT_TRUE(res) << path;
    if (!res) return {};
    EXPECT_EQ(res->status, expect) << path << ": " << res->body;
    return json::parse(res->body);
  }
  json Get(const std::string& path, int expect = 200) {
    auto res = client->Get(path.c_str());
    EXPECT_TRUE(res) << path;
    if (!res) return {};
    EXPECT_EQ(res->status, expect) << path << ": " << res->body;
    return json::parse(res->body);
  }
  std::string NewGame() { return Post("/api/game", json::object(), 201)["id"]; }
  json Step(const std::string& id, int n = 1) {
    return Post("/api/game/" + id + "/step", {{"steps", n}});
  }

  std::unique_ptr<PlayServer> server;
  int port = 0;
  std::unique_ptr<httplib::Client> client;
};

TEST(PlayApi, PageAndMazeComeFromTheServer) {
  Server s(TestConfig("none"));
  auto page = s.client->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas"), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  const json maze = s.Get("/api/maze");
  EXPECT_EQ(maze["nodes"].size(), static_cast<std::size_t>(Maze::A()->num_nodes()));
  EXPECT_EQ(maze["pills"].size(), static_cast<std::size_t>(Maze::A()->num_pills()));
  EXPECT_EQ(s.Get("/api/config")["teacher"], "none");
}

TEST(PlayApi, NewGameStepsWithAKey) {
  Server s(TestConfig("none"));
  const json created = s.Post("/api/game", {{"player", "p7"}}, 201);
  const std::string id = created["id"];
  EXPECT_EQ(created["state"]["step"], 0);
  EXPECT_EQ(created["state"]["player"], "p7");
  const json keyed = s.Post("/api/game/" + id + "/key", {{"key", "RIGHT"}});
  EXPECT_EQ(keyed["key"], "RIGHT");
  EXPECT_EQ(keyed["step"], 0);  // a key alone does not step
  const int x0 = keyed["pacman"]["x"];
  const json stepped = s.Step(id, 8);
  EXPECT_EQ(stepped["step"], 8);
  EXPECT_EQ(stepped["pacman"]["dir"], "RIGHT");
  EXPECT_EQ(stepped["pacman"]["x"], x0 + 8);
  EXPECT_EQ(stepped["score"], 10);  // the first pill right of the start, 6 cells away
  EXPECT_EQ(s.Get("/api/game/" + id + "/state")["step"], 8);
}

TEST(PlayApi, HintAppearsAndBudgetFallsOnlyOnHints) {
  // early advising hints from the first state; budget 2, so steps 0 and 1 are hints
  Server s(TestConfig("early", 2));
  const std::string id = s.NewGame();
  EXPECT_EQ(s.Get("/api/game/" + id + "/state")["budget"]["left"], 2);
  json st = s.Step(id);
  ASSERT_FALSE(st["hint"].is_null());
  EXPECT_EQ(st["hint"]["step"], 0);
  EXPECT_EQ(st["budget"]["left"], 1);
  EXPECT_EQ(st["hints_used"], 1);
  st = s.Step(id);
  EXPECT_EQ(st["budget"]["left"], 0);
  st = s.Step(id, 30);
  EXPECT_EQ(st["budget"]["left"], 0);
  EXPECT_EQ(st["hints_used"], 2);
  EXPECT_TRUE(st["hint"].is_null());  // drawn for --hint-steps steps, then gone

  // importance with a threshold no state reaches: consulted, never hints, budget intact
  Server quiet(TestConfig("importance:t=1000000000", 2));
  const std::string q = quiet.NewGame();
  st = quiet.Step(q, 50);
  EXPECT_EQ(st["budget"]["left"], 2);
  EXPECT_TRUE(st["hint"].is_null());
}

TEST(PlayApi, ObeyModeTakesControl) {
  Server probe(TestConfig("early", 1));
  const std::string p = probe.NewGame();
  const std::string hint = probe.Step(p)["hint"]["move"];
  const std::string against = std::string(MoveName(Opposite(*ParseMove(hint))));
  auto first_move = [&](HintMode mode) {
    Server s(TestConfig("early", 1, mode));
    const std::string id = s.NewGame();
    s.Post("/api/game/" + id + "/key", {{"key", against}});
    return s.Step(id)["pacman"]["dir"].get<std::string>();
  };
  EXPECT_EQ(first_move(HintMode::kObey), hint);
  EXPECT_NE(first_move(HintMode::kHint), hint);
}

TEST(PlayApi, GameOverIsStateAndStopsTheGame) {
  Server s(TestConfig("none"));
  const std::string id = s.NewGame();
  const json st = s.Step(id, 100000);
  EXPECT_TRUE(st["game_over"]);
  EXPECT_EQ(st["lives"], 0);
  EXPECT_FALSE(st["ending"].get<std::string>().empty());
  EXPECT_LT(st["stepped"].get<int>(), 100000);
  EXPECT_EQ(s.Step(id)["stepped"], 0);
}

TEST(PlayApi, PauseStopsStepping) {
  Server s(TestConfig("none"));
  const std::string id = s.NewGame();
  s.Post("/api/game/" + id + "/key", {{"paused", true}});
  EXPECT_EQ(s.Step(id, 5)["step"], 0);
  s.Post("/api/game/" + id + "/key", {{"paused", false}});
  EXPECT_EQ(s.Step(id, 5)["step"], 5);
}

TEST(PlayApi, BadRequestsAre4xxWithAJsonError) {
  Server s(TestConfig("none"));
  const std::string id = s.NewGame();
  const std::string key = "/api/game/" + id + "/key";
  auto status = [&](const std::string& path, const std::string& body,
                    const std::string& type = "application/json") {
    auto res = s.client->Post(path.c_str(), body, type.c_str());
    EXPECT_TRUE(res);
    if (!res) return 0;
    EXPECT_FALSE(json::parse(res->body, nullptr, false).value("error", "").empty()) << res->body;
    return res->status;
  };
  EXPECT_EQ(status(key, "{not json"), 400);
  EXPECT_EQ(status(key, "[1, 2]"), 400);
  EXPECT_EQ(status(key, R"({"key": "NORTH"})"), 400);
  EXPECT_EQ(status(key, R"({"key": "PAUSE"})"), 400);  // a move name, but not a direction
  EXPECT_EQ(status(key, R"({"key": 3})"), 400);
  EXPECT_EQ(status(key, R"({"paused": "yes"})"), 400);
  EXPECT_EQ(status(key, R"({})"), 400);
  EXPECT_EQ(status(key, R"({"key": "UP"})", "text/plain"), 415);
  EXPECT_EQ(status("/api/game/" + id + "/step", R"({"steps": 0})"), 400);
  EXPECT_EQ(status("/api/game/" + id + "/step", R"({"steps": "many"})"), 400);
  EXPECT_EQ(status("/api/game", R"({"player": "../../etc"})"), 400);
  EXPECT_EQ(status("/api/game", std::string(5000, ' ')), 413);
}

TEST(PlayApi, UnknownSessionsAndPathsAre404) {
  Server s(TestConfig("none"));
  const std::string nobody(32, 'a');
  s.Get("/api/game/" + nobody + "/state", 404);
  s.Post("/api/game/" + nobody + "/key", {{"key", "UP"}}, 404);
  s.Post("/api/game/" + nobody + "/step", {{"steps", 1}}, 404);
  s.Get("/api/game/short/state", 404);
  s.Get("/index.html", 404);
  s.Get("/../../etc/passwd", 404);
  s.Get("/data/play/index.html", 404);
  auto res = s.client->Delete(("/api/game/" + nobody).c_str());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
}

TEST(PlayApi, EndedGameIsGone) {
  Server s(TestConfig("none"));
  const std::string id = s.NewGame();
  auto res = s.client->Delete(("/api/game/" + id).c_str());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  s.Get("/api/game/" + id + "/state", 404);
}

TEST(PlayApi, SessionLimitIs503UntilAGameIsOver) {
  Server s(TestConfig("none"), true, 2);
  const std::string a = s.NewGame();
  s.NewGame();
  EXPECT_FALSE(s.Post("/api/game", json::object(), 503)["error"].get<std::string>().empty());
  s.Step(a, 100000);  // over and stored: its place goes to the next new game
  s.NewGame();
  s.Post("/api/game", json::object(), 503);
}

TEST(PlayApi, OtherHostNamesAreRefused) {
  Server s(TestConfig("none"));
  httplib::Headers rebound = {{"Host", "attacker.example:80"}};
  auto res = s.client->Get("/api/maze", rebound);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 403);
}

TEST(PlayApi, OnlyLoopbackNamesAndAddressesWithTheServedPortPass) {
  Server s(TestConfig("none"));
  const std::string port = std::to_string(s.port);
  auto status = [&](const std::string& host) {
    auto res =
        s.client->Post("/api/game", httplib::Headers{{"Host", host}}, "{}", "application/json");
    EXPECT_TRUE(res) << host;
    return res ? res->status : 0;
  };
  for (const std::string& ok :
       {"127.0.0.1:" + port, "localhost:" + port, "LOCALHOST:" + port, "LocalHost:" + port,
        "127.1.2.3:" + port, "127.255.255.255:" + port, "[::1]:" + port})
    EXPECT_EQ(status(ok), 201) << ok;
  // a DNS name that starts like a loopback address is what a rebinding attack uses
  const std::vector<std::string> refused = {"127.attacker.example:" + port,
                                            "127.0.0.1.attacker.example:" + port,
                                            "127.0.0.1.:" + port,
                                            "localhost.:" + port,
                                            "localhost.attacker.example:" + port,
                                            "127.0.0.256:" + port,
                                            "127.0.0.01:" + port,
                                            "127.0.1:" + port,
                                            "127.1:" + port,
                                            "0127.0.0.1:" + port,
                                            "128.0.0.1:" + port,
                                            "[::2]:" + port,
                                            "[127.0.0.1]:" + port,
                                            "::1:" + port,
                                            "127.0.0.1",
                                            "localhost",
                                            "[::1]",
                                            "127.0.0.1:" + port + "0",
                                            "127.0.0.1:0" + port,
                                            "127.0.0.1:",
                                            "127.0.0.1:1",
                                            "127.0.0.1:+" + port,
                                            ""};
  for (const std::string& bad : refused) EXPECT_EQ(status(bad), 403) << "'" << bad << "'";
  EXPECT_TRUE(IsLoopbackHostHeader("localhost", 80));
  EXPECT_FALSE(IsLoopbackHostHeader("localhost", 8080));
  EXPECT_TRUE(IsLoopbackHost("::1"));
  EXPECT_TRUE(IsLoopbackHost("127.0.0.1"));
  EXPECT_FALSE(IsLoopbackHost("127.example"));
  EXPECT_FALSE(IsLoopbackHost("0.0.0.0"));
}

// A raw connection to the server, for what httplib's client would not send.
struct RawConnection {
  explicit RawConnection(int port) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawConnection() {
    if (fd >= 0) ::close(fd);
  }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  bool Send(const std::string& bytes) {
    return ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }
  // True when the server closed the connection within `ms` (whatever it answered first).
  bool ClosedWithin(int ms, std::string* answer = nullptr) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    char buf[4096];
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return true;
      if (answer) answer->append(buf, static_cast<std::size_t>(n));
    }
    return false;
  }
  int fd = -1;
  bool connected = false;
};

TEST(PlayApi, ChunkedAndCompressedBodiesAreCappedToo) {
  Server s(TestConfig("none"));
  const std::string head = "POST /api/game HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) +
                           "\r\nContent-Type: application/json\r\n";
  // a small chunked body is read as any other
  {
    RawConnection c(s.port);
    ASSERT_TRUE(c.connected);
    ASSERT_TRUE(c.Send(head + "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n"
                              "2\r\n{}\r\n0\r\n\r\n"));
    std::string answer;
    EXPECT_TRUE(c.ClosedWithin(5000, &answer));
    EXPECT_EQ(answer.rfind("HTTP/1.1 201", 0), 0u) << answer.substr(0, 200);
  }
  // a chunked body just over max_body: 413 from the handler
  {
    RawConnection c(s.port);
    const std::string body = "{\"player\": \"" + std::string(5000, 'a') + "\"}";
    char size[16];
    std::snprintf(size, sizeof size, "%zx", body.size());
    ASSERT_TRUE(c.Send(head + "Transfer-Encoding: chunked\r\n\r\n" + size + "\r\n" + body +
                       "\r\n0\r\n\r\n"));
    std::string answer;
    c.ClosedWithin(2000, &answer);
    EXPECT_EQ(answer.rfind("HTTP/1.1 413", 0), 0u) << answer.substr(0, 200);
  }
  // an endless chunked body: answered 413 and cut off long before it ends (httplib alone
  // would buffer all of it: 300 MiB grew the server by 300 MB)
  {
    RawConnection c(s.port);
    ASSERT_TRUE(c.Send(head + "Transfer-Encoding: chunked\r\n\r\n"));
    const std::string chunk = "10000\r\n" + std::string(0x10000, ' ') + "\r\n";
    std::size_t sent = 0;
    std::string answer;
    bool closed = false;
    while (sent < (std::size_t{256} << 20)) {
      pollfd p{c.fd, POLLIN | POLLOUT, 0};
      ASSERT_GT(::poll(&p, 1, 5000), 0) << "the server neither reads nor answers";
      if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
        closed = c.ClosedWithin(2000, &answer);
        break;
      }
      const ssize_t n = ::send(c.fd, chunk.data(), chunk.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0 && errno != EAGAIN) break;
      if (n > 0) sent += static_cast<std::size_t>(n);
    }
    EXPECT_TRUE(closed);
    EXPECT_EQ(answer.rfind("HTTP/1.1 413", 0), 0u) << answer.substr(0, 200);
    EXPECT_LT(sent, std::size_t{64} << 20) << "the server read " << sent << " bytes of one body";
  }
  // a compressed body could inflate past any limit: refused
  {
    RawConnection c(s.port);
    ASSERT_TRUE(c.Send(head + "Content-Encoding: gzip\r\nContent-Length: 2\r\n\r\n{}"));
    std::string answer;
    c.ClosedWithin(2000, &answer);
    EXPECT_EQ(answer.rfind("HTTP/1.1 415", 0), 0u) << answer.substr(0, 200);
  }
  // endless headers are capped as well
  {
    RawConnection c(s.port);
    std::string many =
        "GET /api/config HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\n";
    for (int i = 0; i < 4000; ++i)
      many += "X-Filler-" + std::to_string(i) + ": " + std::string(40, 'x') + "\r\n";
    c.Send(many);
    EXPECT_TRUE(c.ClosedWithin(3000));
  }
  // and the server still answers
  EXPECT_EQ(s.Get("/api/config")["teacher"], "none");
}

TEST(PlayApi, SlowClientsAreCutOffAndHoldUpNoOne) {
  // 30 slow clients against a server for 8 games: 15 connect and send nothing, 15 trickle a
  // request a byte at a time, each byte within the read timeout but the whole far too slow
  Server s(TestConfig("none"), true, 8, nullptr, [](ServerOptions& o) {
    o.read_timeout_ms = 400;
    o.request_timeout_ms = 1000;
    o.keep_alive_ms = 1000;
  });
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < 30; ++i) {
    slow.push_back(std::make_unique<RawConnection>(s.port));
    ASSERT_TRUE(slow.back()->connected);
  }
  const std::string request =
      "GET /api/config HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\n\r\n";
  std::atomic<bool> stop{false};
  std::thread trickle([&] {
    for (std::size_t k = 0; k < request.size() && !stop; ++k) {
      for (std::size_t i = 15; i < slow.size(); ++i) slow[i]->Send(request.substr(k, 1));
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // meanwhile a player is answered at once, every time
  httplib::Client player("127.0.0.1", s.port);
  player.set_keep_alive(false);  // a new connection each time: a worker each time
  double slowest_ms = 0;
  for (int i = 0; i < 20; ++i) {
    const auto start = std::chrono::steady_clock::now();
    auto res = player.Get("/api/config");
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200);
    slowest_ms = std::max(slowest_ms, ms);
  }
  EXPECT_LT(slowest_ms, 500) << "a player waited behind the slow clients";
  // and the slow clients are cut off: the silent ones after the keep-alive time, the
  // trickling ones at the request's deadline
  for (std::size_t i = 0; i < slow.size(); ++i)
    EXPECT_TRUE(slow[i]->ClosedWithin(4000)) << "slow client " << i << " still connected";
  stop = true;
  trickle.join();
  EXPECT_EQ(s.Get("/api/config")["teacher"], "none");
}

TEST(PlayApi, StepRouteOnlyInManualMode) {
  Server s(TestConfig("none"), /*manual=*/false);
  const std::string id = s.NewGame();
  s.Post("/api/game/" + id + "/step", {{"steps", 1}}, 403);
}

TEST(PlayApi, PacedGamesAdvanceByThemselves) {
  Server s(TestConfig("none"), /*manual=*/false);
  const std::string id = s.NewGame();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const int step = s.Get("/api/game/" + id + "/state")["step"];
  // 10 at 40 ms a step; room for a loaded machine, but far from "as fast as it can"
  EXPECT_GE(step, 3);
  EXPECT_LE(step, 25);
}

TEST(PlayApi, GamesGoToTheStore) {
  ltt::testing::TempDir dir;
  const std::string path = dir.File("study.db");
  {
    StudyStore store(path, "test", "test");
    Server s(TestConfig("early", 3), true, 8, &store);
    const std::string a = s.NewGame();
    s.Step(a, 100000);
    const std::string b = s.NewGame();
    s.Step(b, 10);
    s.server.reset();  // stopping abandons b: it is stored too, as failed
    store.Flush();
    EXPECT_EQ(store.written(), 2);
  }
  const std::vector<TrialRecord> trials = ResultStore::OpenReadOnly(path).Load();
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_FALSE(trials[0].failed);
  EXPECT_EQ(trials[0].summary["advice_used"], 3);
  EXPECT_TRUE(trials[1].failed);
  EXPECT_EQ(trials[1].episodes.at(0).length, 10);
}

}  // namespace
}  // namespace ltt::play
