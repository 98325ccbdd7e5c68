#include "ltt/analysis/store_stats_text.h"

#include <fmt/core.h>

#include <optional>

#include "ltt/analysis/text_table.h"

namespace ltt {
namespace {

std::string Fixed(const std::optional<double>& v, int decimals = 2) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : "-";
}

// p-values span many orders of magnitude, so significant digits rather than decimals
std::string P(const std::optional<double>& v) { return v ? fmt::format("{:.3g}", *v) : "-"; }

std::string Interval(const std::optional<double>& low, const std::optional<double>& high,
                     int decimals = 2) {
  if (!low || !high) return "-";
  return fmt::format("[{:.{}f}, {:.{}f}]", *low, decimals, *high, decimals);
}

std::string Percent(double level) { return fmt::format("{:g}%", level * 100.0); }

std::string ArmsSection(const StoreStats& s) {
  const StatsTableCells cells = ArmCells(s);
  TextTable t(cells.header, 2);
  for (const auto& row : cells.rows) t.AddRow(row);
  return fmt::format("student arms (metric {})\n", s.metric) + t.Render();
}

std::string PanelSection(const StoreStats& s, const PanelStats& p) {
  const std::size_t k = p.arms.size();
  std::string out = fmt::format("\npanel {}: {} arm{}, {} comparisons", p.panel, k,
                                k == 1 ? "" : "s", p.comparisons.size());
  if (p.comparisons.empty()) return out + "\n";
  out += fmt::format(" (paired by trial index, Bonferroni x{}, alpha {:g})\n", p.comparisons.size(),
                     s.alpha);
  const StatsTableCells cells = ComparisonCells(s, p);
  TextTable t(cells.header, 2);
  for (const auto& row : cells.rows) t.AddRow(row);
  std::string notes;
  for (const ArmComparison& c : p.comparisons) {
    for (const std::string& note : c.notes) {
      notes += fmt::format("  {} vs {}: {}\n", c.first, c.second, note);
    }
  }
  out += t.Render();
  return notes.empty() ? out : out + "notes:\n" + notes;
}

std::string ImprovementSection(const StoreStats& s) {
  if (s.improvements.empty()) return "";
  TextTable t({"arm", "pairs", "mean diff", "sd", Percent(s.level) + " CI"});
  for (const Improvement& i : s.improvements) {
    t.AddRow({i.arm, std::to_string(i.n_pairs), Fixed(i.mean_difference), Fixed(i.sd),
              Interval(i.ci_low, i.ci_high)});
  }
  return fmt::format(
             "\nimprovement over baseline {} (panel {}; arm minus baseline, paired by "
             "trial index)\n",
             s.baseline, s.improvements.front().panel) +
         t.Render();
}

std::string ActingSection(const StoreStats& s) {
  if (s.acting.empty()) return "";
  TextTable t({"group", "index", "mean", "sd", "cv", "td error %"}, 2);
  for (const ActingGroup& g : s.acting) {
    for (const ActingInstance& i : g.instances) {
      t.AddRow({g.group, std::to_string(i.index), Fixed(i.mean), Fixed(i.sd), Fixed(i.cv, 3),
                Fixed(i.td_error_pct)});
    }
    t.AddRow({g.group,
              g.failed > 0 ? fmt::format("mean ({} failed)", g.failed) : std::string("mean"),
              Fixed(g.mean), Fixed(g.sd), Fixed(g.cv, 3), Fixed(g.td_error_pct)});
  }
  return "\nacting policies\n" + t.Render();
}

std::string TeacherSection(const StoreStats& s) {
  if (s.teachers.empty()) return "";
  TextTable t({"name", "kind", "mean session episodes"}, 2);
  for (const TeacherStats& teacher : s.teachers) {
    t.AddRow({teacher.name, teacher.failed ? "failed: " + teacher.error : teacher.teacher_kind,
              Fixed(teacher.mean_session_episodes, 1)});
  }
  return "\nlearned teachers\n" + t.Render();
}

}  // namespace

StatsTableCells ArmCells(const StoreStats& s, const std::string& panel) {
  const std::string ci = Percent(s.level) + " CI";
  StatsTableCells cells;
  cells.header = {"arm", "panel", "n",         "failed", "mean",   "sd",         "cv",
                  ci,    "IQM",   "IQM " + ci, "AUC",    "advice", "budget end", "no end"};
  for (const ArmStats& a : s.arms) {
    if (!panel.empty() && a.panel != panel) continue;
    cells.rows.push_back({a.arm, a.panel, std::to_string(a.n), std::to_string(a.failed),
                          Fixed(a.mean), Fixed(a.sd), Fixed(a.cv, 3), Interval(a.ci_low, a.ci_high),
                          Fixed(a.iqm), Interval(a.iqm_ci_low, a.iqm_ci_high), Fixed(a.auc_mean),
                          Fixed(a.advice_used_mean, 1), Fixed(a.budget_finish_episode_mean, 1),
                          std::to_string(a.budget_unfinished)});
  }
  return cells;
}

StatsTableCells ComparisonCells(const StoreStats& s, const PanelStats& p) {
  StatsTableCells cells;
  cells.header = {"first",
                  "second",
                  "pairs",
                  "diff",
                  "t",
                  "p",
                  "p adj",
                  "sig",
                  "welch diff",
                  "welch p",
                  "welch p >",
                  "P(first>second)",
                  Percent(s.level) + " CI"};
  for (const ArmComparison& c : p.comparisons)
    cells.rows.push_back({c.first, c.second, std::to_string(c.n_pairs), Fixed(c.mean_difference),
                          Fixed(c.paired_t, 3), P(c.paired_p), P(c.p_adjusted),
                          c.significant ? "yes" : "no", Fixed(c.welch_difference), P(c.welch_p),
                          P(c.welch_p_greater), Fixed(c.poi, 3),
                          Interval(c.poi_ci_low, c.poi_ci_high, 3)});
  return cells;
}

std::string FormatStoreStats(const StoreStats& s) {
  std::string out = fmt::format(
      "store  {}  ({} records; {} intervals, IQM and P(first>second) "
      "from {} bootstrap resamples, seed {})\n\n",
      s.store, s.records, Percent(s.level), s.resamples, s.seed);
  if (!s.arms.empty()) out += ArmsSection(s);
  for (const PanelStats& p : s.panels) out += PanelSection(s, p);
  out += ImprovementSection(s);
  out += ActingSection(s);
  out += TeacherSection(s);
  if (s.ignored_records > 0) {
    out +=
        fmt::format("\nnote: {} records of no known kind (trial, acting, teacher) were ignored\n",
                    s.ignored_records);
  }
  return out;
}

}  // namespace ltt
