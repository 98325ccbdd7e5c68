#include "ltt/report/report.h"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "ltt/analysis/store_stats.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/report/paper_numbers.h"
#include "ltt/stats/descriptives.h"
#include "ltt/stats/distributions.h"
#include "ltt/stats/rank_correlation.h"
#include "ltt/store/result_store.h"

namespace ltt {

extern const char* const kPlotScript;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One experiment's store, indexed by arm.
struct StoreData {
  std::string path, name, scale, commit;
  std::map<std::string, std::vector<TrialRecord>> arms;  // finished trials, by trial index
  int failed = 0;
  double job_seconds = 0;

  const std::vector<TrialRecord>* Arm(const std::string& arm) const {
    const auto it = arms.find(arm);
    return it == arms.end() ? nullptr : &it->second;
  }
};

StoreData LoadStore(const std::string& path) {
  StoreData d;
  d.path = path;
  ResultStore store = ResultStore::OpenReadOnly(path);
  const Manifest m = store.manifest();
  d.commit = m.git_commit;
  try {
    const toml::table config = toml::parse(m.config_text);
    d.name = config["experiment"]["name"].value_or(std::string());
    d.scale = config["experiment"]["scale"].value_or(std::string());
  } catch (const toml::parse_error&) {
    throw Error(path + ": the stored config is not readable TOML");
  }
  for (TrialRecord& r : store.Load()) {
    d.job_seconds += r.seconds;
    if (r.failed) {
      ++d.failed;
      continue;
    }
    d.arms[r.arm].push_back(std::move(r));
  }
  return d;
}

double Number(const nlohmann::json& summary, const char* key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_number() ? it->get<double>() : kNaN;
}

std::string F(double v, int digits = 1) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}f}", v, digits);
}

struct MeanCi {
  double mean = kNaN, low = kNaN, high = kNaN;
  int n = 0;
  bool has_ci() const { return std::isfinite(low); }
  std::string Text(int digits = 1) const {
    if (n == 0) return "n/a";
    if (!has_ci()) return F(mean, digits) + " (n " + std::to_string(n) + ")";
    return fmt::format("{} [{}, {}]", F(mean, digits), F(low, digits), F(high, digits));
  }
  bool Excludes(double v) const { return has_ci() && (v < low || v > high); }
};

MeanCi Ci(const std::vector<double>& v) {
  MeanCi c;
  c.n = static_cast<int>(v.size());
  if (v.empty()) return c;
  if (v.size() < 2) {  // a mean without an interval
    c.mean = Summarize(v).mean;
    return c;
  }
  const Descriptives d = Describe(v);
  c.mean = d.summary.mean;
  c.low = d.ci.low;
  c.high = d.ci.high;
  return c;
}

// The metric of every finished trial of an arm, by trial index.
std::map<int, double> Metric(const StoreData& d, const std::string& arm,
                             const char* key = "average_score") {
  std::map<int, double> out;
  if (const auto* trials = d.Arm(arm))
    for (const TrialRecord& r : *trials) out[r.trial] = Number(r.summary, key);
  return out;
}

std::vector<double> Values(const std::map<int, double>& m) {
  std::vector<double> v;
  for (const auto& [_, x] : m) v.push_back(x);
  return v;
}

// Paired differences a - b over the trial indices both have.
std::vector<double> Differences(const std::map<int, double>& a, const std::map<int, double>& b) {
  std::vector<double> d;
  for (const auto& [t, x] : a)
    if (const auto it = b.find(t); it != b.end()) d.push_back(x - it->second);
  return d;
}

struct Claim {
  std::string text;
  std::optional<bool> held;  // nullopt: could not be tested
  std::string evidence;
};

// f(sign) when the comparison could be made
std::optional<bool> Test(const std::optional<int>& sign, bool (*f)(int)) {
  if (!sign) return std::nullopt;
  return f(*sign);
}

std::string Mark(const std::optional<bool>& held) {
  return !held ? "not tested" : *held ? "**held**" : "**not held**";
}

