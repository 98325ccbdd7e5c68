#include "report/plot_data.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/registry/registry.h"
#include "ltt/stats/aggregate.h"
#include "ltt/stats/bootstrap.h"
#include "ltt/stats/score_matrix.h"

namespace ltt::report {
namespace {

constexpr const char* kCurveHeader = "episodes,mean_score,sd_score";
constexpr int kProfileThresholds = 81;

// What the stored experiment's scores count, from its domain's registry entry (a domain
// no longer registered: plain "score").
std::string ScoreUnit(const StoreData& d) {
  const std::string spec = d.config["experiment"]["domain"].value_or(std::string("pacman"));
  const std::string name = spec.substr(0, spec.find(':'));
  for (const DomainEntry& e : DomainEntries())
    if (e.name == name) return e.score_unit;
  return "score";
}
// Budget use is drawn at most this many episodes per line: enough for a smooth line, and a
// long run (100,000 episodes) does not make a CSV of millions of rows.
constexpr std::size_t kMaxBudgetPoints = 1000;

// A CSV field: quoted, with its quotes doubled, so names with commas or quotes survive.
std::string Q(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string N(double v) { return std::isfinite(v) ? ExactNumber(v) : std::string(); }

// The arm's name without its panel's prefix ("low/early" in panel "low" is "early"), unless
// that would make two arms of the panel look the same.
std::map<std::string, std::string> Labels(const std::vector<std::string>& arms,
                                          const std::string& panel) {
  std::map<std::string, std::string> out;
  std::set<std::string> seen;
  for (const auto& a : arms) {
    const std::string prefix = panel + "/";
    out[a] = a.rfind(prefix, 0) == 0 && a.size() > prefix.size() ? a.substr(prefix.size()) : a;
    seen.insert(out[a]);
  }
  if (seen.size() != arms.size())
    for (const auto& a : arms) out[a] = a;
  return out;
}

MeanCi CiOf(const std::vector<double>& v) { return Ci(v); }

// Which of a store panel's figures have data, and over how many trials (the most any arm has).
struct PanelDrawn {
  int trials = 0;
  bool curves = false, budget = false, scores = false, poi = false, profile = false;
};

// "12 trials": how the captions count a panel's trials.
std::string TrialCount(int trials) {
  return fmt::format("{} trial{}", trials, trials == 1 ? "" : "s");
}

// What the figures' bands show: one trial has no interval over trials.
std::string TrialBand(int trials) {
  return trials >= 2 ? "95% CI of the mean over " + TrialCount(trials) + " (t interval)"
                     : "none: a single trial has no interval over trials";
}

// The kinds and captions of a store panel's figures, only those with data to draw.
void AddStoreCaptions(PlotPanel& p, const PanelDrawn& drawn, const std::string& band, int games,
                      int resamples) {
  const std::string n = TrialCount(drawn.trials);
  if (drawn.curves) {
    p.kinds.push_back("curves");
    p.captions.push_back(fmt::format(
        "Learning curves: the student's score (mean over {} greedy evaluation games) against "
        "its training episodes, mean over {}; band: {}.",
        games, n, band));
  }
  if (drawn.budget) {
    p.kinds.push_back("budget");
    p.captions.push_back(fmt::format(
        "Budget use: advice used so far (pieces of advice) against the training episode, "
        "mean over {}; band: {}.",
        n, band));
  }
  if (drawn.scores) {
    p.kinds.push_back("scores");
    p.captions.push_back(fmt::format(
        "Per-arm intervals: the final evaluation score, the average score (mean of the "
        "evaluation points after training began, `ltt stats`' metric) and the AUC (sum of "
        "the curve's points); marker: mean over {}, bar: 95% t interval.",
        n));
    p.kinds.push_back("aggregate");
    p.captions.push_back(
        fmt::format("Aggregate average score: interquartile mean (IQM) and mean over {}, with 95% "
                    "stratified-bootstrap intervals ({} resamples, as rliable computes them).",
                    n, resamples));
  }
  if (drawn.poi) {
    p.kinds.push_back("poi");
    p.captions.push_back(
        "Probability of improvement P(X > Y) of the average score for each pair of arms, "
        "with 95% stratified-bootstrap intervals; 0.5 is no difference.");
  }
  if (drawn.profile) {
    p.kinds.push_back("profile");
    p.captions.push_back(fmt::format(
        "Performance profiles: the share of the {} whose average score exceeds τ; band: "
        "95% stratified-bootstrap interval.",
        n));
  }
}

}  // namespace

PlotStats ComputePlotStats(const std::string& store_path) {
  PlotStats s;
  StatsOptions o;
  s.score = StatsForStore(store_path, o);
  // an experiment without evaluation games (eval_every = 0: Zimmer's Mountain Car, scored
  // on its training episodes) has no learning curves, and so no AUC to report
  const bool curves = std::all_of(s.score.arms.begin(), s.score.arms.end(),
                                  [](const ArmStats& a) { return a.n == 0 || a.auc_mean; });
  if (!curves) return s;
  o.metric = "auc";
  s.auc = StatsForStore(store_path, o);
  return s;
}

PlotData::PlotData(ReportWriter& w)
    : w_(w),
      panels_(w.Csv("plot_panels.csv", "stem,title,experiment,panel,trials,band,figures,unit")),
      curves_(w.Csv("plot_curves.csv", "stem,label,episodes,mean,low,high")),
      budget_(w.Csv("plot_budget.csv", "stem,label,episode,mean,low,high")),
      scores_(w.Csv("plot_scores.csv", "stem,label,measure,mean,low,high")),
      aggregate_(w.Csv("plot_aggregate.csv", "stem,label,statistic,estimate,low,high")),
      poi_(w.Csv("plot_poi.csv", "stem,first,second,poi,low,high")),
      profiles_(w.Csv("plot_profiles.csv", "stem,label,threshold,fraction,low,high")) {}

std::string PlotData::Stem(const std::string& wanted, bool* renamed) {
  std::string stem;
  for (const char c : wanted)
    stem +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_' ? c : '-';
  stem = FitFileStem(stem);  // a 300-character panel name still makes a file name that fits
  const std::string base = stem;
  for (int i = 2; std::find(stems_.begin(), stems_.end(), stem) != stems_.end(); ++i) {
    stem = base + "-" + std::to_string(i);
    if (renamed) *renamed = true;
  }
  stems_.push_back(stem);
  return stem;
}

void PlotData::AddPanel(const PlotPanel& p, int trials, const std::string& band) {
  std::string kinds;
  for (const auto& k : p.kinds) kinds += (kinds.empty() ? "" : ";") + k;
  panels_ << Q(p.stem) << "," << Q(p.title) << "," << Q(p.experiment) << "," << Q(p.panel) << ","
          << trials << "," << Q(band) << "," << Q(kinds) << "," << Q(p.unit) << "\n";
}

std::vector<PlotPanel> PlotData::AddStore(const StoreData& d, const PlotStats& stats) {
  std::vector<PlotPanel> out;
  for (const PanelStats& ps : stats.score.panels) {
    PlotPanel p = StorePanel(d, ps.panel);
    const auto labels = Labels(ps.arms, ps.panel);
    PanelDrawn drawn;
    std::map<std::string, std::vector<double>> finals;
    for (const std::string& arm : ps.arms) {
      const auto* rs = d.Arm(arm);
      if (!rs || rs->empty()) continue;
      drawn.trials = std::max(drawn.trials, static_cast<int>(rs->size()));
      drawn.curves = AddArmCurve(p.stem, labels.at(arm), *rs) || drawn.curves;
      for (const TrialRecord& r : *rs)
        if (!r.curve.empty()) finals[arm].push_back(r.curve.back().mean_score);
      drawn.budget = AddArmBudget(p.stem, labels.at(arm), *rs) || drawn.budget;
    }
    const std::vector<double> all_scores = AddArmScores(p.stem, ps, labels, finals, stats);
    drawn.scores = !all_scores.empty();
    drawn.poi = AddPoi(p.stem, ps, labels);
    drawn.profile = AddProfiles(p.stem, ps.panel, labels, all_scores, stats.score);
    const std::string band = TrialBand(drawn.trials);
    AddStoreCaptions(p, drawn, band, d.eval_games(), stats.score.resamples);
    AddPanel(p, drawn.trials, band);
    out.push_back(std::move(p));
  }
  return out;
}

PlotPanel PlotData::StorePanel(const StoreData& d, const std::string& panel) {
  PlotPanel p;
  p.experiment = d.name;
  p.panel = panel;
  p.title = d.name + ", panel " + panel;
  p.unit = ScoreUnit(d);
  bool renamed = false;
  p.stem = Stem(d.name + "_" + panel, &renamed);
  // two stores of one experiment: the title says which file each figure is of
  if (renamed) p.title += " (" + std::filesystem::path(d.path).filename().string() + ")";
  return p;
}

bool PlotData::AddArmCurve(const std::string& stem, const std::string& label,
                           const std::vector<TrialRecord>& rs) {
  // learning curve: each evaluation point's mean over trials, 95% t interval
  const std::size_t points = rs.front().curve.size();
  for (std::size_t i = 0; i < points; ++i) {
    std::vector<double> at;
    for (const TrialRecord& r : rs)
      if (i < r.curve.size()) at.push_back(r.curve[i].mean_score);
    const MeanCi c = CiOf(at);
    curves_ << Q(stem) << "," << Q(label) << "," << rs.front().curve[i].episodes << "," << N(c.mean)
            << "," << N(c.has_ci() ? c.low : c.mean) << "," << N(c.has_ci() ? c.high : c.mean)
            << "\n";
  }
  return points > 0;
}

bool PlotData::AddArmBudget(const std::string& stem, const std::string& label,
                            const std::vector<TrialRecord>& rs) {
  // advice used so far, per training episode, over trials
  std::size_t episodes = 0;
  for (const TrialRecord& r : rs) episodes = std::max(episodes, r.episodes.size());
  std::vector<std::vector<double>> used(episodes);
  bool advised = false;
  for (const TrialRecord& r : rs) {
    double cumulative = 0;
    for (std::size_t e = 0; e < r.episodes.size(); ++e) {
      cumulative += r.episodes[e].advice;
      used[e].push_back(cumulative);
    }
    advised = advised || cumulative > 0;
  }
  // an arm without advice (no teacher, or none given) has no budget line to draw
  if (!advised) return false;
  const std::size_t step = std::max<std::size_t>(1, episodes / kMaxBudgetPoints);
  for (std::size_t e = 0; e < episodes; e += step) {
    const MeanCi c = CiOf(used[e]);
    budget_ << Q(stem) << "," << Q(label) << "," << e + 1 << "," << N(c.mean) << ","
            << N(c.has_ci() ? c.low : c.mean) << "," << N(c.has_ci() ? c.high : c.mean) << "\n";
  }
  return true;
}

std::vector<double> PlotData::AddArmScores(const std::string& stem, const PanelStats& ps,
                                           const std::map<std::string, std::string>& labels,
                                           const std::map<std::string, std::vector<double>>& finals,
                                           const PlotStats& stats) {
  // score intervals per arm: the last evaluation point, the trial's average score (the
  // metric of `ltt stats`) and the AUC, mean and 95% t interval over trials
  std::vector<double> all_scores;
  for (const std::string& arm : ps.arms) {
    const std::string& label = labels.at(arm);
    if (const auto it = finals.find(arm); it != finals.end()) {
      const MeanCi c = CiOf(it->second);
      scores_ << Q(stem) << "," << Q(label) << ",final," << N(c.mean) << "," << N(c.low) << ","
              << N(c.high) << "\n";
    }
    for (const auto* s : {&stats.score, &stats.auc})
      for (const ArmStats& a : s->arms)
        if (a.arm == arm && a.mean)
          scores_ << Q(stem) << "," << Q(label) << "," << (s == &stats.score ? "average" : "auc")
                  << "," << N(*a.mean) << "," << N(a.ci_low.value_or(kNaN)) << ","
                  << N(a.ci_high.value_or(kNaN)) << "\n";
    AddArmAggregates(stem, label, arm, stats.score, all_scores);
  }
  return all_scores;
}

void PlotData::AddArmAggregates(const std::string& stem, const std::string& label,
                                const std::string& arm, const StoreStats& score,
                                std::vector<double>& all_scores) {
  // rliable's aggregates of the average score: IQM (from the same stratified bootstrap as
  // `ltt stats`) and the mean with a stratified bootstrap interval of its own
  for (const ArmStats& a : score.arms) {
    if (a.arm != arm || a.values.empty()) continue;
    std::vector<double> v;
    for (const auto& [_, x] : a.values) v.push_back(x);
    all_scores.insert(all_scores.end(), v.begin(), v.end());
    if (a.iqm)
      aggregate_ << Q(stem) << "," << Q(label) << ",IQM," << N(*a.iqm) << ","
                 << N(a.iqm_ci_low.value_or(kNaN)) << "," << N(a.iqm_ci_high.value_or(kNaN))
                 << "\n";
    const ScoreMatrix m = ScoreMatrix::SingleTask(v);
    const BootstrapInterval mean = StratifiedBootstrapCi(m, AggregateMean, score.seed);
    aggregate_ << Q(stem) << "," << Q(label) << ",mean," << N(mean.estimate) << ","
               << N(mean.ci.low) << "," << N(mean.ci.high) << "\n";
  }
}

bool PlotData::AddPoi(const std::string& stem, const PanelStats& ps,
                      const std::map<std::string, std::string>& labels) {
  bool any_poi = false;
  for (const ArmComparison& c : ps.comparisons)
    if (c.poi && (any_poi = true))
      poi_ << Q(stem) << "," << Q(labels.at(c.first)) << "," << Q(labels.at(c.second)) << ","
           << N(*c.poi) << "," << N(c.poi_ci_low.value_or(kNaN)) << ","
           << N(c.poi_ci_high.value_or(kNaN)) << "\n";
  return any_poi;
}

bool PlotData::AddProfiles(const std::string& stem, const std::string& panel,
                           const std::map<std::string, std::string>& labels,
                           const std::vector<double>& all_scores, const StoreStats& score) {
  // performance profiles: the share of trials scoring above tau, over the panel's range
  if (all_scores.empty()) return false;
  bool any_profile = false;
  const auto [lo, hi] = std::minmax_element(all_scores.begin(), all_scores.end());
  const double span = *hi - *lo > 0 ? *hi - *lo : 1.0;
  for (const ArmStats& a : score.arms) {
    if (a.panel != panel || a.values.empty()) continue;
    std::vector<double> v;
    for (const auto& [_, x] : a.values) v.push_back(x);
    const ScoreMatrix m = ScoreMatrix::SingleTask(v);
    for (int i = 0; i < kProfileThresholds; ++i) {
      const double tau = *lo - 0.05 * span + 1.1 * span * i / (kProfileThresholds - 1);
      const auto above = [tau](const ScoreMatrix& s) {
        double k = 0;
        for (const double x : s.values()) k += x > tau ? 1.0 : 0.0;
        return k / static_cast<double>(s.values().size());
      };
      BootstrapOptions options;
      options.resamples = 500;  // 81 thresholds per arm: a coarser interval is enough
      const BootstrapInterval b =
          StratifiedBootstrapCi(m, above, score.seed + static_cast<std::uint64_t>(i), options);
      profiles_ << Q(stem) << "," << Q(labels.at(a.arm)) << "," << N(tau) << "," << N(b.estimate)
                << "," << N(b.ci.low) << "," << N(b.ci.high) << "\n";
      any_profile = true;
    }
  }
  return any_profile;
}

bool LooksLikeCurveFile(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  if (!std::getline(in, first)) return false;
  return Trim(first) == kCurveHeader;
}

CurveFile ReadCurveFile(const std::string& path) {
  CurveFile f;
  f.path = path;
  const std::string text = ReadTextFile(path, "curve file");
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || Trim(line) != kCurveHeader)
    throw Error(path + ": not a learning-curve CSV (expected the header '" +
                std::string(kCurveHeader) + "' that ltt train --curve writes)");
  for (int number = 2; std::getline(in, line); ++number) {
    if (Trim(line).empty()) continue;
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(Trim(cell));
    if (cells.size() != 3)
      FailAt(path, number, "expected 3 values (" + std::string(kCurveHeader) + ")");
    f.points.push_back({ParseFiniteNumber(path, number, "episodes", cells[0]),
                        ParseFiniteNumber(path, number, "mean_score", cells[1]),
                        ParseFiniteNumber(path, number, "sd_score", cells[2])});
  }
  if (f.points.empty()) throw Error(path + ": a learning-curve CSV without any point");
  return f;
}

PlotPanel PlotData::AddCurveFiles(const std::vector<CurveFile>& files) {
  PlotPanel p;
  p.experiment = "curve files";
  p.panel = "curves";
  p.title = files.size() == 1 ? std::filesystem::path(files[0].path).filename().string()
                              : fmt::format("{} curve files", files.size());
  p.stem = Stem("curves");
  // each line is named by its file; by the whole path when two files share a name
  std::set<std::string> names;
  for (const auto& f : files) names.insert(std::filesystem::path(f.path).stem().string());
  for (const auto& f : files) {
    const std::string label =
        names.size() == files.size() ? std::filesystem::path(f.path).stem().string() : f.path;
    for (const auto& pt : f.points)
      curves_ << Q(p.stem) << "," << Q(label) << "," << N(pt.episodes) << "," << N(pt.mean) << ","
              << N(pt.mean - pt.sd) << "," << N(pt.mean + pt.sd) << "\n";
  }
  const std::string band =
      "mean ± one SD of the evaluation games' scores at each point (one run each, so no "
      "interval over trials)";
  p.kinds = {"curves"};
  p.captions = {
      "Learning curves: the mean score of the evaluation games against the training "
      "episodes; band: " +
      band + "."};
  AddPanel(p, 1, band);
  return p;
}

}  // namespace ltt::report
