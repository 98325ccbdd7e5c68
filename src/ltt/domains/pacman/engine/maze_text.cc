// Parsing the project's maze text (format documented at the top of data/mazes/a.maze).
#include <sstream>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {
namespace {

struct Cell {
  char c;
  int line;  // 1-based line in the text
};

[[noreturn]] void Fail(std::string_view source, int line, int col, const std::string& what) {
  throw Error(std::string(source) + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
              what);
}

bool IsCorridor(char c) { return c == '_' || c == '.' || c == 'o' || c == 'P' || c == 'G'; }

std::vector<std::string> Words(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

// Fills a Maze from text; a friend of Maze so that it can set the raw graph.
class MazeBuilder {
 public:
  static std::shared_ptr<const Maze> Build(std::string_view text, std::string_view source) {
    std::shared_ptr<Maze> maze(new Maze());
    Maze& m = *maze;
    std::vector<std::string> rows;
    std::vector<int> row_lines;
    struct PendingOverride {
      int line;
      std::vector<std::string> words;
    };
    std::vector<PendingOverride> overrides;

    // split into lines: comments ("# ..."), directives ("@..."), grid rows
    int line_no = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line.rfind("# ", 0) == 0 || line == "#") continue;
      if (line.empty()) {
        if (!rows.empty()) Fail(source, line_no, 1, "empty line inside the grid");
        continue;
      }
      if (line[0] == '@') {
        auto words = Words(line.substr(1));
        if (words.empty()) Fail(source, line_no, 1, "empty directive");
        if (words[0] == "name") {
          if (words.size() != 2) Fail(source, line_no, 1, "expected '@name NAME'");
          m.name_ = words[1];
        } else if (words[0] == "junction-path") {
          overrides.push_back({line_no, words});
        } else {
          Fail(source, line_no, 2,
               "unknown directive '" + words[0] + "' (expected name or junction-path)");
        }
        continue;
      }
      rows.emplace_back(line);
      row_lines.push_back(line_no);
    }
    if (rows.empty()) Fail(source, line_no > 0 ? line_no : 1, 1, "no grid rows");

    const int width = static_cast<int>(rows[0].size());
    const int height = static_cast<int>(rows.size());
    m.width_ = width;
    m.height_ = height;
    for (int r = 0; r < height; ++r) {
      const std::string& row = rows[static_cast<std::size_t>(r)];
      if (static_cast<int>(row.size()) != width)
        Fail(source, row_lines[static_cast<std::size_t>(r)],
             static_cast<int>(std::min(row.size(), static_cast<std::size_t>(width))) + 1,
             "row has " + std::to_string(row.size()) + " cells, expected " + std::to_string(width) +
                 " (the width of the first row)");
      for (int c = 0; c < width; ++c) {
        const char ch = row[static_cast<std::size_t>(c)];
        if (ch != '#' && ch != 'L' && !IsCorridor(ch))
          Fail(source, row_lines[static_cast<std::size_t>(r)], c + 1,
               std::string("unknown character '") + ch + "' (expected one of # _ . o P G L)");
      }
    }

    // number corridor cells in row-major order; the lair comes last
    m.cell_to_node_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                           kNoNode);
    int lair_row = -1, lair_col = -1;
    auto add_node = [&](int r, int c) {
      const int n = static_cast<int>(m.x_.size());
      m.x_.push_back(c);
      m.y_.push_back(r);
      const int cell = r * width + c;
      m.cell_to_node_[static_cast<std::size_t>(cell)] = n;
      return n;
    };
    std::vector<std::pair<int, int>> where;  // (line, col) of each node, for errors
    for (int r = 0; r < height; ++r) {
      for (int c = 0; c < width; ++c) {
        const char ch = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
        const int line = row_lines[static_cast<std::size_t>(r)];
        if (ch == 'L') {
          if (lair_row >= 0) Fail(source, line, c + 1, "second lair 'L' (a maze has one)");
          lair_row = r;
          lair_col = c;
          continue;
        }
        if (!IsCorridor(ch)) continue;
        const int n = add_node(r, c);
        where.emplace_back(line, c + 1);
        if (ch == 'P') {
          if (m.pacman_start_ != kNoNode)
            Fail(source, line, c + 1, "second Pac-Man start 'P' (a maze has one)");
          m.pacman_start_ = n;
        }
        if (ch == 'G') {
          if (m.ghost_start_ != kNoNode)
            Fail(source, line, c + 1, "second ghost start 'G' (a maze has one)");
          m.ghost_start_ = n;
        }
      }
    }
    const int first_line = row_lines.front();
    if (m.pacman_start_ == kNoNode) Fail(source, first_line, 1, "no Pac-Man start 'P' in the grid");
    if (m.ghost_start_ == kNoNode) Fail(source, first_line, 1, "no ghost start 'G' in the grid");
    if (lair_row < 0) Fail(source, first_line, 1, "no ghost lair 'L' in the grid");
    if (m.x_.size() > 30000) Fail(source, first_line, 1, "more than 30000 corridor cells");
    m.lair_ = add_node(lair_row, lair_col);
    where.emplace_back(row_lines[static_cast<std::size_t>(lair_row)], lair_col + 1);

