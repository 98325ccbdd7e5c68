// ParseState against maze A, then what `ltt inspect --state` does with the state: legal
// moves, both feature sets for each move, the drawing; a parsed state formats back to itself.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/game.h"
#include "ltt/domains/pacman/engine/render.h"
#include "ltt/domains/pacman/engine/state_string.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ltt::Game game(ltt::Maze::A());
  static ltt::DepthFeatures depth(game.maze_ptr());
  static ltt::CustomFeatures custom(game.maze_ptr());
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ltt::GameState s = ltt::ParseState(game.maze(), text);
    const std::string again = ltt::FormatState(game.maze(), s);
    if (ltt::FormatState(game.maze(), ltt::ParseState(game.maze(), again)) != again) std::abort();
    std::vector<double> f16(16), f7(7);
    for (ltt::Move m : game.LegalMoves(s)) {
      depth.Extract(s, m, f16);
      custom.Extract(s, m, f7);
    }
    (void)ltt::DrawState(game.maze(), s);
  } catch (const ltt::Error&) {
    // bad input, reported as such
  }
  return 0;
}
