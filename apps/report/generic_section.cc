#include "report/generic_section.h"

#include <fmt/core.h>

#include <filesystem>

#include "ltt/analysis/store_stats_text.h"

namespace ltt::report {
namespace {

// A Markdown table cell: a '|' in a name would end the cell.
std::string Cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void Table(const StatsTableCells& cells, std::ostream& md) {
  md << "|";
  for (const auto& h : cells.header) md << " " << Cell(h) << " |";
  md << "\n|";
  for (std::size_t i = 0; i < cells.header.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : cells.rows) {
    md << "|";
    for (const auto& c : row) md << " " << Cell(c) << " |";
    md << "\n";
  }
  md << "\n";
}

}  // namespace

bool IsPaperExperiment(const std::string& name) {
  return name == "teachers" || name == "advice-quality" || name == "teacher-selection" ||
         name == "advice-distribution";
}

void GenericSection(const StoreData& d, const PlotStats& stats,
                    const std::vector<PlotPanel>& panels, const std::string& out_dir,
                    std::ostream& md) {
  const StoreStats& s = stats.score;
  md << "## Experiment \"" << d.name << "\"\n\n";
  // without evaluation games (eval_every = 0) a trial's score is its training episodes' mean
  const std::string metric =
      d.eval_every() > 0
          ? fmt::format("the mean of its evaluation points after training began, {} game{} each",
                        d.eval_games(), d.eval_games() == 1 ? "" : "s")
          : fmt::format("no evaluation games: the mean score of its {} training episodes",
                        d.episodes());
  md << fmt::format(
      "Store `{}`{}: {} records. Metric: the trial's average score ({}); intervals {:g}%; IQM "
      "and P(first>second) from {} stratified-bootstrap resamples (seed {}), as `ltt stats {}` "
      "prints them.\n\n",
      std::filesystem::path(d.path).filename().string(),
      d.scale.empty() ? std::string() : ", scale \"" + d.scale + "\"", s.records, metric,
      s.level * 100, s.resamples, s.seed, std::filesystem::path(d.path).filename().string());
  if (s.panels.empty()) md << "This store has no student trials.\n\n";
  for (const PanelStats& ps : s.panels) {
    md << "### Panel \"" << ps.panel << "\"\n\n";
    StatsTableCells arms = ArmCells(s, ps.panel);
    // significance marks: an arm's mean gets * for each arm of the panel it is significantly
    // above (paired t-test, Bonferroni over the panel's pairs), so the table alone tells
    std::map<std::string, int> above;
    for (const ArmComparison& c : ps.comparisons)
      if (c.significant && c.mean_difference) ++above[*c.mean_difference > 0 ? c.first : c.second];
    for (auto& row : arms.rows)
      if (const auto it = above.find(row[0]); it != above.end())
        row[4] += " " + std::string(static_cast<std::size_t>(it->second), '*');
    Table(arms, md);
    if (!ps.comparisons.empty()) {
      StatsTableCells pairs = ComparisonCells(s, ps);
      for (auto& row : pairs.rows)
        if (row[7] == "yes") row[7] = "**yes**";
      md << fmt::format(
          "Each pair of arms, paired by trial index (t-test, Bonferroni x{} over the panel's "
          "pairs, alpha {:g}); Welch's test on all trials; P(first>second) the probability of "
          "improvement. `*` after a mean: significantly above that many arms of the panel "
          "(\"sig\" **yes** below).\n\n",
          ps.comparisons.size(), s.alpha);
      Table(pairs, md);
      for (const ArmComparison& c : ps.comparisons)
        for (const std::string& note : c.notes)
          md << "- " << c.first << " vs " << c.second << ": " << note << "\n";
      md << "\n";
    }
    for (const PlotPanel& p : panels) {
      if (p.experiment != d.name || p.panel != ps.panel) continue;
      for (std::size_t i = 0; i < p.kinds.size(); ++i) {
        const std::string rel = "figures/" + p.kinds[i] + "_" + p.stem + ".png";
        std::error_code ec;
        if (!std::filesystem::is_regular_file(out_dir + "/" + rel, ec)) continue;
        md << "![" << rel << "](" << rel << ")\n\n*" << p.captions[i] << "*\n\n";
      }
    }
  }
}

}  // namespace ltt::report
