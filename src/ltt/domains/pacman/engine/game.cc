#include "ltt/domains/pacman/engine/game.h"

#include <cmath>

#include "ltt/core/check.h"

namespace ltt {

Game::Game(std::shared_ptr<const Maze> maze, Rules rules) : maze_(std::move(maze)), rules_(rules) {
  LTT_CHECK(maze_ != nullptr);
  rules_.Validate();
  LTT_CHECK_LE(maze_->num_pills(), 256);
}

GameState Game::NewGame() const {
  GameState s;
  s.pacman_node = maze_->pacman_start();
  s.pacman_last_move = Move::kLeft;
  s.lives = rules_.lives;
  for (int k = 0; k < maze_->num_pills(); ++k) s.pills.set(k);
  s.power_pills = static_cast<std::uint8_t>((1u << maze_->num_power_pills()) - 1u);
  for (int g = 0; g < kNumGhosts; ++g) {
    GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    ghost.node = static_cast<std::int16_t>(maze_->lair());
    ghost.edible_time = 0;
    ghost.lair_time =
        static_cast<std::int16_t>(rules_.initial_lair_times[static_cast<std::size_t>(g)]);
    ghost.last_move = Move::kNeutral;
  }
  return s;
}

bool Game::NeedsDecision(const GhostState& ghost) const {
  if (ghost.lair_time > 0) return false;
  const bool at_choice = maze_->is_junction(ghost.node) ||
                         (ghost.last_move == Move::kNeutral && ghost.node == maze_->ghost_start());
  return at_choice && (ghost.edible_time == 0 || ghost.edible_time % 2 == 1);
}

void Game::ResetAfterCapture(GameState& state) const {
  // with lives left the level restarts: ghosts re-initialised, Pac-Man back at the start
  state.pacman_node = maze_->pacman_start();
  state.pacman_last_move = Move::kLeft;
  for (int g = 0; g < kNumGhosts; ++g) {
    GhostState& ghost = state.ghosts[static_cast<std::size_t>(g)];
    ghost.node = static_cast<std::int16_t>(maze_->lair());
    ghost.edible_time = 0;
    ghost.lair_time =
        static_cast<std::int16_t>(rules_.initial_lair_times[static_cast<std::size_t>(g)]);
    ghost.last_move = Move::kNeutral;
  }
}

StepEvents Game::Step(GameState& s, Move pacman, const GhostCommands& commands,
                      Rng& game_rng) const {
  StepEvents ev;
  if (s.game_over) return ev;
  const Maze& maze = *maze_;
  const int score_before = s.score;

  // 1. Pac-Man: the command if possible, else keep going, else stay
  {
    const int at = s.pacman_node;
    Move taken = Move::kNeutral;
    if (maze.neighbour(at, pacman) != kNoNode)
      taken = pacman;
    else if (maze.neighbour(at, s.pacman_last_move) != kNoNode)
      taken = s.pacman_last_move;
    s.pacman_last_move = taken;
    if (taken != Move::kNeutral) s.pacman_node = maze.neighbour(at, taken);
  }

  // 2. pill
  const int pill = maze.pill_index(s.pacman_node);
  if (pill >= 0 && s.pills.test(pill)) {
    s.score += rules_.pill_score;
    s.pills.reset(pill);
    ev.pill_eaten = true;
  }

  // 3. power pill: ghosts outside the lair turn edible and reverse
  bool reverse = false;
  const int power = maze.power_pill_index(s.pacman_node);
  if (power >= 0 && s.power_pill_present(power)) {
    s.score += rules_.power_pill_score;
    s.ghost_eat_multiplier = 1;
    s.power_pills = static_cast<std::uint8_t>(s.power_pills & ~(1u << power));
    for (GhostState& ghost : s.ghosts)
      ghost.edible_time = static_cast<std::int16_t>(ghost.lair_time == 0 ? rules_.edible_time : 0);
    reverse = true;
    ev.power_pill_eaten = true;
  }

  // 4. ghosts: reverse on a power pill, else move unless in an edible skip step
  for (std::size_t g = 0; g < kNumGhosts; ++g) {
    GhostState& ghost = s.ghosts[g];
    if (ghost.lair_time != 0) continue;
    if (reverse && ghost.last_move != Move::kNeutral) {
      ghost.last_move = Opposite(ghost.last_move);
      ghost.node = static_cast<std::int16_t>(maze.neighbour(ghost.node, ghost.last_move));
      continue;
    }
    if (ghost.edible_time != 0 && ghost.edible_time % 2 == 0) continue;
    const int at = ghost.node;
    const Move last = ghost.last_move;
    const Move c = commands[g];
    Move taken;
    if (maze.neighbour(at, c) != kNoNode && c != Opposite(last)) {
      taken = c;
    } else if (maze.neighbour(at, last) != kNoNode) {
      taken = last;
    } else {
      const MoveList& options = maze.legal(at, last);
      LTT_DCHECK(!options.empty());
      taken = options[static_cast<int>(game_rng.Below(static_cast<std::uint32_t>(options.size())))];
    }
    ghost.last_move = taken;
    ghost.node = static_cast<std::int16_t>(maze.neighbour(at, taken));
  }

  // 5. feast: contact within the eat distance; a capture ends the check at once
  bool caught = false;
  for (GhostState& ghost : s.ghosts) {
    const int d = maze.distance(s.pacman_node, ghost.node);
    if (d == -1 || d > rules_.eat_distance) continue;
    if (ghost.edible_time > 0) {
      s.score += rules_.ghost_score * s.ghost_eat_multiplier;
      if (rules_.ghost_score_doubles) s.ghost_eat_multiplier *= 2;
      ghost.edible_time = 0;
      ghost.lair_time = static_cast<std::int16_t>(rules_.common_lair_time);
      ghost.node = static_cast<std::int16_t>(maze.lair());
      ghost.last_move = Move::kNeutral;
      ++ev.ghosts_eaten;
      continue;
    }
    caught = true;
    ev.caught = true;
    --s.lives;
    if (s.lives <= 0)
      s.game_over = true;
    else
      ResetAfterCapture(s);
    break;
  }
  if (!caught)
    for (GhostState& ghost : s.ghosts)
      if (ghost.edible_time > 0) --ghost.edible_time;

  // 6. lair: a ghost whose time runs out appears on the ghost start
  for (GhostState& ghost : s.ghosts) {
    if (ghost.lair_time > 0 && --ghost.lair_time == 0) {
      ghost.node = static_cast<std::int16_t>(maze.ghost_start());
      ghost.last_move = Move::kNeutral;
    }
  }

  // 7. extra life: disabled. 8. clocks
  ++s.total_time;
  ++s.level_time;

  // 9. level end (also on the step of a capture): half the value of what is left
  const bool cleared = !s.pills.any() && s.power_pills == 0;
  if (cleared || s.level_time >= rules_.level_limit) {
    // counted only here: every other step needs no more than "none left"
    const int pills_left = s.pills_left();
    const int power_left = s.power_pills_left();
    const double left_value =
        static_cast<double>(rules_.pill_score * pills_left + rules_.power_pill_score * power_left);
    s.score += static_cast<int>(std::floor(rules_.level_end_bonus * left_value));
    s.game_over = true;
    ev.level_cleared = cleared;
    ev.time_limit = !cleared;
  }

  ev.game_over = s.game_over;
  ev.reward = s.score - score_before;
  return ev;
}

}  // namespace ltt