// The paired tests of one panel, as `ltt stats` computes them (Bonferroni over all pairs of
// the panel; a pair whose differences do not vary is not significant).
class Panel {
 public:
  Panel(const StoreStats& stats, const std::string& name) {
    for (const PanelStats& p : stats.panels)
      if (p.panel == name) panel_ = &p;
    if (panel_)
      for (const ArmComparison& c : panel_->comparisons) n_ = std::max(n_, c.n_pairs);
  }
  bool ok() const { return panel_ != nullptr && n_ >= 2; }
  int n() const { return n_; }
  // sign of a - b if significant after Bonferroni: +1, -1, or 0 (not significant)
  std::optional<int> Significant(const std::string& a, const std::string& b) const {
    const auto [c, sign] = Find(a, b);
    if (!c || c->n_pairs < 2 || !c->mean_difference) return std::nullopt;
    if (!c->significant) return 0;
    return sign * *c->mean_difference > 0 ? 1 : -1;
  }
  std::string Evidence(const std::string& a, const std::string& b) const {
    const auto [c, sign] = Find(a, b);
    if (!c || !c->mean_difference) return "n/a";
    return fmt::format("{} - {} = {:+.1f}, Bonferroni p = {}", a, b, sign * *c->mean_difference,
                       c->p_adjusted ? fmt::format("{:.3g}", *c->p_adjusted) : "n/a");
  }

 private:
  // the comparison of a and b, and +1 when it is stored as a - b, -1 when as b - a
  std::pair<const ArmComparison*, double> Find(const std::string& a, const std::string& b) const {
    if (panel_)
      for (const ArmComparison& c : panel_->comparisons) {
        if (c.first == a && c.second == b) return {&c, 1.0};
        if (c.first == b && c.second == a) return {&c, -1.0};
      }
    return {nullptr, 1.0};
  }
  const PanelStats* panel_ = nullptr;
  int n_ = 0;
};

class ReportWriter {
 public:
  explicit ReportWriter(std::string out) : out_(std::move(out)) {
    std::filesystem::create_directories(out_ + "/data");
  }
  std::ostringstream md;
  std::vector<Claim> claims;

  std::ofstream Csv(const std::string& name, const std::string& header) {
    std::ofstream f(out_ + "/data/" + name);
    if (!f) throw Error(out_ + "/data/" + name + ": cannot write");
    f << header << "\n";
    return f;
  }
  void AddClaim(const std::string& section, Claim c) {
    md << "- " << c.text << ": " << Mark(c.held) << " (" << c.evidence << ")\n";
    c.text = section + ": " + c.text;
    claims.push_back(std::move(c));
  }
  const std::string& out() const { return out_; }

 private:
  std::string out_;
};

