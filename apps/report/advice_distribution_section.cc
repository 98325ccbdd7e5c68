// Table "perf": how to distribute advice. One block per panel of the store: the paper's two
// (low, high) with its numbers and claims, and any other panel (e.g. the same methods with
// another acting policy) with the same tables and no paper comparison.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "report/paper_numbers.h"
#include "report/sections.h"

namespace ltt::report {
namespace {

struct ArmInfo {
  std::string arm, method, intention, student, acting;
  bool none = false;
};

struct PanelInfo {
  std::string name;
  std::vector<ArmInfo> arms;  // in the file's order
};

// The method's row in the paper's table "perf" (methods it does not have come last).
std::size_t PaperRank(const std::string& method) {
  for (std::size_t i = 0; i < paper::kDistribution.size(); ++i)
    if (paper::kDistribution[i].method == method) return i;
  return paper::kDistribution.size();
}

std::vector<PanelInfo> Panels(const StoreData& d) {
  std::vector<PanelInfo> out;
  if (const auto* arms = d.config["arm"].as_array())
    for (const auto& node : *arms) {
      const auto* t = node.as_table();
      if (!t) continue;
      ArmInfo a;
      a.arm = (*t)["name"].value_or(std::string());
      const std::string panel = (*t)["panel"].value_or(std::string("default"));
      a.method = a.arm.substr(a.arm.rfind('/') + 1);
      a.intention = (*t)["intention"].value_or(std::string("unknown"));
      a.student = (*t)["student"].value_or(std::string("sarsa:depth"));
      a.acting = (*t)["acting"].value_or(std::string());
      a.none = (*t)["teacher"].value_or(std::string("none")) == "none";
      auto it =
          std::find_if(out.begin(), out.end(), [&](const PanelInfo& p) { return p.name == panel; });
      if (it == out.end()) {
        out.push_back({panel, {}});
        it = out.end() - 1;
      }
      it->arms.push_back(a);
    }
  // the paper's panels in the row order of its low-asymptote table, the others as in the file
  for (auto& p : out)
    if (p.name == "low" || p.name == "high")
      std::stable_sort(p.arms.begin(), p.arms.end(), [](const ArmInfo& a, const ArmInfo& b) {
        return PaperRank(a.method) < PaperRank(b.method);
      });
  return out;
}

const paper::Distribution* PaperMethod(const std::string& method) {
  for (const auto& m : paper::kDistribution)
    if (m.method == method) return &m;
  return nullptr;
}

std::string Label(const ArmInfo& a) {
  const auto* m = PaperMethod(a.method);
  if (m) return std::string(m->label);
  // a paper method run with its teacher's paper-faithful state, beside the variant
  const std::string suffix = "-paper-state";
  if (a.method.size() > suffix.size() &&
      a.method.compare(a.method.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const auto* base = PaperMethod(a.method.substr(0, a.method.size() - suffix.size()));
    if (base) return std::string(base->label) + ", the paper's teaching state";
  }
  return a.method;
}

std::string StudentLabel(const std::string& spec) {
  if (spec.rfind("sarsa:depth", 0) == 0) return "Sarsa, depth features";
  if (spec.rfind("sarsa:custom", 0) == 0) return "Sarsa, custom features";
  return spec;
}

// The paper's score of a method for panel "low" or "high"; NaN elsewhere.
double PaperScore(const std::string& panel, const std::string& method) {
  const auto* m = PaperMethod(method);
  if (!m || (panel != "low" && panel != "high")) return kNaN;
  return panel == "low" ? m->low_score : m->high_score;
}

void ActingPolicies(const StoreData& d, ReportWriter& w) {
  w.md << "### The acting policies\n\nEvery method advises from the same acting policy (per "
          "panel); its own greedy score over its evaluation games, and the gap between its best "
          "and worst Q-value over the states it visited (the quantity the threshold teachers "
          "compare with t): median, 90th percentile and the share of states with a gap above "
          "100 and 200. \"–\": not recorded.\n\n| acting policy | games | mean | SD | CV | gap "
          "median | gap p90 | gap > 100 | gap > 200 |\n|---|---|---|---|---|---|---|---|---|\n";
  bool any = false;
  for (const auto& [arm, trials] : d.arms) {
    if (arm.rfind("acting/", 0) != 0 || trials.empty()) continue;
    any = true;
    const ActingSummary s = ActingOf(d, trials.front());
    // a number the policy's games could not give (no gaps: null in the store) shows as "–"
    auto opt = [&](double v, int digits, double scale = 1.0) {
      return std::isfinite(v) ? F(v * scale, digits) : std::string("–");
    };
    auto share = [&](double v) { return opt(v, 1, 100.0) + (std::isfinite(v) ? " %" : ""); };
    w.md << "| " << arm.substr(7) << " | " << s.games << " | " << opt(s.mean, 1) << " | "
         << opt(s.sd, 1) << " | " << opt(s.cv, 2) << " | " << opt(s.gap_p50, 1) << " | "
         << opt(s.gap_p90, 1) << " | " << share(s.gap_share_100) << " | " << share(s.gap_share_200)
         << " |\n";
  }
  if (!any) w.md << "| (none stored) | – | – | – | – | – | – | – | – |\n";
  w.md << "\n";
}

struct Figures {
  std::ostream &curves, &budget, &meta;
};

// The paper's own panels: only they have its numbers to compare with and its claims.
bool IsPaperPanel(const PanelInfo& p) { return p.name == "low" || p.name == "high"; }

// The panel's arm without advice ("" when it has none): every mark and gain is against it.
std::string NoAdviceArm(const PanelInfo& p) {
  for (const auto& a : p.arms)
    if (a.none) return a.arm;
  return std::string();
}

// The arms a method of that intention is corrected with: the panel's arms of the intention
// and no advice.
std::vector<std::string> IntentionFamily(const PanelInfo& p, bool known_intention) {
  std::vector<std::string> out;
  for (const auto& a : p.arms)
    if (a.none || (a.intention == "known") == known_intention) out.push_back(a.arm);
  return out;
}

void PanelHeading(const PanelInfo& p, ReportWriter& w) {
  const bool paper_panel = IsPaperPanel(p);
  const std::string student = p.arms.empty() ? "" : p.arms.front().student;
  std::string acting;
  for (const auto& a : p.arms)
    if (!a.acting.empty()) acting = a.acting;
  w.md << "### "
       << (p.name == "low"    ? "Low-asymptote student (" + StudentLabel(student) + ")"
           : p.name == "high" ? "High-asymptote student (" + StudentLabel(student) + ")"
                              : "Panel \"" + p.name + "\" (" + StudentLabel(student) + ")")
       << ", acting policy \"" << acting << "\"\n\n";
  w.md << "| method | intention | score (ours) |" << (paper_panel ? " score (paper) |" : "")
       << " session (ours) |" << (paper_panel ? " session (paper) |" : "") << " finish (ours) |"
       << (paper_panel ? " finish (paper) |" : "") << "\n|---|---|---|---|---|"
       << (paper_panel ? "---|---|---|" : "") << "\n";
}

// "1234.5 (3 of 5)": the mean episode the budget ran out in, over the trials where it did.
std::string FinishText(const StoreData& d, const ArmInfo& a) {
  std::vector<double> finish;
  int trials = 0;
  if (const auto* rs = d.Arm(a.arm))
    for (const TrialRecord& r : *rs) {
      ++trials;
      if (const std::optional<int> f = TrialOf(d, r).budget_finish_episode) finish.push_back(*f);
    }
  const MeanCi fin = Ci(finish);
  return a.none ? "–"
                : fmt::format("{} ({} of {})", fin.n ? F(fin.mean, 1) : "lasted", fin.n, trials);
}

// One method's row of the panel's table: ours, and the paper's beside it in its own panels.
void MethodRow(const StoreData& d, const PanelInfo& p, const ArmInfo& a,
               const std::string& none_arm, const Family& family, ReportWriter& w) {
  const bool paper_panel = IsPaperPanel(p);
  const auto* m = PaperMethod(a.method);
  const MeanCi score = Ci(Values(Metric(d, a.arm)));
  const bool low = p.name == "low";
  const double paper_score = PaperScore(p.name, a.method);
  std::string sig;
  if (!a.none && !none_arm.empty())
    if (const auto pair = family.Get(a.arm, none_arm); pair && pair->significant)
      sig = pair->difference > 0 ? " ↑" : " ↓";
  std::string session = "–";
  if (const auto* t = d.Arm("teacher/" + a.arm); t && !t->empty())
    session = F(TeacherOf(d, t->front()).mean_session_episodes, 1);
  const std::string finish_text = FinishText(d, a);
  w.md << "| " << Label(a) << " | "
       << (a.none                   ? "-"
           : a.intention == "known" ? "known"
                                    : "not known")
       << " | " << score.Text() << sig << (paper_panel && score.Excludes(paper_score) ? " ⚠" : "")
       << " |";
  if (paper_panel) w.md << " " << F(paper_score, 2) << " |";
  w.md << " " << session << " |";
  if (paper_panel) {
    const double s = m ? (low ? m->low_session : m->high_session) : -1;
    w.md << " " << (s < 0 ? "–" : F(s, 0)) << " |";
  }
  w.md << " " << finish_text << " |";
  if (paper_panel) {
    const double f = m ? (low ? m->low_finish : m->high_finish) : -1;
    w.md << " " << (f < 0 ? "–" : F(f, 0)) << " |";
  }
  w.md << "\n";
}

// The method's line in the figures: its label and its intention.
std::string CurveLabel(const ArmInfo& a) {
  return Label(a) + (a.none ? "" : a.intention == "known" ? " (known)" : " (not known)");
}

// The method's learning curve, in the figure of its intention (no advice in both of the
// panel's figures, as the line each method is compared with).
void MethodCurve(const PanelInfo& p, const ArmInfo& a, const std::vector<TrialRecord>& rs,
                 Figures& fig) {
  const std::string label = CurveLabel(a);
  const std::size_t points = rs.front().curve.size();
  for (std::size_t i = 0; i < points; ++i) {
    std::vector<double> at;
    for (const TrialRecord& r : rs)
      if (i < r.curve.size()) at.push_back(r.curve[i].mean_score);
    const MeanCi c = Ci(at);
    const int episodes = rs.front().curve[i].episodes;
    for (const std::string& f : {p.name + "_known", p.name + "_unknown"}) {
      const bool known_figure = f == p.name + "_known";
      if (!a.none && known_figure != (a.intention == "known")) continue;
      fig.curves << FitFileStem(f) << ",\"" << label << "\"," << episodes << "," << c.mean << ","
                 << (c.has_ci() ? c.low : c.mean) << "," << (c.has_ci() ? c.high : c.mean) << "\n";
    }
  }
}

// The advice a method used so far at each episode, mean over its trials.
void MethodBudgetUse(const PanelInfo& p, const ArmInfo& a, const std::vector<TrialRecord>& rs,
                     Figures& fig) {
  const std::string label = CurveLabel(a);
  const std::size_t episodes = rs.front().episodes.size();
  std::vector<double> used(episodes, 0.0);
  for (const TrialRecord& r : rs) {
    double cumulative = 0;
    for (std::size_t e = 0; e < episodes && e < r.episodes.size(); ++e)
      used[e] += (cumulative += r.episodes[e].advice);
  }
  for (std::size_t e = 0; e < episodes; ++e)
    fig.budget << "\"" << p.name << ": " << label << "\"," << e + 1 << ","
               << used[e] / static_cast<double>(rs.size()) << "\n";
}

// The panel's two curve figures (one per intention): their titles and captions.
void PanelCurveFigures(const StoreData& d, const PanelInfo& p, Figures& fig, ReportWriter& w) {
  const std::string ylabel =
      fmt::format("average score over {} evaluation games (points)", d.eval_games());
  for (const std::string intention : {"known", "unknown"}) {
    const std::string f = FitFileStem(p.name + "_" + intention);
    const std::string title = (p.name == "low"    ? std::string("Low-asymptote student")
                               : p.name == "high" ? std::string("High-asymptote student")
                                                  : "Panel " + p.name) +
                              ", intention " + (intention == "known" ? "known" : "not known");
    fig.meta << f << ",\"" << title << "\",training episodes,\"" << ylabel << "\"\n";
    w.AddCaption("figures/curves_" + f + ".png",
                 fmt::format("{}: the student's average score over {} evaluation games every {} "
                             "training episodes, mean over {} trials; band: 95% CI of the mean "
                             "(t, over trials).",
                             title, d.eval_games(), d.eval_every(), d.trials()));
  }
}

// Each method's gain over no advice: ours paired by trial, the paper's from its table.
void GainTable(const StoreData& d, const PanelInfo& p, const std::string& none_arm,
               ReportWriter& w) {
  const bool paper_panel = IsPaperPanel(p);
  w.md << "\nGain over no advice (score points): ours, the mean of the paired differences with "
          "their 95% CI"
       << (paper_panel ? "; the paper's, its score minus its no-advice score" : "") << ".\n\n"
       << "| method | intention | gain (ours) |" << (paper_panel ? " gain (paper) |" : "")
       << "\n|---|---|---|" << (paper_panel ? "---|" : "") << "\n";
  const auto base = Metric(d, none_arm);
  for (const auto& a : p.arms) {
    if (a.none) continue;
    const MeanCi gain = Ci(Differences(Metric(d, a.arm), base));
    w.md << "| " << Label(a) << " | " << (a.intention == "known" ? "known" : "not known") << " | "
         << gain.Text() << (gain.Excludes(0) ? "*" : "") << " |";
    if (paper_panel)
      w.md << " " << F(PaperScore(p.name, a.method) - PaperScore(p.name, "none"), 1) << " |";
    w.md << "\n";
  }
}

// The note under the tables: where the figures are, and the family each mark is corrected
// over, by name (this panel's stored arms of the method's intention and no advice).
void FamilyNote(const StoreData& d, const PanelInfo& p, const Family& known, const Family& unknown,
                ReportWriter& w) {
  auto members = [&](bool known_intention) {
    std::string out;
    for (const auto& a : p.arms)
      if (d.Arm(a.arm) && (a.none || (a.intention == "known") == known_intention))
        out += (out.empty() ? "" : "; ") + Label(a);
    return out;
  };
  w.md << fmt::format(
      "\nLearning curves: `figures/curves_{0}.png`, `figures/curves_{4}.png`. "
      "↑/↓: significantly above/below no advice by a paired t-test over {1} trials, "
      "Bonferroni-corrected over every pair of the method's family in this panel. A "
      "known-intention method's family: {5} ({2} pairs). Any other method's family: {6} ({3} "
      "pairs).{7}\n\n",
      FitFileStem(p.name + "_known"), known.n(), known.pairs(), unknown.pairs(),
      FitFileStem(p.name + "_unknown"), members(true), members(false),
      IsPaperPanel(p)
          ? " The claims below are tested within the paper's own methods of each figure, "
            "so a claim's family can be smaller than a mark's; each claim says how many "
            "pairs it is corrected over."
          : "");
}

void PanelBlock(const StoreData& d, const PanelInfo& p, Figures& fig, ReportWriter& w) {
  const std::string none_arm = NoAdviceArm(p);
  const Family known(d, IntentionFamily(p, true)), unknown(d, IntentionFamily(p, false));
  PanelHeading(p, w);
  for (const auto& a : p.arms) {
    MethodRow(d, p, a, none_arm, a.intention == "known" ? known : unknown, w);
    const auto* rs = d.Arm(a.arm);
    if (!rs || rs->empty()) continue;
    MethodCurve(p, a, *rs, fig);
    if (!a.none) MethodBudgetUse(p, a, *rs, fig);
  }
  PanelCurveFigures(d, p, fig, w);
  GainTable(d, p, none_arm, w);
  FamilyNote(d, p, known, unknown, w);
}

}  // namespace

void AdviceDistributionSection(const StoreData& d, ReportWriter& w) {
  w.md << "## Table \"perf\": how to distribute advice\n\n";
  w.ScaleNote(d);
  w.md << fmt::format(
      "Score = the student's average score: the mean of its evaluation points after each block "
      "of {} training episodes ({} games each, {} episodes in all), mean and 95% CI over trials; "
      "session = student episodes per teacher-training session; finish = the mean student "
      "episode in which the budget ran out, over the trials where it did (k of n). ⚠: the "
      "paper's score is outside our CI. Zimmer's teacher reward is our own Pac-Man stand-in "
      "(the paper does not give one for Pac-Man).\n\n",
      d.eval_every(), d.eval_games(), d.episodes());
  ActingPolicies(d, w);
  Figures fig{w.Csv("curves.csv", "figure,label,episodes,mean,ci_low,ci_high"),
              w.Csv("budget_use.csv", "label,episode,advice_used"),
              w.Csv("figures.csv", "figure,title,xlabel,ylabel")};
  const auto panels = Panels(d);
  bool extra = false;
  for (const auto& p : panels) {
    if (p.name != "low" && p.name != "high") {
      extra = true;
      continue;
    }
    PanelBlock(d, p, fig, w);
    w.md << "Paper claims:\n";
    PerfClaims(d, p.name, w);
    w.md << "\n";
  }
  if (extra) {
    w.md << "### Panels the paper does not have\n\nThe same tables for the store's other "
            "panels; the paper has no numbers for them, so nothing is compared or claimed.\n\n";
    for (const auto& p : panels)
      if (p.name != "low" && p.name != "high") PanelBlock(d, p, fig, w);
  }
  w.md << "Budget use over episodes: `figures/budget_use.png`"
       << (extra ? " (the paper's panels) and `figures/budget_use_other.png` (the others)" : "")
       << ".\n\n";
  const std::string caption = fmt::format(
      "Advice used so far (pieces of advice, of the budget) against the student's training "
      "episode (log scale), mean over {} trials, one line per panel and method",
      d.trials());
  w.AddCaption("figures/budget_use.png", caption + (extra ? ", the paper's panels." : "."));
  if (extra) w.AddCaption("figures/budget_use_other.png", caption + ", the other panels.");
}

}  // namespace ltt::report
