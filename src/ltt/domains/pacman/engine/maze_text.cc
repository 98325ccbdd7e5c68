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

// Fills a Maze from text, stage by stage; a friend of Maze so that it can set the raw graph.
class MazeBuilder {
 public:
  static std::shared_ptr<const Maze> Build(std::string_view text, std::string_view source) {
    MazeBuilder b(source);
    b.SplitLines(text);
    b.CheckGrid();
    b.NumberCells();
    b.LinkNeighbours();
    b.PlacePills();
    b.CheckReachable();
    b.CheckJunctionCount();
    b.m_.Derive();
    b.ApplyJunctionPaths();
    return b.maze_;
  }

 private:
  struct PendingOverride {
    int line;
    std::vector<std::string> words;
  };

  explicit MazeBuilder(std::string_view source) : source_(source), maze_(new Maze()), m_(*maze_) {}

  char CellAt(int r, int c) const {
    return rows_[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  }
  int LineOfRow(int r) const { return row_lines_[static_cast<std::size_t>(r)]; }
  int num_nodes() const { return static_cast<int>(m_.x_.size()); }

  // Splits the text into lines: comments ("# ..."), directives ("@..."), grid rows.
  void SplitLines(std::string_view text) {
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
        if (!rows_.empty()) Fail(source_, line_no, 1, "empty line inside the grid");
        continue;
      }
      if (line[0] == '@') {
        Directive(line, line_no);
        continue;
      }
      rows_.emplace_back(line);
      row_lines_.push_back(line_no);
    }
    if (rows_.empty()) Fail(source_, line_no > 0 ? line_no : 1, 1, "no grid rows");
    first_line_ = row_lines_.front();
  }

  void Directive(std::string_view line, int line_no) {
    auto words = Words(line.substr(1));
    if (words.empty()) Fail(source_, line_no, 1, "empty directive");
    if (words[0] == "name") {
      if (words.size() != 2) Fail(source_, line_no, 1, "expected '@name NAME'");
      m_.name_ = words[1];
    } else if (words[0] == "junction-path") {
      overrides_.push_back({line_no, words});
    } else {
      Fail(source_, line_no, 2,
           "unknown directive '" + words[0] + "' (expected name or junction-path)");
    }
  }

  // Every row as wide as the first, every cell a known character.
  void CheckGrid() {
    width_ = static_cast<int>(rows_[0].size());
    height_ = static_cast<int>(rows_.size());
    m_.width_ = width_;
    m_.height_ = height_;
    for (int r = 0; r < height_; ++r) {
      const std::string& row = rows_[static_cast<std::size_t>(r)];
      if (static_cast<int>(row.size()) != width_)
        Fail(source_, LineOfRow(r),
             static_cast<int>(std::min(row.size(), static_cast<std::size_t>(width_))) + 1,
             "row has " + std::to_string(row.size()) + " cells, expected " +
                 std::to_string(width_) + " (the width of the first row)");
      for (int c = 0; c < width_; ++c) {
        const char ch = CellAt(r, c);
        if (ch != '#' && ch != 'L' && !IsCorridor(ch))
          Fail(source_, LineOfRow(r), c + 1,
               std::string("unknown character '") + ch + "' (expected one of # _ . o P G L)");
      }
    }
  }

  int AddNode(int r, int c) {
    const int n = num_nodes();
    m_.x_.push_back(c);
    m_.y_.push_back(r);
    const int cell = r * width_ + c;
    m_.cell_to_node_[static_cast<std::size_t>(cell)] = n;
    return n;
  }

  // Numbers the corridor cells in row-major order, the lair last, and finds the starts.
  void NumberCells() {
    m_.cell_to_node_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_),
                            kNoNode);
    int lair_row = -1, lair_col = -1;
    for (int r = 0; r < height_; ++r) {
      for (int c = 0; c < width_; ++c) {
        const char ch = CellAt(r, c);
        const int line = LineOfRow(r);
        if (ch == 'L') {
          if (lair_row >= 0) Fail(source_, line, c + 1, "second lair 'L' (a maze has one)");
          lair_row = r;
          lair_col = c;
          continue;
        }
        if (!IsCorridor(ch)) continue;
        const int n = AddNode(r, c);
        where_.emplace_back(line, c + 1);
        if (ch == 'P') {
          if (m_.pacman_start_ != kNoNode)
            Fail(source_, line, c + 1, "second Pac-Man start 'P' (a maze has one)");
          m_.pacman_start_ = n;
        }
        if (ch == 'G') {
          if (m_.ghost_start_ != kNoNode)
            Fail(source_, line, c + 1, "second ghost start 'G' (a maze has one)");
          m_.ghost_start_ = n;
        }
      }
    }
    if (m_.pacman_start_ == kNoNode)
      Fail(source_, first_line_, 1, "no Pac-Man start 'P' in the grid");
    if (m_.ghost_start_ == kNoNode) Fail(source_, first_line_, 1, "no ghost start 'G' in the grid");
    if (lair_row < 0) Fail(source_, first_line_, 1, "no ghost lair 'L' in the grid");
    if (m_.x_.size() > 30000) Fail(source_, first_line_, 1, "more than 30000 corridor cells");
    m_.lair_ = AddNode(lair_row, lair_col);
    where_.emplace_back(LineOfRow(lair_row), lair_col + 1);
  }

  int NodeAt(int r, int c) const {
    if (r < 0 || r >= height_) return kNoNode;
    c = (c + width_) % width_;  // only reached across an edge for wrapping rows
    const int cell = r * width_ + c;
    return m_.cell_to_node_[static_cast<std::size_t>(cell)];
  }

  // Grid adjacency, plus wrap-around where a row is open at both edges.
  void LinkNeighbours() {
    const int n_nodes = num_nodes();
    m_.neighbours_.assign(static_cast<std::size_t>(n_nodes) * 4, kNoNode);
    for (int n = 0; n < n_nodes; ++n) {
      if (n == m_.lair_) continue;
      const int r = m_.y_[static_cast<std::size_t>(n)], c = m_.x_[static_cast<std::size_t>(n)];
      const bool wraps = NodeAt(r, 0) != kNoNode && NodeAt(r, width_ - 1) != kNoNode;
      auto link = [&](Move d, int rr, int cc) {
        if ((cc < 0 || cc >= width_) && !wraps) return;
        int other = NodeAt(rr, cc);
        if (other == m_.lair_) other = kNoNode;
        m_.neighbours_[static_cast<std::size_t>(n) * 4 + static_cast<std::size_t>(d)] = other;
      };
      link(Move::kUp, r - 1, c);
      link(Move::kRight, r, c + 1);
      link(Move::kDown, r + 1, c);
      link(Move::kLeft, r, c - 1);
    }
  }

  // Pills and power pills, indexed in node order.
  void PlacePills() {
    const int n_nodes = num_nodes();
    m_.pill_index_.assign(static_cast<std::size_t>(n_nodes), -1);
    m_.power_pill_index_.assign(static_cast<std::size_t>(n_nodes), -1);
    for (int n = 0; n < n_nodes; ++n) {
      const char ch = n == m_.lair_ ? 'L'
                                    : CellAt(m_.y_[static_cast<std::size_t>(n)],
                                             m_.x_[static_cast<std::size_t>(n)]);
      if (ch == '.') {
        m_.pill_index_[static_cast<std::size_t>(n)] = static_cast<int>(m_.pill_nodes_.size());
        m_.pill_nodes_.push_back(n);
      } else if (ch == 'o') {
        m_.power_pill_index_[static_cast<std::size_t>(n)] =
            static_cast<int>(m_.power_pill_nodes_.size());
        m_.power_pill_nodes_.push_back(n);
      }
    }
    if (m_.pill_nodes_.size() > 256) Fail(source_, first_line_, 1, "more than 256 pills");
    if (m_.power_pill_nodes_.size() > 8) Fail(source_, first_line_, 1, "more than 8 power pills");
  }

  // Every corridor cell must be reachable from the Pac-Man start.
  void CheckReachable() const {
    const int n_nodes = num_nodes();
    std::vector<char> seen(static_cast<std::size_t>(n_nodes), 0);
    std::vector<int> queue{m_.pacman_start_};
    seen[static_cast<std::size_t>(m_.pacman_start_)] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      for (Move d : kDirections) {
        const int nb = m_.neighbour(queue[i], d);
        if (nb != kNoNode && !seen[static_cast<std::size_t>(nb)]) {
          seen[static_cast<std::size_t>(nb)] = 1;
          queue.push_back(nb);
        }
      }
    }
    for (int n = 0; n < n_nodes; ++n) {
      if (n != m_.lair_ && !seen[static_cast<std::size_t>(n)]) {
        const auto [line, col] = where_[static_cast<std::size_t>(n)];
        Fail(source_, line, col, "corridor cell not reachable from the Pac-Man start");
      }
    }
  }

  // The junction tables take time and memory in the square of the junction count (maze A
  // has 38): bound it, so no maze file takes minutes or gigabytes to load. (The engine's move
  // rules assume no dead ends are entered backwards; a corridor cell with no neighbour at all
  // cannot exist after the reachability check.)
  void CheckJunctionCount() const {
    int junctions = 0;
    for (int n = 0; n < num_nodes(); ++n) {
      int exits = 0;
      for (Move d : kDirections) exits += m_.neighbour(n, d) != kNoNode;
      junctions += exits > 2;
    }
    if (junctions > 500)
      Fail(source_, first_line_, 1,
           std::to_string(junctions) +
               " junctions (cells with three or four neighbours), at most 500");
  }

  // The @junction-path directives, over the derived junction table.
  void ApplyJunctionPaths() {
    const int n_nodes = num_nodes();
    for (const auto& o : overrides_) {
      const auto& w = o.words;
      if (w.size() != 5) Fail(source_, o.line, 1, "expected '@junction-path FROM MOVE TO LENGTH'");
      int from = 0, to = 0, value = 0;
      try {
        from = std::stoi(w[1]);
        to = std::stoi(w[3]);
        value = std::stoi(w[4]);
      } catch (const std::exception&) {
        Fail(source_, o.line, 1, "junction-path: FROM, TO and LENGTH must be integers");
      }
      const auto move = ParseMove(w[2]);
      if (from < 0 || from >= n_nodes || !m_.is_junction(from))
        Fail(source_, o.line, 1, "junction-path: " + w[1] + " is not a junction node");
      if (to < 0 || to >= n_nodes || !m_.is_junction(to))
        Fail(source_, o.line, 1, "junction-path: " + w[3] + " is not a junction node");
      if (!move || !m_.legal(from).Contains(*move))
        Fail(source_, o.line, 1, "junction-path: '" + w[2] + "' is not a legal move at " + w[1]);
      if (value <= 0) Fail(source_, o.line, 1, "junction-path: LENGTH must be positive");
      m_.junction_table_[m_.JunctionSlot(from, *move, to)] = value;
    }
  }

  std::string_view source_;
  std::shared_ptr<Maze> maze_;
  Maze& m_;
  std::vector<std::string> rows_;
  std::vector<int> row_lines_;
  std::vector<PendingOverride> overrides_;
  std::vector<std::pair<int, int>> where_;  // (line, col) of each node, for errors
  int width_ = 0, height_ = 0, first_line_ = 0;
};

std::shared_ptr<const Maze> Maze::Parse(std::string_view text, std::string_view source) {
  return MazeBuilder::Build(text, source);
}

std::shared_ptr<const Maze> Maze::LoadFile(const std::string& path) {
  return Parse(ReadTextFile(path, "maze file"), path);
}

}  // namespace ltt
