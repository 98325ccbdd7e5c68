// Table "teacherperf": the acting quality of the six candidate teachers.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "ltt/stats/distributions.h"
#include "report/paper_numbers.h"
#include "report/sections.h"

namespace ltt::report {

std::map<std::string, ActingStats> TeacherActing(const StoreData& d) {
  std::map<std::string, ActingStats> out;
  for (const auto& t : paper::kTeacherQuality) {
    const auto* trials = d.Arm("acting/" + std::string(t.acting));
    if (!trials || trials->empty()) continue;
    const ActingSummary s = ActingOf(d, trials->front());
    ActingStats a;
    a.mean = s.mean;
    a.sd = s.sd;
    a.cv = s.cv;
    a.td = s.td_error_pct;
    a.games = s.games;
    out[std::string(t.acting)] = a;
  }
  return out;
}

double WelchLessP(const ActingStats& a, const ActingStats& b) {
  const double va = a.sd * a.sd / a.games, vb = b.sd * b.sd / b.games;
  const double se = std::sqrt(va + vb);
  if (!(se > 0) || a.games < 2 || b.games < 2) return kNaN;
  const double df = (va + vb) * (va + vb) / (va * va / (a.games - 1) + vb * vb / (b.games - 1));
  return StudentTCdf((a.mean - b.mean) / se, df);
}

void TeachersSection(const StoreData& d, const StoreData* other, ReportWriter& w) {
  const auto acting = TeacherActing(d);
  const std::string first = std::string(paper::kTeacherQuality[0].acting);
  const int episodes = d.ActingInt(first, "episodes");
  w.md << "## Table \"teacherperf\": acting quality of the teachers\n\n";
  w.ScaleNote(d);
  w.md << fmt::format(
      "From the {} store. Each teacher trained {} episodes, then played {} greedy games alone. "
      "Mean score with its 95% CI (t, over the evaluation games); ⚠ marks a paper value outside "
      "our CI. TD-error % is the mean |TD error / Q| over the evaluation steps.\n\n",
      d.name, episodes, d.ActingInt(first, "eval_games"));
  if (other) {
    const auto theirs = TeacherActing(*other);
    bool same = !theirs.empty() && theirs.size() == acting.size();
    for (const auto& [name, a] : acting) {
      const auto it = theirs.find(name);
      same = same && it != theirs.end() && it->second.mean == a.mean && it->second.sd == a.sd &&
             it->second.games == a.games;
    }
    w.md << (same ? fmt::format("The {} store's teachers are the same teachers: identical "
                                "evaluation results.\n\n",
                                other->name)
                  : fmt::format("⚠ The {} store's teachers differ from these (other seeds or "
                                "settings): its figure is not about the teachers of this "
                                "table.\n\n",
                                other->name));
  }
  w.md << "| teacher | mean (ours) | mean (paper) | CV (ours) | CV (paper) | SD (ours) | SD "
          "(paper) | TD-error % (ours) |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<double, std::string>> by_mean, by_cv;
  for (const auto& t : paper::kTeacherQuality) {
    const auto it = acting.find(std::string(t.acting));
    if (it == acting.end()) {
      w.md << "| " << t.label << " | missing | " << F(t.mean, 2) << " | | " << F(t.cv, 2) << " | | "
           << F(t.sd, 2) << " | |\n";
      continue;
    }
    const ActingStats& a = it->second;
    MeanCi ci;
    ci.mean = a.mean;
    ci.n = a.games;
    if (a.games >= 2) {
      const double half = StudentTQuantile(0.975, a.games - 1) * a.sd / std::sqrt(a.games);
      ci.low = a.mean - half;
      ci.high = a.mean + half;
    }
    w.md << "| " << t.label << " | " << ci.Text() << (ci.Excludes(t.mean) ? " ⚠" : "") << " | "
         << F(t.mean, 2) << " | " << F(a.cv, 2) << " | " << F(t.cv, 2) << " | " << F(a.sd, 1)
         << " | " << F(t.sd, 2) << " | " << F(a.td, 3) << " |\n";
    by_mean.emplace_back(-a.mean, it->first);
    by_cv.emplace_back(a.cv, it->first);
  }
  std::sort(by_mean.begin(), by_mean.end());
  std::sort(by_cv.begin(), by_cv.end());
  w.md << "\nPaper claims (the text's, and the order of its table):\n";
  auto claim = [&](const std::string& text, Verdict v, const std::string& ev, const char* rule) {
    w.AddClaim("teacherperf", {text, v, ev, rule}, d.paper_sizes());
  };
  const bool all = by_mean.size() == paper::kTeacherQuality.size();
  auto ranked = [&](std::size_t i) { return all ? by_mean[i].second : std::string("n/a"); };
  claim("table: the gamma 0.9 Q-learner is the best actor",
        all ? FromBool(ranked(0) == "q-gamma-0.9") : Verdict::kNotTested, "best: " + ranked(0),
        rule::kOrder);
  claim("\"a very low gamma value (0.05) came up second\"",
        all ? FromBool(ranked(1) == "q-gamma-0.05") : Verdict::kNotTested, "second: " + ranked(1),
        rule::kOrder);
  // R-learning against each Q-learner: one-sided Welch on the evaluation games, Bonferroni
  // over the five comparisons
  std::vector<Verdict> parts;
  std::string evidence;
  if (const auto r = acting.find("r-learning"); all && r != acting.end()) {
    for (const auto& [name, a] : acting) {
      if (name == "r-learning") continue;
      const double p = std::min(1.0, 5 * WelchLessP(r->second, a));
      parts.push_back(!std::isfinite(p) ? Verdict::kNotTested
                                        : FromBool(r->second.mean < a.mean && p < 0.05));
      evidence += fmt::format("{}vs {}: {:+.1f}, p = {:.3g}", evidence.empty() ? "" : "; ", name,
                              r->second.mean - a.mean, p);
    }
  }
  claim(
      "\"R-Learning had significantly worse average acting performance than all versions of "
      "Q-Learning\" (one-sided Welch, Bonferroni over the five)",
      parts.empty() ? Verdict::kNotTested : AllOf(parts), evidence.empty() ? "n/a" : evidence,
      rule::kWelch);
  const bool two = by_cv.size() >= 2;
  auto low_cv = [&](std::size_t i) { return by_cv[i].second; };
  claim("table: gamma 0.999 and R-learning have the two lowest CVs",
        two ? FromBool((low_cv(0) == "q-gamma-0.999" || low_cv(0) == "r-learning") &&
                       (low_cv(1) == "q-gamma-0.999" || low_cv(1) == "r-learning"))
            : Verdict::kNotTested,
        two ? "lowest: " + low_cv(0) + ", " + low_cv(1) : "n/a", rule::kOrder);
  w.md << "\n";
}

}  // namespace ltt::report
