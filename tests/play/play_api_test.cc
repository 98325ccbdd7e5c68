// The JSON API over loopback: a server in this process in manual mode (games step only when
// the test asks), driven with httplib's client, so every case is fast and deterministic.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "ltt/play/play_server.h"
#include "play_test_config.h"
#include "temp_dir.h"

namespace ltt::play {
namespace {

using nlohmann::json;
using testing::TestConfig;

struct Server {
  explicit Server(std::shared_ptr<PlayConfig> config, bool manual = true, int max_sessions = 8,
                  StudyStore* store = nullptr) {
    ServerOptions o;
    o.manual = manual;
    o.table.max_sessions = max_sessions;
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
