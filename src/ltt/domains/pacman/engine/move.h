// Moves of the Ms. Pac-Man framework. Directions come first, always in the order
// UP, RIGHT, DOWN, LEFT; NEUTRAL means "no move / keep going". The human-study fork adds
// seven GUI values to the same enumeration; they are never legal, but a controller that
// draws a uniformly random enumeration value can draw them (the standard ghosts of
// ghosts.h draw one at every decision).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ltt {

enum class Move : std::uint8_t {
  kUp = 0,
  kRight = 1,
  kDown = 2,
  kLeft = 3,
  kNeutral = 4,
  // human-study GUI values (never legal)
  kPause = 5,
  kResume = 6,
  kAdUp = 7,
  kAdRight = 8,
  kAdDown = 9,
  kAdLeft = 10,
  kNoAd = 11,
};

inline constexpr int kNumDirections = 4;
inline constexpr std::array<Move, kNumDirections> kDirections = {Move::kUp, Move::kRight,
                                                                 Move::kDown, Move::kLeft};

constexpr bool IsDirection(Move m) { return static_cast<std::uint8_t>(m) < kNumDirections; }
constexpr int Index(Move m) { return static_cast<int>(m); }
constexpr Move MoveFromIndex(int i) { return static_cast<Move>(i); }

// UP<->DOWN, LEFT<->RIGHT; every other value is its own opposite.
constexpr Move Opposite(Move m) {
  switch (m) {
    case Move::kUp:
      return Move::kDown;
    case Move::kRight:
      return Move::kLeft;
    case Move::kDown:
      return Move::kUp;
    case Move::kLeft:
      return Move::kRight;
    default:
      return m;
  }
}

std::string_view MoveName(Move m);
// Parses one of the twelve names (UP, RIGHT, ..., NOAD); nullopt for anything else.
std::optional<Move> ParseMove(std::string_view name);

}  // namespace ltt