    // neighbours: grid adjacency, plus wrap-around where a row is open at both edges
    const int n_nodes = static_cast<int>(m.x_.size());
    m.neighbours_.assign(static_cast<std::size_t>(n_nodes) * 4, kNoNode);
    auto node_at = [&](int r, int c) {
      if (r < 0 || r >= height) return kNoNode;
      c = (c + width) % width;  // only reached across an edge for wrapping rows
      const int cell = r * width + c;
      return m.cell_to_node_[static_cast<std::size_t>(cell)];
    };
    for (int n = 0; n < n_nodes; ++n) {
      if (n == m.lair_) continue;
      const int r = m.y_[static_cast<std::size_t>(n)], c = m.x_[static_cast<std::size_t>(n)];
      const bool wraps = node_at(r, 0) != kNoNode && node_at(r, width - 1) != kNoNode;
      auto link = [&](Move d, int rr, int cc) {
        if (cc < 0 || cc >= width) {
          if (!wraps) return;
        }
        int other = node_at(rr, cc);
        if (other == m.lair_) other = kNoNode;
        m.neighbours_[static_cast<std::size_t>(n) * 4 + static_cast<std::size_t>(d)] = other;
      };
      link(Move::kUp, r - 1, c);
      link(Move::kRight, r, c + 1);
      link(Move::kDown, r + 1, c);
      link(Move::kLeft, r, c - 1);
    }

    // pills and power pills, indexed in node order
    m.pill_index_.assign(static_cast<std::size_t>(n_nodes), -1);
    m.power_pill_index_.assign(static_cast<std::size_t>(n_nodes), -1);
    for (int n = 0; n < n_nodes; ++n) {
      const char ch = n == m.lair_
                          ? 'L'
                          : rows[static_cast<std::size_t>(m.y_[static_cast<std::size_t>(n)])]
                                [static_cast<std::size_t>(m.x_[static_cast<std::size_t>(n)])];
      if (ch == '.') {
        m.pill_index_[static_cast<std::size_t>(n)] = static_cast<int>(m.pill_nodes_.size());
        m.pill_nodes_.push_back(n);
      } else if (ch == 'o') {
        m.power_pill_index_[static_cast<std::size_t>(n)] =
            static_cast<int>(m.power_pill_nodes_.size());
        m.power_pill_nodes_.push_back(n);
      }
    }
    if (m.pill_nodes_.size() > 256) Fail(source, first_line, 1, "more than 256 pills");
    if (m.power_pill_nodes_.size() > 8) Fail(source, first_line, 1, "more than 8 power pills");

    // every corridor cell must be reachable from the Pac-Man start
    std::vector<char> seen(static_cast<std::size_t>(n_nodes), 0);
    std::vector<int> queue{m.pacman_start_};
    seen[static_cast<std::size_t>(m.pacman_start_)] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      for (Move d : kDirections) {
        const int nb = m.neighbour(queue[i], d);
        if (nb != kNoNode && !seen[static_cast<std::size_t>(nb)]) {
          seen[static_cast<std::size_t>(nb)] = 1;
          queue.push_back(nb);
        }
      }
    }
    for (int n = 0; n < n_nodes; ++n) {
      if (n != m.lair_ && !seen[static_cast<std::size_t>(n)]) {
        const auto [line, col] = where[static_cast<std::size_t>(n)];
        Fail(source, line, col, "corridor cell not reachable from the Pac-Man start");
      }
    }
    // the junction tables take time and memory in the square of the junction count (maze A
    // has 38): bound it, so no maze file takes minutes or gigabytes to load
    int junctions = 0;
    for (int n = 0; n < n_nodes; ++n) {
      int exits = 0;
      for (Move d : kDirections) exits += m.neighbour(n, d) != kNoNode;
      junctions += exits > 2;
    }
    if (junctions > 500)
      Fail(source, first_line, 1,
           std::to_string(junctions) +
               " junctions (cells with three or four neighbours), at most 500");
    // the engine's move rules assume no dead ends are entered backwards; a corridor cell
    // with no neighbour at all cannot exist after the reachability check (n_nodes > 1)

    m.Derive();

    for (const auto& o : overrides) {
      const auto& w = o.words;
      if (w.size() != 5) Fail(source, o.line, 1, "expected '@junction-path FROM MOVE TO LENGTH'");
      int from = 0, to = 0, value = 0;
      try {
        from = std::stoi(w[1]);
        to = std::stoi(w[3]);
        value = std::stoi(w[4]);
      } catch (const std::exception&) {
        Fail(source, o.line, 1, "junction-path: FROM, TO and LENGTH must be integers");
      }
      const auto move = ParseMove(w[2]);
      if (from < 0 || from >= n_nodes || !m.is_junction(from))
        Fail(source, o.line, 1, "junction-path: " + w[1] + " is not a junction node");
      if (to < 0 || to >= n_nodes || !m.is_junction(to))
        Fail(source, o.line, 1, "junction-path: " + w[3] + " is not a junction node");
      if (!move || !m.legal(from).Contains(*move))
        Fail(source, o.line, 1, "junction-path: '" + w[2] + "' is not a legal move at " + w[1]);
      if (value <= 0) Fail(source, o.line, 1, "junction-path: LENGTH must be positive");
      m.junction_table_[m.JunctionSlot(from, *move, to)] = value;
    }
    return maze;
  }
};

std::shared_ptr<const Maze> Maze::Parse(std::string_view text, std::string_view source) {
  return MazeBuilder::Build(text, source);
}

std::shared_ptr<const Maze> Maze::LoadFile(const std::string& path) {
  return Parse(ReadTextFile(path, "maze file"), path);
}

}  // namespace ltt