// --- table "teacherperf" ---------------------------------------------------------------
void TeachersSection(const StoreData& d, ReportWriter& w) {
  w.md << "## Table \"teacherperf\": acting quality of the teachers\n\n"
       << "Each teacher trained 1000 episodes (at this scale: see the store's config), then played "
          "greedily alone. Mean with its 95% CI (t, over the evaluation games); ⚠ marks a paper "
          "value "
          "outside our CI.\n\n"
       << "| teacher | mean (ours) | mean (paper) | CV (ours) | CV (paper) | SD (ours) | SD "
          "(paper) | "
          "TD-error % (ours) |\n|---|---|---|---|---|---|---|---|\n";
  std::string best, worst;
  double best_mean = -1e300, worst_mean = 1e300;
  std::vector<std::pair<double, std::string>> cvs;
  for (const auto& t : paper::kTeacherQuality) {
    const auto* trials = d.Arm("acting/" + std::string(t.acting));
    if (!trials || trials->empty()) {
      w.md << "| " << t.label << " | missing | " << F(t.mean, 2) << " | | " << F(t.cv, 2) << " | | "
           << F(t.sd, 2) << " | |\n";
      continue;
    }
    const nlohmann::json& s = trials->front().summary;
    const double mean = Number(s, "mean"), sd = Number(s, "sd"), cv = Number(s, "cv");
    const double n = Number(s, "games");
    MeanCi ci;
    ci.mean = mean;
    ci.n = static_cast<int>(std::isfinite(n) ? n : 0);
    if (ci.n >= 2) {
      const double half = StudentTQuantile(0.975, n - 1) * sd / std::sqrt(n);
      ci.low = mean - half;
      ci.high = mean + half;
    }
    w.md << "| " << t.label << " | " << ci.Text() << (ci.Excludes(t.mean) ? " ⚠" : "") << " | "
         << F(t.mean, 2) << " | " << F(cv, 2) << " | " << F(t.cv, 2) << " | " << F(sd, 1) << " | "
         << F(t.sd, 2) << " | " << F(Number(s, "td_error_pct"), 3) << " |\n";
    if (mean > best_mean) best_mean = mean, best = std::string(t.acting);
    if (mean < worst_mean) worst_mean = mean, worst = std::string(t.acting);
    cvs.emplace_back(cv, std::string(t.acting));
  }
  w.md << "\nPaper claims:\n";
  auto claim = [&](const std::string& text, std::optional<bool> held, const std::string& ev) {
    w.AddClaim("teacherperf", {text, held, ev});
  };
  const bool have = !best.empty();
  claim("the gamma 0.9 Q-learner is the best actor",
        have ? std::optional<bool>(best == "q-gamma-0.9") : std::nullopt,
        "best: " + (have ? best : "n/a"));
  claim("R-learning is the weakest actor",
        have ? std::optional<bool>(worst == "r-learning") : std::nullopt,
        "weakest: " + (have ? worst : "n/a"));
  std::sort(cvs.begin(), cvs.end());
  claim("gamma 0.999 and R-learning have the lowest CV",
        cvs.size() >= 2 ? std::optional<bool>(
                              (cvs[0].second == "q-gamma-0.999" || cvs[0].second == "r-learning") &&
                              (cvs[1].second == "q-gamma-0.999" || cvs[1].second == "r-learning"))
                        : std::nullopt,
        cvs.size() >= 2 ? "lowest: " + cvs[0].second + ", " + cvs[1].second : "n/a");
  w.md << "\n";
}

// --- figure "RLearning" -----------------------------------------------------------------
void AdviceQualitySection(const StoreData& d, ReportWriter& w) {
  const std::vector<std::string> students = {"0.05", "0.2", "0.6", "0.9", "0.999"};
  const std::vector<std::string> teachers = {"q-gamma-0.05", "q-gamma-0.2",   "q-gamma-0.6",
                                             "q-gamma-0.9",  "q-gamma-0.999", "r-learning"};
  w.md << "## Figure \"RLearning\": advice quality against the teacher's discount\n\n"
       << "Improvement of each student's average score with Every-4-Steps advice over the same "
          "student "
          "without advice (paired by trial, 95% CI of the paired differences, G17); * marks a CI "
          "that "
          "excludes 0. Figure: `figures/advice_quality.png`.\n\n| student gamma |";
  for (const auto& t : teachers) w.md << " " << t << " |";
  w.md << "\n|---|";
  for (std::size_t i = 0; i < teachers.size(); ++i) w.md << "---|";
  w.md << "\n";
  auto csv = w.Csv("advice_quality.csv", "student,teacher,improvement,ci_low,ci_high,n");
  std::map<std::string, MeanCi> cell;
  for (const auto& s : students) {
    w.md << "| " << s << " |";
    const auto base = Metric(d, "student-" + s + "/none");
    for (const auto& t : teachers) {
      const MeanCi c = Ci(Differences(Metric(d, "student-" + s + "/" + t), base));
      cell[s + "/" + t] = c;
      w.md << " " << c.Text(0) << (c.Excludes(0.0) ? "*" : "") << " |";
      if (c.n > 0)
        csv << s << "," << t << "," << c.mean << "," << (c.has_ci() ? c.low : c.mean) << ","
            << (c.has_ci() ? c.high : c.mean) << "," << c.n << "\n";
    }
    w.md << "\n";
  }
  w.md << "\nPaper claims:\n";
  for (const std::string t : {"r-learning", "q-gamma-0.999"}) {
    bool all = true, any = false;
    std::string ev;
    for (const auto& s : students) {
      const MeanCi& c = cell[s + "/" + t];
      if (c.n == 0) continue;
      any = true;
      all = all && c.mean > 0;
      ev += (ev.empty() ? "" : ", ") + s + ": " + F(c.mean, 0);
    }
    w.AddClaim("RLearning",
               {"the " + t + " teacher helps every student (mean improvement > 0)",
                any ? std::optional<bool>(all) : std::nullopt, ev.empty() ? "no data" : ev});
  }
  const MeanCi& neg = cell["0.2/q-gamma-0.2"];
  w.AddClaim("RLearning",
             {"the gamma 0.2 teacher makes the gamma 0.2 student significantly worse",
              neg.has_ci() ? std::optional<bool>(neg.high < 0) : std::nullopt, neg.Text(0)});
  w.md << "\n";
}

