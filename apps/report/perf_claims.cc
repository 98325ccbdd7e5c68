// The claims the paper's text makes about table "perf" and its four figures, each tested with
// the paired tests of that figure's own methods (Bonferroni over the figure's pairs).
#include <fmt/core.h>

#include <algorithm>

#include "report/paper_numbers.h"
#include "report/sections.h"

namespace ltt::report {
namespace {

double PaperLevelScore(const std::string& level, const std::string& method) {
  for (const auto& m : paper::kDistribution)
    if (m.method == method) return level == "low" ? m.low_score : m.high_score;
  return kNaN;
}

// Holds when the methods' mean scores come in the given order (best first).
Verdict InOrder(const StoreData& d, const std::string& level,
                const std::vector<std::string>& methods, std::string& evidence) {
  std::vector<std::pair<double, std::string>> means;
  for (const auto& m : methods) {
    const auto v = Values(Metric(d, level + "/" + m));
    if (v.empty()) return Verdict::kNotTested;
    means.emplace_back(Ci(v).mean, m);
  }
  bool ordered = true;
  for (std::size_t i = 0; i + 1 < means.size(); ++i)
    ordered = ordered && means[i].first > means[i + 1].first;
  for (const auto& [mean, m] : means)
    evidence += fmt::format("{}{} {:.1f}", evidence.empty() ? "" : ", ", m, mean);
  return FromBool(ordered);
}

}  // namespace

void PerfClaims(const StoreData& d, const std::string& level, ReportWriter& w) {
  const std::string L = level + "/";
  const Family known(
      d, {L + "zimmer", L + "qteach-off-known", L + "mistake", L + "qteach-on", L + "none"});
  const Family unknown(d, {L + "qteach-off-unknown", L + "importance", L + "early", L + "none"});
  const std::string section = "perf (" + level + ")";
  auto claim = [&](const std::string& text, Verdict v, const std::string& ev, const char* rule) {
    w.AddClaim(section, {text, v, ev, rule}, d.paper_sizes());
  };
  // the paper's difference a - b, the effect a test of "no difference" must be able to find
  auto effect = [&](const std::string& a, const std::string& b) {
    return PaperLevelScore(level, a) - PaperLevelScore(level, b);
  };
  auto power = [&](const Family& f, const std::string& a, const std::string& b) {
    return fmt::format("{}, power {} to find the paper's {:+.1f}", f.Evidence(L + a, L + b),
                       F(f.Power(L + a, L + b, effect(a, b)), 2), effect(a, b));
  };
  auto greater = [&](const Family& f, const std::string& a, const std::string& b) {
    return std::pair{f.Greater(L + a, L + b), f.Evidence(L + a, L + b)};
  };
  auto at_least = [&](const Family& f, const std::string& a, const std::string& b) {
    return std::pair{f.AtLeastNotSignificant(L + a, L + b, effect(a, b)), power(f, a, b)};
  };
  auto all = [&](const std::vector<std::pair<Verdict, std::string>>& parts) {
    std::vector<Verdict> v;
    std::string ev;
    for (const auto& [verdict, e] : parts) {
      v.push_back(verdict);
      ev += (ev.empty() ? "" : "; ") + e;
    }
    return std::pair{AllOf(v), ev};
  };
  auto add = [&](const std::string& text, const std::pair<Verdict, std::string>& r,
                 const char* rule) { claim(text, r.first, r.second, rule); };
  std::string ev;
  if (level == "low") {
    ev.clear();
    claim(
        "intention known: \"Zimmer's method performs best and off-student's policy Q-Teaching "
        "comes second\", Mistake Correcting \"comes third\", on-student Q-Teaching fourth "
        "(order of the means)",
        InOrder(d, level, {"zimmer", "qteach-off-known", "mistake", "qteach-on"}, ev), ev,
        rule::kOrder);
    add("intention known: Zimmer above off-student Q-Teaching \"with a statistically "
        "significant difference (p<0.05)\"",
        greater(known, "zimmer", "qteach-off-known"), rule::kPaired);
    add("intention known: on-student Q-Teaching below Mistake Correcting with a \"non-significant "
        "difference\"",
        at_least(known, "mistake", "qteach-on"), rule::kNoDifference);
    add("intention known: \"all methods performed statistically significantly better (p<0.05) "
        "than not advising\"",
        all({greater(known, "zimmer", "none"), greater(known, "qteach-off-known", "none"),
             greater(known, "mistake", "none"), greater(known, "qteach-on", "none")}),
        rule::kPaired);
    add("intention not known: \"off-student-policy Q-Teaching performs best while Importance "
        "Advising follows with a small performance difference (n.s.)\"",
        at_least(unknown, "qteach-off-unknown", "importance"), rule::kNoDifference);
    add("intention not known: Early Advising \"performs statistically significantly worse (at "
        "p<0.05)\" than off-student Q-Teaching",
        greater(unknown, "qteach-off-unknown", "early"), rule::kPaired);
    add("intention not known: Early Advising \"performs statistically significantly worse (at "
        "p<0.05)\" than Importance Advising",
        greater(unknown, "importance", "early"), rule::kPaired);
  } else {
    add("intention known: \"Mistake Correcting performed statistically significantly better "
        "(p<0.05) than all methods\"",
        all({greater(known, "mistake", "zimmer"), greater(known, "mistake", "qteach-off-known"),
             greater(known, "mistake", "qteach-on"), greater(known, "mistake", "none")}),
        rule::kPaired);
    ev.clear();
    claim(
        "intention known: \"Q-Teaching methods coming second and third (respectively) and "
        "Zimmer's method coming next\" (order of the means)",
        InOrder(d, level, {"qteach-off-known", "qteach-on", "zimmer"}, ev), ev, rule::kOrder);
    add("intention known: off-student, on-student Q-Teaching and Zimmer \"having non significant "
        "differences between them\"",
        all({at_least(known, "qteach-off-known", "qteach-on"),
             at_least(known, "qteach-on", "zimmer"),
             at_least(known, "qteach-off-known", "zimmer")}),
        rule::kNoDifference);
    add("intention not known: Q-Teaching second \"with the heuristic-based method importance "
        "advising performing better (non significant)\"",
        at_least(unknown, "importance", "qteach-off-unknown"), rule::kNoDifference);
    std::vector<std::pair<Verdict, std::string>> parts;
    for (const std::string m : {"importance", "qteach-off-unknown", "early"})
      parts.push_back({unknown.NotSignificantlyWorse(L + "none", L + m, effect("none", m)),
                       power(unknown, "none", m)});
    add("intention not known: \"no advising did not perform significantly worse compared to the "
        "rest of the methods\"",
        all(parts), rule::kNoDifference);
  }
  // the table: every known-intention method above every method that does not know it
  std::vector<std::pair<double, std::string>> known_means, unknown_means;
  for (const auto& m : paper::kDistribution) {
    if (m.method == "none") continue;
    const auto v = Values(Metric(d, L + std::string(m.method)));
    if (v.empty()) continue;
    (m.intention == std::string_view("known") ? known_means : unknown_means)
        .emplace_back(Ci(v).mean, std::string(m.method));
  }
  const bool have = known_means.size() == 4 && unknown_means.size() == 3;
  Verdict v = Verdict::kNotTested;
  ev = "n/a";
  if (have) {
    const auto lowest = *std::min_element(known_means.begin(), known_means.end());
    const auto highest = *std::max_element(unknown_means.begin(), unknown_means.end());
    v = FromBool(lowest.first > highest.first);
    ev = fmt::format("lowest known: {} {:.1f}; highest not known: {} {:.1f}", lowest.second,
                     lowest.first, highest.second, highest.first);
  }
  claim(
      "table: \"All methods knowing the student's intention performed better than those not\" "
      "(every known-intention mean above every other advising method's)",
      v, ev, rule::kOrder);
}

}  // namespace ltt::report
