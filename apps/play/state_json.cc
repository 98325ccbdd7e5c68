#include "play/state_json.h"

namespace ltt::play {

nlohmann::json MazeJson(const Maze& maze) {
  nlohmann::json nodes = nlohmann::json::array();
  for (int n = 0; n < maze.num_nodes(); ++n) nodes.push_back({maze.x(n), maze.y(n)});
  nlohmann::json pills = nlohmann::json::array(), power = nlohmann::json::array();
  for (int k = 0; k < maze.num_pills(); ++k) pills.push_back(maze.pill_node(k));
  for (int k = 0; k < maze.num_power_pills(); ++k) power.push_back(maze.power_pill_node(k));
  return {{"name", maze.name()},
          {"width", maze.width()},
          {"height", maze.height()},
          {"nodes", std::move(nodes)},
          {"lair", maze.lair()},
          {"pacman_start", maze.pacman_start()},
          {"ghost_start", maze.ghost_start()},
          {"pills", std::move(pills)},
          {"power_pills", std::move(power)}};
}

nlohmann::json StateJson(const PlaySession& session) {
  const GameState& s = session.state();
  const Maze& maze = session.config().game->maze();
  nlohmann::json ghosts = nlohmann::json::array();
  for (const GhostState& g : s.ghosts) {
    ghosts.push_back({{"x", maze.x(g.node)},
                      {"y", maze.y(g.node)},
                      {"edible", g.edible()},
                      {"edible_time", g.edible_time},
                      {"lair", g.in_lair()},
                      {"lair_time", g.lair_time}});
  }
  std::string pills(static_cast<std::size_t>(maze.num_pills()), '0');
  for (int k = 0; k < maze.num_pills(); ++k)
    if (s.pills.test(k)) pills[static_cast<std::size_t>(k)] = '1';
  std::string power(static_cast<std::size_t>(maze.num_power_pills()), '0');
  for (int k = 0; k < maze.num_power_pills(); ++k)
    if (s.power_pill_present(k)) power[static_cast<std::size_t>(k)] = '1';
  nlohmann::json j = {{"step", s.total_time},
                      {"score", s.score},
                      {"lives", session.over() ? 0 : s.lives},
                      {"game_over", session.over()},
                      {"complete", session.complete()},
                      {"ending", session.ending()},
                      {"paused", session.paused()},
                      {"key", MoveName(session.key())},
                      {"pacman",
                       {{"node", s.pacman_node},
                        {"x", maze.x(s.pacman_node)},
                        {"y", maze.y(s.pacman_node)},
                        {"dir", MoveName(s.pacman_last_move)}}},
                      {"ghosts", std::move(ghosts)},
                      {"pills", std::move(pills)},
                      {"power_pills", std::move(power)},
                      {"hints_used", session.hints_used()},
                      {"hints_followed", session.hints_followed()},
                      {"teacher", session.config().teacher.text},
                      {"mode", HintModeName(session.config().mode)},
                      {"condition", session.config().Condition()},
                      {"player", session.player()},
                      {"agent", session.config().agent.has_value()},
                      {"seed", std::to_string(session.seed())}};
  if (const auto& h = session.hint())
    j["hint"] = {{"move", MoveName(h->move)}, {"step", h->step}, {"until", h->until}};
  else
    j["hint"] = nullptr;
  if (const auto left = session.budget_left())
    j["budget"] = {{"total", session.config().budget}, {"left", *left}};
  else
    j["budget"] = nullptr;
  return j;
}

}  // namespace ltt::play
