// The JSON the page draws from: the maze once (its nodes, so the page draws corridors and
// walls from the Maze, not from a picture), then a session's state at each poll.
#pragma once

#include <nlohmann/json.hpp>

#include "ltt/domains/pacman/engine/maze.h"
#include "play/play_session.h"

namespace ltt::play {

// {name, width, height, nodes: [[x, y], ...] (node order), lair, pacman_start,
//  pills: [node, ...] (pill order), power_pills: [node, ...]}
nlohmann::json MazeJson(const Maze& maze);

// {step, score, lives, game_over, ending, paused, key, pacman: {node, x, y, dir},
//  ghosts: [{x, y, edible, edible_time, lair, lair_time}], pills: "1011..." (pill order),
//  power_pills: "1111", hint: {move, step, until} | null, budget: {total, left} | null,
//  hints_used, hints_followed, teacher, mode, condition, player, agent}
nlohmann::json StateJson(const PlaySession& session);

}  // namespace ltt::play
