// Maze::Parse on arbitrary text: ltt::Error or a maze whose derived tables hold together.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/maze.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto maze = ltt::Maze::Parse(text, "fuzz.maze");
    // a parsed maze answers queries about any of its nodes
    const int n = maze->num_nodes();
    if (n < 2 || maze->lair() != n - 1) std::abort();
    const int start = maze->pacman_start();
    for (int b = 0; b < n; ++b) {
      (void)maze->distance(start, b);
      for (ltt::Move d : ltt::kDirections) {
        const int nb = maze->neighbour(b, d);
        if (nb != ltt::kNoNode && (nb < 0 || nb >= n)) std::abort();
      }
      (void)maze->GreedyMove(b, start, ltt::Move::kNeutral, true);
    }
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