// --- figure "RLearningCor" --------------------------------------------------------------
void TeacherSelectionSection(const StoreData& d, ReportWriter& w) {
  std::map<std::string, std::vector<double>> v;
  const auto student = Metric(d, "every-4");
  if (const auto* acting = d.Arm("acting/q-teacher")) {
    for (const TrialRecord& r : *acting) {
      const auto it = student.find(r.trial);
      if (it == student.end()) continue;
      const double sd = Number(r.summary, "sd");
      v["mean"].push_back(Number(r.summary, "mean"));
      v["variance"].push_back(sd * sd);
      v["cv"].push_back(Number(r.summary, "cv"));
      v["td"].push_back(Number(r.summary, "td_error_pct"));
      v["student"].push_back(it->second);
    }
  }
  const std::size_t n = v["student"].size();
  w.md << "## Figure \"RLearningCor\": what predicts a good teacher\n\n"
       << n
       << " independently trained Q-learning teachers, each evaluated alone and each advising one "
       << "student (Every-4-Steps). One-tailed Spearman correlations (direction as the paper's); "
          "figure: "
          "`figures/correlation.png`.\n\n| pair | r (ours) | one-tailed p | r (paper) | paper says "
          "|\n|---|---|---|---|---|\n";
  const std::vector<std::string> names = {"mean", "variance", "cv", "td", "student"};
  auto csv = w.Csv("correlation.csv", "name,mean,variance,cv,td,student");
  for (const auto& a : names) {
    csv << a;
    for (const auto& b : names) {
      double r = kNaN;
      if (n >= 3) {
        try {
          r = a == b ? 1.0 : Spearman(v[a], v[b]).r;
        } catch (const Error&) {
        }
      }
      csv << "," << (std::isfinite(r) ? r : 0.0);
    }
    csv << "\n";
  }
  std::vector<Claim> pending;
  for (const auto& c : paper::kCorrelations) {
    std::optional<RankCorrelation> rc;
    if (n >= 3) {
      try {
        rc = Spearman(v[std::string(c.x)], v[std::string(c.y)]);
      } catch (const Error&) {
      }
    }
    const bool negative = c.r < 0;
    const double p = rc ? (negative ? rc->p.less : rc->p.greater) : kNaN;
    w.md << "| " << c.label << " | " << (rc ? F(rc->r, 2) : "n/a") << " | " << F(p, 3) << " | "
         << F(c.r, 2) << " | " << c.claim << " |\n";
    std::optional<bool> held;
    if (rc) {
      if (c.x == "td" && c.y == "student")
        held = std::fabs(rc->r) < 0.05;
      else if (c.x == "mean")
        held = rc->r > 0;
      else
        held = rc->r < 0 && p < 0.05;
    }
    pending.push_back(
        {std::string(c.label) + ": " + std::string(c.claim), held,
         rc ? fmt::format("r = {:.2f}, p = {:.3g}, n = {}", rc->r, p, n) : "too few teachers"});
  }
  w.md << "\nPaper claims:\n";
  for (Claim& c : pending) w.AddClaim("RLearningCor", std::move(c));
  w.md << "\n";
}

