// Figure "RLearningCor": which of a teacher's own statistics predict its student's score.
#include <fmt/core.h>

#include <cmath>

#include "ltt/core/error.h"
#include "ltt/stats/distributions.h"
#include "ltt/stats/power.h"
#include "ltt/stats/rank_correlation.h"
#include "report/paper_numbers.h"
#include "report/sections.h"

namespace ltt::report {
namespace {

// The 95% CI of a Spearman r on n pairs by Fisher's z with the rank-correlation variance
// 1.06 / (n - 3) (Fieller, Hartley and Pearson, as SpearmanPower uses); NaNs for n < 4.
std::pair<double, double> FisherCi(double r, std::size_t n) {
  if (n < 4 || !(std::fabs(r) <= 1.0)) return {kNaN, kNaN};
  if (std::fabs(r) == 1.0) return {r, r};
  const double z = std::atanh(r),
               half = NormalQuantile(0.975) * std::sqrt(1.06 / (static_cast<double>(n) - 3.0));
  return {std::tanh(z - half), std::tanh(z + half)};
}

}  // namespace

void TeacherSelectionSection(const StoreData& d, ReportWriter& w) {
  std::map<std::string, std::vector<double>> v;
  const auto student = Metric(d, "every-4");
  if (const auto* acting = d.Arm("acting/q-teacher")) {
    for (const TrialRecord& r : *acting) {
      const auto it = student.find(r.trial);
      if (it == student.end()) continue;
      const ActingSummary s = ActingOf(d, r);
      v["mean"].push_back(s.mean);
      v["variance"].push_back(s.sd * s.sd);
      v["cv"].push_back(s.cv);
      v["td"].push_back(s.td_error_pct);
      v["student"].push_back(it->second);
    }
  }
  const std::size_t n = v["student"].size();
  w.md << "## Figure \"RLearningCor\": what predicts a good teacher\n\n";
  w.ScaleNote(d);
  w.md << fmt::format(
      "{} independently trained Q-learning teachers ({} training episodes each), each evaluated "
      "alone on {} games and each advising one student (Every-4-Steps, {} training episodes). "
      "Spearman correlations, one-tailed in the paper's direction. A claim of a significant "
      "correlation is held when ours has the paper's sign and p < 0.05. A claim of no "
      "correlation or of no significance is held by equivalence: ours is not significant "
      "either (p >= 0.05) and the paper's r lies inside our 95% CI (Fisher z, variance "
      "1.06 / (n - 3)); a rule asking for power {} to find the paper's r could not pass, since "
      "with the paper's 30 teachers a test has power {} to find |r| = 0.3. Figure: "
      "`figures/correlation.png`.\n\n",
      n, d.ActingInt("q-teacher", "episodes"), d.ActingInt("q-teacher", "eval_games"), d.episodes(),
      kPowerNeeded, F(SpearmanPower(0.3, 30, 0.05, true), 2));
  w.md << "| pair | r (ours) | p (one-tailed; two-tailed for no correlation) | r (paper) | paper "
          "says |\n|---|---|---|---|---|\n";
  const std::vector<std::string> names = {"mean", "variance", "cv", "td", "student"};
  auto& csv = w.Csv("correlation.csv", "name,mean,variance,cv,td,student");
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
  w.AddCaption("figures/correlation.png",
               fmt::format("Figure \"RLearningCor\": Spearman correlations between the {} "
                           "teachers' mean score, score variance, CV, TD-error % and their "
                           "students' average score (one student trial per teacher).",
                           n));
  std::vector<Claim> pending;
  for (const auto& c : paper::kCorrelations) {
    std::optional<RankCorrelation> rc;
    if (n >= 3) {
      try {
        rc = Spearman(v[std::string(c.x)], v[std::string(c.y)]);
      } catch (const Error&) {
      }
    }
    const bool null_claim = c.x == "td" && c.y == "student";
    // the one-tailed direction is the paper's; the no-correlation claim is two-tailed
    const double p = !rc          ? kNaN
                     : null_claim ? rc->p.two_sided
                     : c.r < 0    ? rc->p.less
                                  : rc->p.greater;
    w.md << "| " << c.label << " | " << (rc ? F(rc->r, 2) : "n/a") << " | " << F(p, 3) << " | "
         << c.paper_text << " | " << c.claim << " |\n";
    Verdict verdict = Verdict::kNotTested;
    std::string evidence = "too few teachers";
    // "not significant" claims (no correlation; positive but insignificant) are judged by
    // equivalence: a power rule would ask for power to find an r the paper calls insignificant,
    // which the paper's 30 teachers cannot give (power 0.47 for |r| = 0.3)
    const bool equivalence = null_claim || c.x == "mean";
    const char* claim_rule = equivalence ? rule::kEquivalent : rule::kCorrelation;
    if (rc) {
      const auto [low, high] = FisherCi(rc->r, n);
      if (equivalence) {
        const bool inside = std::isfinite(low) && low <= c.r && c.r <= high;
        const bool sign = null_claim || rc->r * c.r > 0;
        verdict = FromBool(sign && p >= 0.05 && inside);
        evidence = fmt::format(
            "r = {:.2f} [{}, {}] (95%, Fisher z), {} p = {:.3g}, n = {}; the paper's {} is {} "
            "our CI",
            rc->r, F(low, 2), F(high, 2), null_claim ? "two-tailed" : "one-tailed", p, n, c.r,
            inside ? "inside" : "outside");
      } else {
        verdict = FromBool(rc->r * c.r > 0 && p < 0.05);
        const double power = n >= 4 ? SpearmanPower(c.r, n, 0.05, true) : kNaN;
        evidence =
            fmt::format("r = {:.2f}, one-tailed p = {:.3g}, n = {}, power {} to find |r| = {}",
                        rc->r, p, n, F(power, 2), std::fabs(c.r));
      }
    }
    pending.push_back(
        {std::string(c.label) + ": " + std::string(c.claim), verdict, evidence, claim_rule});
  }
  w.md << "\nThe paper prints the last one as \"not to its teaching performance (r<-0.05)\". A "
          "correlation below -0.05 would contradict \"not\", so we read it as a typo for a "
          "correlation near zero (about -0.05) and test \"no correlation\": a two-tailed p of "
          "0.05 or more, with -0.05 inside our CI.\n\nPaper claims:\n";
  for (Claim& c : pending) w.AddClaim("RLearningCor", std::move(c), d.paper_sizes());
  w.md << "\n";
}

}  // namespace ltt::report
