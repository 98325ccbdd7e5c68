#include "ltt/domains/pacman/engine/state_string.h"

#include <charconv>
#include <vector>

#include "ltt/core/error.h"

namespace ltt {
namespace {

constexpr int kFieldCount = 28;
constexpr const char* kGhostNames[kNumGhosts] = {"BLINKY", "PINKY", "INKY", "SUE"};

std::string FieldName(int i) {
  static const char* const kHead[] = {"maze index",        "total time",  "score",
                                      "level time",        "level count", "Pac-Man node",
                                      "Pac-Man last move", "lives left",  "extra-life flag"};
  if (i < 9) return kHead[i];
  if (i < 25) {
    static const char* const kGhostFields[] = {"node", "edible time", "lair time", "last move"};
    return std::string(kGhostNames[(i - 9) / 4]) + " " + kGhostFields[(i - 9) % 4];
  }
  if (i == 25) return "pills";
  if (i == 26) return "power pills";
  return "last reversal time";
}

[[noreturn]] void Bad(int field, std::string_view value, const std::string& expected) {
  throw Error("state string field " + std::to_string(field + 1) + " (" + FieldName(field) + "): '" +
              Shorten(value) + "': expected " + expected);
}

// The longest state string of any maze: 28 fields of at most 11 characters, the pills and
// the power pills. Longer text is refused before it is split.
std::size_t MaxLength(const Maze& maze) {
  return 28 * 12 + static_cast<std::size_t>(maze.num_pills() + maze.num_power_pills());
}

// Field `index` of a split state string (the index is a field number, never negative).
std::string_view Field(const std::vector<std::string_view>& f, int index) {
  return f[static_cast<std::size_t>(index)];
}

// What the engine relies on in every ghost it steps (and the game always keeps): a ghost is on
// the lair node exactly while its lair time is positive, and there it is neither edible nor
// moving; outside, a NEUTRAL last move only on the ghost start (just released), and any other
// last move one the ghost can have arrived by, so the reversal of a power pill leads back onto
// a node. A ghost on the lair with lair time 0 would be moved off it to node -1.
void CheckGhost(const Maze& maze, int base, const std::vector<std::string_view>& f,
                const GhostState& ghost) {
  const auto field = [&](int k) { return Field(f, base + k); };
  const std::string lair = std::to_string(maze.lair());
  if (ghost.lair_time > 0 && ghost.node != maze.lair())
    Bad(base, field(0), "the lair node " + lair + " while the lair time is positive");
  if (ghost.lair_time == 0 && ghost.node == maze.lair())
    Bad(base + 2, field(2),
        "a lair time above 0 while the ghost is on the lair node " + lair +
            " (a ghost leaves the lair when its time reaches 0)");
  if (ghost.lair_time > 0) {
    if (ghost.edible_time != 0)
      Bad(base + 1, field(1), "0 while the ghost is in the lair (lair time above 0)");
    if (ghost.last_move != Move::kNeutral)
      Bad(base + 3, field(3), "NEUTRAL while the ghost is in the lair (lair time above 0)");
    return;
  }
  if (ghost.last_move == Move::kNeutral) {
    if (ghost.node != maze.ghost_start())
      Bad(base + 3, field(3),
          "a direction: NEUTRAL only on the ghost start " + std::to_string(maze.ghost_start()) +
              ", where a ghost leaves the lair (this ghost is on node " +
              std::to_string(ghost.node) + ")");
  } else if (maze.neighbour(ghost.node, Opposite(ghost.last_move)) == kNoNode) {
    Bad(base + 3, field(3),
        "a move the ghost can have arrived on node " + std::to_string(ghost.node) +
            " by (no node lies " + std::string(MoveName(Opposite(ghost.last_move))) + " of it)");
  }
}

int ParseInt(int field, std::string_view v, int lo, int hi) {
  int out = 0;
  const auto* end = v.data() + v.size();
  const auto [ptr, ec] = std::from_chars(v.data(), end, out);
  if (ec != std::errc() || ptr != end || v.empty())
    Bad(field, v, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  if (out < lo || out > hi)
    Bad(field, v, "an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return out;
}

Move ParseDirectionOrNeutral(int field, std::string_view v) {
  const auto m = ParseMove(v);
  if (!m || !(IsDirection(*m) || *m == Move::kNeutral))
    Bad(field, v, "one of UP, RIGHT, DOWN, LEFT, NEUTRAL");
  return *m;
}

}  // namespace

std::string FormatState(const Maze& maze, const GameState& s) {
  std::string out;
  out.reserve(64 + static_cast<std::size_t>(maze.num_pills()));
  auto add = [&out](const auto& v) {
    if constexpr (std::is_convertible_v<decltype(v), std::string_view>)
      out += v;
    else
      out += std::to_string(v);
    out += ',';
  };
  add(s.maze_index);
  add(s.total_time);
  add(s.score);
  add(s.level_time);
  add(s.level_count);
  add(s.pacman_node);
  add(MoveName(s.pacman_last_move));
  add(s.lives);
  add(std::string_view(s.extra_life_received ? "true" : "false"));
  for (const GhostState& g : s.ghosts) {
    add(static_cast<int>(g.node));
    add(static_cast<int>(g.edible_time));
    add(static_cast<int>(g.lair_time));
    add(MoveName(g.last_move));
  }
  for (int k = 0; k < maze.num_pills(); ++k) out += s.pills.test(k) ? '1' : '0';
  out += ',';
  for (int k = 0; k < maze.num_power_pills(); ++k) out += s.power_pill_present(k) ? '1' : '0';
  out += ',';
  out += std::to_string(s.last_reversal_time);
  return out;
}

GameState ParseState(const Maze& maze, std::string_view text) {
  if (text.size() > MaxLength(maze))
    throw Error("state string: " + std::to_string(text.size()) + " characters, more than the " +
                std::to_string(MaxLength(maze)) + " of the longest state of this maze");
  std::vector<std::string_view> f;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    f.push_back(
        text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (static_cast<int>(f.size()) != kFieldCount)
    throw Error("state string: " + std::to_string(f.size()) + " comma-separated fields, expected " +
                std::to_string(kFieldCount));
  const int max_node = maze.num_nodes() - 1;
  GameState s;
  s.maze_index = ParseInt(0, f[0], 0, 3);
  s.total_time = ParseInt(1, f[1], 0, 1 << 30);
  s.score = ParseInt(2, f[2], 0, 1 << 30);
  s.level_time = ParseInt(3, f[3], 0, 1 << 30);
  s.level_count = ParseInt(4, f[4], 0, 1 << 20);
  s.pacman_node = ParseInt(5, f[5], 0, max_node);
  if (s.pacman_node == maze.lair()) Bad(5, f[5], "a corridor node (not the lair)");
  s.pacman_last_move = ParseDirectionOrNeutral(6, f[6]);
  s.lives = ParseInt(7, f[7], 0, 1 << 20);
  if (f[8] == "true")
    s.extra_life_received = true;
  else if (f[8] == "false")
    s.extra_life_received = false;
  else
    Bad(8, f[8], "true or false");
  for (int g = 0; g < kNumGhosts; ++g) {
    const int base = 9 + 4 * g;
    GhostState& ghost = s.ghosts[static_cast<std::size_t>(g)];
    ghost.node = static_cast<std::int16_t>(ParseInt(base, Field(f, base), 0, max_node));
    ghost.edible_time = static_cast<std::int16_t>(ParseInt(base + 1, Field(f, base + 1), 0, 29999));
    ghost.lair_time = static_cast<std::int16_t>(ParseInt(base + 2, Field(f, base + 2), 0, 29999));
    ghost.last_move = ParseDirectionOrNeutral(base + 3, Field(f, base + 3));
    CheckGhost(maze, base, f, ghost);
  }
  auto bits = [&](int field, int count) {
    const std::string_view v = f[static_cast<std::size_t>(field)];
    if (static_cast<int>(v.size()) != count)
      Bad(field, v,
          std::to_string(count) + " characters of 0 or 1 (got " + std::to_string(v.size()) + ")");
    for (char c : v)
      if (c != '0' && c != '1') Bad(field, v, "only the characters 0 and 1");
    return v;
  };
  const std::string_view pills = bits(25, maze.num_pills());
  for (int k = 0; k < maze.num_pills(); ++k)
    if (pills[static_cast<std::size_t>(k)] == '1') s.pills.set(k);
  const std::string_view power = bits(26, maze.num_power_pills());
  for (int k = 0; k < maze.num_power_pills(); ++k)
    if (power[static_cast<std::size_t>(k)] == '1')
      s.power_pills = static_cast<std::uint8_t>(s.power_pills | (1u << k));
  s.last_reversal_time = ParseInt(27, f[27], -1, 1 << 30);
  return s;
}

}  // namespace ltt
