#include "advice_map_study/advice_map_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

namespace ltt {
namespace {

using L = GridworldLayout;

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

const char* KindName(CellKind k) {
  switch (k) {
    case CellKind::kOpen:
      return "open";
    case CellKind::kWall:
      return "wall";
    case CellKind::kStart:
      return "start";
    case CellKind::kGoal:
      return "goal";
    case CellKind::kDamage:
      return "damage";
  }
  return "open";
}

long CountAt(const AdviceCounts& counts, GridCell c) {
  return counts[static_cast<std::size_t>(CellIndex(c))];
}

}  // namespace

std::string AdviceMapCsv(const std::vector<AdviceMapResult>& results) {
  std::string out = "teacher,row,col,kind,count,visits\n";
  for (const AdviceMapResult& r : results)
    for (int i = 0; i < L::kCells; ++i) {
      const GridCell c = CellAt(i);
      out += fmt::format("{},{},{},{},{},{}\n", CsvField(r.teacher), c.row, c.col,
                         KindName(KindOf(c)), CountAt(r.counts, c), CountAt(r.visits, c));
    }
  return out;
}

std::string AdviceCurvesCsv(const std::vector<AdviceMapResult>& results) {
  std::string out = "teacher,trials,episodes,mean_score,sd_over_trials\n";
  for (const AdviceMapResult& r : results)
    for (const EvaluationPoint& p : r.mean_curve)
      out += fmt::format("{},{},{},{},{}\n", CsvField(r.teacher), r.trials, p.episodes,
                         p.mean_score, p.sd_score);
  return out;
}

namespace {

// the picture of AdviceMapText, under the given first line
std::string CountMap(const AdviceCounts& counts, std::string out) {
  // columns wide enough for the largest count and its 'S', with two spaces between
  long top = 0;
  for (long n : counts) top = std::max(top, n);
  const int width = std::max(6, static_cast<int>(fmt::format("S{}", top).size()) + 2);
  const auto cell = [width](const std::string& text) { return fmt::format("{:>{}}", text, width); };
  out += "     ";
  for (int col = 0; col < L::kCols; ++col) out += cell(std::to_string(col));
  out += '\n';
  for (int row = 0; row < L::kRows; ++row) {
    out += fmt::format("{:>5}", row);
    for (int col = 0; col < L::kCols; ++col) {
      const GridCell c{row, col};
      const long n = CountAt(counts, c);
      switch (KindOf(c)) {
        case CellKind::kWall:
          out += cell("#");
          break;
        case CellKind::kGoal:
          out += cell("G");
          break;
        case CellKind::kDamage:
          out += cell("X");
          break;
        case CellKind::kStart:
          out += cell(fmt::format("S{}", n));
          break;
        case CellKind::kOpen:
          out += cell(n == 0 ? "." : std::to_string(n));
          break;
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string AdviceMapText(const AdviceMapResult& r) {
  return CountMap(r.counts, fmt::format("{}: {} pieces of advice over {} trials\n", r.teacher,
                                        r.advice_used, r.trials));
}

std::string VisitMapText(const AdviceMapResult& r) {
  long all = 0;
  for (long n : r.visits) all += n;
  return CountMap(r.visits, fmt::format("{}: {} training decisions of the student over {} trials\n",
                                        r.teacher, all, r.trials));
}

double ShareNear(const AdviceCounts& counts, GridCell centre, int radius) {
  long near = 0, all = 0;
  for (int i = 0; i < L::kCells; ++i) {
    const GridCell c = CellAt(i);
    const long n = CountAt(counts, c);
    all += n;
    if (std::abs(c.row - centre.row) + std::abs(c.col - centre.col) <= radius) near += n;
  }
  return all == 0 ? 0.0 : static_cast<double>(near) / static_cast<double>(all);
}

}  // namespace ltt
