// The data of the figures any experiment gets (learning curves, budget use, score intervals,
// IQM, probability of improvement, performance profiles), as CSV files for the figure script.
// Every statistic is computed here with ltt's stats library, so a figure shows the numbers
// `ltt stats` and the report's tables show; the script only draws. `ltt plot` and `ltt report`
// (for experiments that are not the paper's) both use it.
//
// Files, in the report folder's data/:
//   plot_panels.csv    stem, title, experiment, panel, trials, band, figures (kinds, ';'-joined)
//   plot_curves.csv    stem, label, episodes, mean, low, high
//   plot_budget.csv    stem, label, episode, mean, low, high      (advice used so far)
//   plot_scores.csv    stem, label, measure, mean, low, high     (final score, average, AUC)
//   plot_aggregate.csv stem, label, statistic, estimate, low, high (IQM and mean)
//   plot_poi.csv       stem, first, second, poi, low, high
//   plot_profiles.csv  stem, label, threshold, fraction, low, high
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ltt/analysis/store_stats.h"
#include "report/report_common.h"

namespace ltt::report {

// The figure kinds, in the order they are drawn and linked; a file is figures/KIND_STEM.EXT.
inline const std::vector<std::string> kPlotKinds = {"curves",    "budget", "scores",
                                                    "aggregate", "poi",    "profile"};

// One group of figures: a panel of a store, or the curve files given to `ltt plot`.
struct PlotPanel {
  std::string stem;   // unique file-name part ("every4-vs-qteach_default")
  std::string title;  // "every4-vs-qteach, panel default"
  std::string experiment, panel;
  std::string unit = "score";         // what the scores count: the domain's score unit
  std::vector<std::string> kinds;     // the figures drawn for it (of kPlotKinds)
  std::vector<std::string> captions;  // one per kind, what the figure shows
};

// A learning-curve CSV as `ltt train --curve` writes it: episodes,mean_score,sd_score.
struct CurveFile {
  std::string path;
  struct Point {
    double episodes, mean, sd;
  };
  std::vector<Point> points;
};
// Throws ltt::Error naming the file (and line) of anything that is not such a file.
CurveFile ReadCurveFile(const std::string& path);

// The options every generic figure is computed with (those of `ltt stats`' defaults).
struct PlotStats {
  StoreStats score;  // metric average_score
  StoreStats auc;    // metric auc
};
PlotStats ComputePlotStats(const std::string& store_path);

class PlotData {
 public:
  explicit PlotData(ReportWriter& w);
  // One PlotPanel per panel of the store's student arms (none when it has no student trials).
  std::vector<PlotPanel> AddStore(const StoreData& d, const PlotStats& stats);
  // The learning curves of `ltt train --curve` / `ltt teach --curve` files (ReadCurveFile),
  // one line each.
  PlotPanel AddCurveFiles(const std::vector<CurveFile>& files);

 private:
  // `wanted` made a file-name part, with a number added if it is taken (then *renamed)
  std::string Stem(const std::string& wanted, bool* renamed = nullptr);
  void AddPanel(const PlotPanel& p, int trials, const std::string& band);

  // The stages of AddStore, one panel at a time; each writes its own CSV and says whether it
  // wrote anything, so the panel draws only the figures that have data.
  PlotPanel StorePanel(const StoreData& d, const std::string& panel);
  bool AddArmCurve(const std::string& stem, const std::string& label,
                   const std::vector<TrialRecord>& rs);
  bool AddArmBudget(const std::string& stem, const std::string& label,
                    const std::vector<TrialRecord>& rs);
  // plot_scores.csv and plot_aggregate.csv; returns every arm's average scores (for the
  // profiles' range), empty when the panel has none
  std::vector<double> AddArmScores(const std::string& stem, const PanelStats& ps,
                                   const std::map<std::string, std::string>& labels,
                                   const std::map<std::string, std::vector<double>>& finals,
                                   const PlotStats& stats);
  void AddArmAggregates(const std::string& stem, const std::string& label, const std::string& arm,
                        const StoreStats& score, std::vector<double>& all_scores);
  bool AddPoi(const std::string& stem, const PanelStats& ps,
              const std::map<std::string, std::string>& labels);
  bool AddProfiles(const std::string& stem, const std::string& panel,
                   const std::map<std::string, std::string>& labels,
                   const std::vector<double>& all_scores, const StoreStats& score);

  ReportWriter& w_;
  std::ostream &panels_, &curves_, &budget_, &scores_, &aggregate_, &poi_, &profiles_;
  std::vector<std::string> stems_;
};

// True when the file begins as a learning-curve CSV does (its header line).
bool LooksLikeCurveFile(const std::string& path);

}  // namespace ltt::report