// --- table "perf" and its learning curves --------------------------------------------------
void AdviceDistributionSection(const StoreData& d, ReportWriter& w) {
  StatsOptions options;
  options.store = d.path;
  options.resamples = 200;  // only the paired tests are used here
  const StoreStats stats = StatsForStore(d.path, options);
  w.md
      << "## Table \"perf\": how to distribute advice\n\n"
      << "Average score = mean of the evaluation points after the training blocks (G8), mean and "
         "95% CI "
         "over trials; session = student episodes per teacher-training session; finish = mean "
         "student "
         "episode in which the budget ran out. ↑/↓: significantly above/below no advice (paired t, "
         "Bonferroni over all pairs of the student's panel). ⚠: the paper's score is outside our "
         "CI. "
         "Zimmer's reward is our own Pac-Man stand-in (G14).\n\n";
  auto curves = w.Csv("curves.csv", "figure,arm,episodes,mean,ci_low,ci_high");
  auto budget = w.Csv("budget_use.csv", "arm,episode,advice_used");
  for (const std::string level : {"low", "high"}) {
    std::vector<std::string> arms;
    for (const auto& m : paper::kDistribution) arms.push_back(level + "/" + std::string(m.method));
    const Panel panel(stats, level);
    w.md << "### "
         << (level == "low" ? "Low-asymptote student (Sarsa, depth features)"
                            : "High-asymptote student (Sarsa, custom features)")
         << "\n\n| method | intention | score (ours) | score (paper) | session (ours) | session "
            "(paper) | finish (ours) | finish (paper) |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& m : paper::kDistribution) {
      const std::string arm = level + "/" + std::string(m.method);
      const MeanCi score = Ci(Values(Metric(d, arm)));
      const double paper_score = level == "low" ? m.low_score : m.high_score;
      const double paper_session = level == "low" ? m.low_session : m.high_session;
      const double paper_finish = level == "low" ? m.low_finish : m.high_finish;
      std::string sig;
      if (m.method != "none")
        if (const auto s = panel.Significant(arm, level + "/none"); s && *s != 0)
          sig = *s > 0 ? " ↑" : " ↓";
      std::string session = "–";
      if (const auto* t = d.Arm("teacher/" + arm); t && !t->empty())
        session = F(Number(t->front().summary, "mean_session_episodes"), 1);
      std::vector<double> finish;
      if (const auto* trials = d.Arm(arm))
        for (const TrialRecord& r : *trials)
          if (const double f = Number(r.summary, "budget_finish_episode"); std::isfinite(f))
            finish.push_back(f);
      const MeanCi fin = Ci(finish);
      w.md << "| " << m.label << " | " << m.intention << " | " << score.Text() << sig
           << (score.Excludes(paper_score) ? " ⚠" : "") << " | " << F(paper_score, 2) << " | "
           << session << " | " << (paper_session < 0 ? "–" : F(paper_session, 0)) << " | "
           << (m.method == "none" ? "–"
               : fin.n            ? F(fin.mean, 1)
                                  : "lasted")
           << " | " << (paper_finish < 0 ? "–" : F(paper_finish, 0)) << " |\n";
      // curves and budget use
      if (const auto* trials = d.Arm(arm); trials && !trials->empty()) {
        const std::string fig_known = level + "_known", fig_unknown = level + "_unknown";
        const bool known = m.intention == std::string_view("known"), none = m.method == "none";
        const std::size_t points = trials->front().curve.size();
        for (std::size_t p = 0; p < points; ++p) {
          std::vector<double> at;
          for (const TrialRecord& r : *trials)
            if (p < r.curve.size()) at.push_back(r.curve[p].mean_score);
          const MeanCi c = Ci(at);
          const int episodes = trials->front().curve[p].episodes;
          auto row = [&](const std::string& fig) {
            curves << fig << "," << m.method << "," << episodes << "," << c.mean << ","
                   << (c.has_ci() ? c.low : c.mean) << "," << (c.has_ci() ? c.high : c.mean)
                   << "\n";
          };
          if (known || none) row(fig_known);
          if (!known || none) row(fig_unknown);
        }
        if (!none) {
          const std::size_t episodes = trials->front().episodes.size();
          std::vector<double> used(episodes, 0.0);
          for (const TrialRecord& r : *trials) {
            double cumulative = 0;
            for (std::size_t e = 0; e < episodes && e < r.episodes.size(); ++e)
              used[e] += (cumulative += r.episodes[e].advice);
          }
          for (std::size_t e = 0; e < episodes; ++e)
            budget << arm << "," << e + 1 << "," << used[e] / static_cast<double>(trials->size())
                   << "\n";
        }
      }
    }
    w.md << "\nLearning curves: `figures/curves_" << level << "_known.png`, `figures/curves_"
         << level << "_unknown.png`. "
         << (panel.ok() ? fmt::format("Paired tests over {} trials.", panel.n())
                        : std::string("Paired tests not possible: too few trials"))
         << "\n\nPaper claims:\n";
    auto sig = [&](const std::string& a, const std::string& b) {
      return panel.Significant(level + "/" + a, level + "/" + b);
    };
    auto ev = [&](const std::string& a, const std::string& b) {
      return panel.Evidence(level + "/" + a, level + "/" + b);
    };
    auto both = [](std::optional<int> x, std::optional<int> y,
                   const std::function<bool(int, int)>& f) -> std::optional<bool> {
      if (!x || !y) return std::nullopt;
      return f(*x, *y);
    };
    const std::string section = "perf (" + level + ")";
    if (level == "low") {
      w.AddClaim(section, {"known intention: Zimmer > off-student Q-Teaching (p < 0.05)",
                           Test(sig("zimmer", "qteach-off-known"), [](int s) { return s > 0; }),
                           ev("zimmer", "qteach-off-known")});
      w.AddClaim(section,
                 {"known intention: off-student Q-Teaching > Mistake Correcting (p < 0.05)",
                  Test(sig("qteach-off-known", "mistake"), [](int s) { return s > 0; }),
                  ev("qteach-off-known", "mistake")});
      w.AddClaim(section, {"known intention: Mistake Correcting ≈ on-student Q-Teaching (no "
                           "significant difference)",
                           Test(sig("mistake", "qteach-on"), [](int s) { return s == 0; }),
                           ev("mistake", "qteach-on")});
      std::optional<bool> all = true;
      std::string evs;
      for (const std::string m : {"zimmer", "qteach-off-known", "mistake", "qteach-on"}) {
        const auto s = sig(m, "none");
        if (!s)
          all = std::nullopt;
        else if (all)
          all = *all && *s > 0;
        evs += (evs.empty() ? "" : "; ") + ev(m, "none");
      }
      w.AddClaim(section, {"known intention: all four methods > no advice (p < 0.05)", all, evs});
      w.AddClaim(
          section,
          {"unknown intention: off-student Q-Teaching ≥ Importance Advising (not significant)",
           Test(sig("qteach-off-unknown", "importance"), [](int s) { return s >= 0; }),
           ev("qteach-off-unknown", "importance")});
      w.AddClaim(section, {"unknown intention: Importance Advising > Early Advising (p < 0.05)",
                           Test(sig("importance", "early"), [](int s) { return s > 0; }),
                           ev("importance", "early")});
    } else {
      std::optional<bool> best = true;
      std::string evs;
      for (const std::string m : {"zimmer", "qteach-off-known", "qteach-on", "none"}) {
        const auto s = sig("mistake", m);
        if (!s)
          best = std::nullopt;
        else if (best)
          best = *best && *s > 0;
        evs += (evs.empty() ? "" : "; ") + ev("mistake", m);
      }
      w.AddClaim(section, {"known intention: Mistake Correcting is significantly best", best, evs});
      w.AddClaim(
          section,
          {"unknown intention: Importance Advising ≥ off-student Q-Teaching (not significant)",
           both(sig("importance", "qteach-off-unknown"), std::optional<int>(0),
                [](int s, int) { return s >= 0; }),
           ev("importance", "qteach-off-unknown")});
      std::optional<bool> not_worse = true;
      evs.clear();
      for (const std::string m : {"importance", "qteach-off-unknown", "early"}) {
        const auto s = sig("none", m);
        if (!s)
          not_worse = std::nullopt;
        else if (not_worse)
          not_worse = *not_worse && *s >= 0;
        evs += (evs.empty() ? "" : "; ") + ev("none", m);
      }
      w.AddClaim(section,
                 {"unknown intention: no advice is not significantly worse", not_worse, evs});
    }
    w.md << "\n";
  }
  w.md << "Budget use over episodes: `figures/budget_use.png`.\n\n";
}

}  // namespace

