#include "ltt/domains/pacman/engine/move.h"

namespace ltt {
namespace {

constexpr std::array<std::string_view, 12> kNames = {"UP",      "RIGHT",  "DOWN",   "LEFT",
                                                     "NEUTRAL", "PAUSE",  "RESUME", "ADUP",
                                                     "ADRIGHT", "ADDOWN", "ADLEFT", "NOAD"};

}  // namespace

std::string_view MoveName(Move m) {
  const auto i = static_cast<std::size_t>(m);
  return i < kNames.size() ? kNames[i] : std::string_view("?");
}

std::optional<Move> ParseMove(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Move>(i);
  }
  return std::nullopt;
}

}  // namespace ltt
