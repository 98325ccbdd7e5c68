#include "ltt/domains/pacman/engine/render.h"

#include <vector>

namespace ltt {

std::string DrawState(const Maze& maze, const GameState& s) {
  const int w = (maze.width() + 1) / 2, h = (maze.height() + 1) / 2;
  // priority per cell: higher wins when several nodes share a drawn cell
  std::vector<char> cell(static_cast<std::size_t>(w * h), '#');
  std::vector<int> rank(static_cast<std::size_t>(w * h), 0);
  auto put = [&](int node, char c, int r) {
    const int drawn = (maze.y(node) / 2) * w + maze.x(node) / 2;
    const auto i = static_cast<std::size_t>(drawn);
    if (r > rank[i]) {
      rank[i] = r;
      cell[i] = c;
    }
  };
  for (int n = 0; n < maze.num_nodes(); ++n) {
    if (n == maze.lair()) continue;
    put(n, ' ', 1);
    const int pill = maze.pill_index(n), power = maze.power_pill_index(n);
    if (pill >= 0 && s.pills.test(pill)) put(n, '.', 2);
    if (power >= 0 && s.power_pill_present(power)) put(n, 'o', 3);
  }
  put(maze.lair(), '=', 1);
  static const char kGhost[kNumGhosts] = {'B', 'P', 'I', 'S'};
  for (int g = 0; g < kNumGhosts; ++g) {
    const GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    if (ghost.in_lair()) continue;
    const char c = ghost.edible() ? static_cast<char>(kGhost[g] - 'A' + 'a') : kGhost[g];
    put(ghost.node, c, 4);
  }
  put(s.pacman_node, 'M', 5);
  std::string out;
  out.reserve(static_cast<std::size_t>((w + 1) * h) + 80);
  for (int r = 0; r < h; ++r) {
    // drop rows that are all wall (the maze's margin)
    bool any = false;
    for (int c = 0; c < w; ++c) {
      const int drawn = r * w + c;
      any |= cell[static_cast<std::size_t>(drawn)] != '#';
    }
    if (!any) continue;
    out.append(cell.begin() + r * w, cell.begin() + (r + 1) * w);
    out += '\n';
  }
  return out;
}

}  // namespace ltt