ReportResult WriteReport(const ReportOptions& o) {
  if (o.stores.empty()) throw Error("report: no stores given");
  // every store is read before the folder is made, so a bad store leaves nothing behind
  std::error_code ec;
  std::vector<StoreData> stores;
  for (const auto& path : o.stores) {
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such results store");
    stores.push_back(LoadStore(path));
  }
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw Error(o.out_dir + ": cannot create the report folder: " + ec.message());
  ReportWriter w(o.out_dir);
  w.md << "# ltt reproduction of \"Learning to Teach Reinforcement Learning Agents\"\n\n";
  if (!o.title_note.empty()) w.md << o.title_note << "\n\n";
  w.md << "| experiment | scale | trials stored | failed | job time (s) | commit "
          "|\n|---|---|---|---|---|---|\n";
  for (const auto& s : stores) {
    std::size_t n = 0;
    for (const auto& [_, v] : s.arms) n += v.size();
    w.md << "| " << s.name << " | " << (s.scale.empty() ? "full" : s.scale) << " | " << n << " | "
         << s.failed << " | " << F(s.job_seconds, 1) << " | " << s.commit << " |\n";
  }
  w.md << "\n";
  const std::vector<std::pair<std::string, std::function<void(const StoreData&, ReportWriter&)>>>
      sections = {{"teachers", TeachersSection},
                  {"advice-quality", AdviceQualitySection},
                  {"teacher-selection", TeacherSelectionSection},
                  {"advice-distribution", AdviceDistributionSection}};
  for (const auto& [name, section] : sections) {
    bool found = false;
    for (const auto& s : stores)
      if (s.name == name) {
        section(s, w);
        found = true;
      }
    if (!found) w.md << "## " << name << "\n\nNo store for this experiment was given.\n\n";
  }
  ReportResult result;
  // figures: the embedded script, run with Debian's python3
  const std::string script = o.out_dir + "/plot_report.py";
  {
    std::ofstream f(script);
    f << kPlotScript;
  }
  if (o.figures) {
    const std::string command =
        o.python + " " + script + " " + o.out_dir + " > " + o.out_dir + "/figures.log 2>&1";
    const int rc = std::system(command.c_str());
    std::ifstream log(o.out_dir + "/figures.log");
    for (std::string line; std::getline(log, line);)
      if (line.size() > 4 && line.substr(line.size() - 4) == ".png") result.figures.push_back(line);
    if (rc != 0) {
      result.figures_skipped = true;
      result.figures_note = "figures were skipped: " + o.python +
                            " with matplotlib is not available (see figures.log)";
    }
  } else {
    result.figures_skipped = true;
    result.figures_note = "figures were skipped (--no-figures)";
  }
  w.md << "## Figures\n\n";
  if (result.figures_skipped)
    w.md << result.figures_note
         << ". The tables above are complete; the data of every figure is in `data/`.\n\n";
  for (const auto& f : result.figures) {
    const std::string rel = std::filesystem::path(f).lexically_relative(o.out_dir).string();
    w.md << "![" << rel << "](" << rel << ")\n\n";
  }
  w.md << "## Claims\n\n| claim | result |\n|---|---|\n";
  for (const Claim& c : w.claims) {
    ++result.claims_total;
    result.claims_held += c.held.value_or(false) ? 1 : 0;
    w.md << "| " << c.text << " | " << Mark(c.held) << " |\n";
  }
  w.md << "\n" << result.claims_held << " of " << result.claims_total << " claims held.\n";
  result.report_path = o.out_dir + "/report.md";
  std::ofstream f(result.report_path);
  if (!f) throw Error(result.report_path + ": cannot write");
  f << w.md.str();
  return result;
}

}  // namespace ltt
