// Figure "RLearning": the quality of each teacher's advice for students of each discount, and
// the paper's claims that join it with table "teacherperf" (the same six teachers).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "ltt/core/error.h"
#include "ltt/stats/rank_correlation.h"
#include "ltt/stats/t_test.h"
#include "report/paper_numbers.h"
#include "report/sections.h"

namespace ltt::report {
namespace {

const std::vector<std::string> kStudents = {"0.05", "0.2", "0.6", "0.9", "0.999"};
const std::vector<std::string> kTeachers = {"q-gamma-0.05", "q-gamma-0.2",   "q-gamma-0.6",
                                            "q-gamma-0.9",  "q-gamma-0.999", "r-learning"};

// Per trial index, a teacher's students' average scores averaged over the five students (the
// indices where all five have a trial): the difference of two teachers' values is the
// difference of their mean improvements over the five students, paired by trial index.
std::map<int, double> FiveStudentMean(const StoreData& d, const std::string& teacher) {
  std::map<int, double> sum;
  std::map<int, int> count;
  for (const auto& s : kStudents)
    for (const auto& [i, x] : Metric(d, "student-" + s + "/" + teacher)) {
      sum[i] += x;
      ++count[i];
    }
  std::map<int, double> out;
  for (const auto& [i, x] : sum)
    if (count[i] == static_cast<int>(kStudents.size()))
      out[i] = x / static_cast<double>(kStudents.size());
  return out;
}

bool IsTopTwo(const std::vector<std::pair<double, std::string>>& sorted_desc) {
  if (sorted_desc.size() < 2) return false;
  const auto& a = sorted_desc[0].second;
  const auto& b = sorted_desc[1].second;
  return (a == "q-gamma-0.999" || a == "r-learning") && (b == "q-gamma-0.999" || b == "r-learning");
}

}  // namespace

void AdviceQualitySection(const StoreData& d, ReportWriter& w) {
  const int trials = d.trials();
  w.md << "## Figure \"RLearning\": advice quality against the teacher's discount\n\n";
  w.ScaleNote(d);
  w.md << fmt::format(
      "Improvement of each student's average score with Every-4-Steps advice over the same "
      "student without advice: the mean of the {} paired differences (trials share seeds by "
      "index) with their 95% CI; * marks a CI that excludes 0. Students trained {} episodes, "
      "scored every {} episodes on {} games. The teachers are those of table \"teacherperf\". "
      "Figure: `figures/advice_quality.png`.\n\n| student gamma |",
      trials, d.episodes(), d.eval_every(), d.eval_games());
  for (const auto& t : kTeachers) w.md << " " << t << " |";
  w.md << "\n|---|";
  for (std::size_t i = 0; i < kTeachers.size(); ++i) w.md << "---|";
  w.md << "\n";
  auto& csv = w.Csv("advice_quality.csv", "student,teacher,improvement,ci_low,ci_high,n");
  std::map<std::string, MeanCi> cell;
  for (const auto& s : kStudents) {
    w.md << "| " << s << " |";
    const auto base = Metric(d, "student-" + s + "/none");
    for (const auto& t : kTeachers) {
      const MeanCi c = Ci(Differences(Metric(d, "student-" + s + "/" + t), base));
      cell[s + "/" + t] = c;
      w.md << " " << c.Text(0) << (c.Excludes(0.0) ? "*" : "") << " |";
      if (c.n > 0)
        csv << s << "," << t << "," << c.mean << "," << (c.has_ci() ? c.low : c.mean) << ","
            << (c.has_ci() ? c.high : c.mean) << "," << c.n << "\n";
    }
    w.md << "\n";
  }
  w.AddCaption("figures/advice_quality.png",
               fmt::format("Figure \"RLearning\": each teacher's improvement of each student's "
                           "average score over the same student without advice (score points), "
                           "mean of {} paired trials; whiskers: 95% CI of the paired differences.",
                           trials));
  // each teacher's mean improvement over the five students
  std::vector<std::pair<double, std::string>> average;
  for (const auto& t : kTeachers) {
    double sum = 0;
    int n = 0;
    for (const auto& s : kStudents)
      if (const MeanCi& c = cell[s + "/" + t]; c.n > 0) sum += c.mean, ++n;
    if (n == static_cast<int>(kStudents.size())) average.emplace_back(sum / n, t);
  }
  std::sort(average.rbegin(), average.rend());
  const bool complete = average.size() == kTeachers.size();
  w.md << "\nMean improvement over the five students: ";
  for (std::size_t i = 0; i < average.size(); ++i)
    w.md << (i ? ", " : "") << average[i].second << " " << F(average[i].first, 0);
  w.md << ".\n\nPaper claims:\n";
  auto claim = [&](const std::string& text, Verdict v, const std::string& ev, const char* rule) {
    w.AddClaim("RLearning", {text, v, ev, rule}, d.paper_sizes());
  };
  {
    bool all = true, any = false;
    std::string ev;
    for (const auto& s : kStudents) {
      const MeanCi& c = cell[s + "/r-learning"];
      if (c.n == 0) continue;
      any = true;
      all = all && c.mean > 0;
      ev += (ev.empty() ? "" : ", ") + s + ": " + F(c.mean, 0);
    }
    claim(
        "\"R-Learning advising improved all student's score whatever their gamma value\" "
        "(mean improvement > 0 for every student)",
        any ? FromBool(all) : Verdict::kNotTested, ev.empty() ? "no data" : ev, rule::kSign);
  }
  {
    const MeanCi& neg = cell["0.2/q-gamma-0.2"];
    claim(
        "\"a gamma=0.2 [teacher] for a gamma=0.2 student results to significant negative "
        "transfer\" (95% CI below 0)",
        neg.has_ci() ? FromBool(neg.high < 0) : Verdict::kNotTested, neg.Text(0),
        rule::kCiBelowZero);
  }
  {
    std::vector<std::pair<double, std::string>> column;
    for (const auto& t : kTeachers)
      if (const MeanCi& c = cell["0.999/" + t]; c.n > 0) column.emplace_back(c.mean, t);
    std::sort(column.rbegin(), column.rend());
    claim("\"a gamma=0.999 teacher is not the most helpful for a gamma=0.999 student\"",
          column.size() == kTeachers.size() ? FromBool(column[0].second != "q-gamma-0.999")
                                            : Verdict::kNotTested,
          column.empty() ? "no data" : "most helpful: " + column[0].second, rule::kOrder);
  }
  {
    // "the most helpful to all students", read as a ranking in every student's row
    int top = 0, rows = 0;
    std::string ev;
    for (const auto& s : kStudents) {
      std::vector<std::pair<double, std::string>> row;
      for (const auto& t : kTeachers)
        if (const MeanCi& c = cell[s + "/" + t]; c.n > 0) row.emplace_back(c.mean, t);
      if (row.size() != kTeachers.size()) continue;
      std::sort(row.rbegin(), row.rend());
      ++rows;
      top += IsTopTwo(row) ? 1 : 0;
      ev += fmt::format("{}student {}: {}, {}", ev.empty() ? "" : "; ", s, row[0].second,
                        row[1].second);
    }
    claim(
        "\"The teacher with the episodic gamma value, gamma = 0.999 and the no discounting "
        "R-Learning one were the most helpful to all students\", tested per student: the two "
        "have the two highest mean improvements for every student",
        rows == static_cast<int>(kStudents.size()) ? FromBool(top == rows) : Verdict::kNotTested,
        fmt::format("top two in {} of {} students: {}", top, rows, ev.empty() ? "n/a" : ev),
        rule::kOrder);
    claim(
        "the same, tested on average: gamma 0.999 and R-learning have the two highest mean "
        "improvements over the five students",
        complete ? FromBool(IsTopTwo(average)) : Verdict::kNotTested,
        complete ? "top two: " + average[0].second + ", " + average[1].second : "n/a",
        rule::kOrder);
  }
  // claims that join the figure with the teachers' acting statistics (this store's own
  // acting records: the same teachers as table "teacherperf")
  const auto acting = TeacherActing(d);
  const bool have_acting = complete && acting.size() == kTeachers.size();
  {
    // "the best performer is not the best teacher": held only when the data show both halves,
    // that the best actor is the best actor and that another teacher teaches better than it
    std::vector<std::pair<double, std::string>> actors;
    for (const auto& [name, a] : acting) actors.emplace_back(a.mean, name);
    std::sort(actors.rbegin(), actors.rend());
    Verdict v = Verdict::kNotTested;
    std::string ev = "n/a";
    if (have_acting && actors.size() >= 2) {
      const std::string best_actor = actors[0].second, second_actor = actors[1].second;
      const double actor_p = WelchLessP(acting.at(second_actor), acting.at(best_actor));
      const bool actor_shown = std::isfinite(actor_p) && actor_p < 0.05;
      const auto base = FiveStudentMean(d, best_actor);
      const int comparisons = static_cast<int>(kTeachers.size()) - 1;
      bool better_shown = false, worse_shown = true;
      std::string parts;
      int pairs = 0;
      for (const auto& t : kTeachers) {
        if (t == best_actor) continue;
        const auto other = FiveStudentMean(d, t);
        std::vector<double> x, y;
        for (const auto& [i, value] : other)
          if (const auto it = base.find(i); it != base.end()) {
            x.push_back(value);
            y.push_back(it->second);
          }
        pairs = std::max(pairs, static_cast<int>(x.size()));
        double diff = kNaN, p = kNaN;
        if (x.size() >= 2) {
          diff = 0;
          for (std::size_t i = 0; i < x.size(); ++i)
            diff += (x[i] - y[i]) / static_cast<double>(x.size());
          try {
            p = std::min(1.0, PairedTTest(x, y).p.two_sided * comparisons);
          } catch (const Error&) {  // differences that do not vary: no test, not significant
            p = 1.0;
          }
        }
        better_shown = better_shown || (diff > 0 && p < 0.05);
        worse_shown = worse_shown && diff < 0 && p < 0.05;
        parts += fmt::format("{}{} {:+.1f}, p = {:.3g}", parts.empty() ? "" : "; ", t, diff, p);
      }
      v = !actor_shown   ? Verdict::kNotShown
          : better_shown ? Verdict::kHeld
          : worse_shown  ? Verdict::kNotHeld
                         : Verdict::kNotShown;
      ev = fmt::format(
          "best actor: {} ({:+.1f} over {}, one-sided Welch p = {:.3g}); best teacher by the "
          "mean: {}; each other teacher's five-student mean improvement minus {}'s, paired t "
          "over {} trial indices, Bonferroni over {}: {}",
          best_actor, actors[0].first - actors[1].first, second_actor, actor_p, average[0].second,
          best_actor, pairs, comparisons, parts);
    }
    claim(
        "\"the best performer is not the best teacher\" (best acting mean vs mean improvement "
        "over the five students)",
        v, ev, rule::kBestTeacher);
  }
  {
    std::vector<double> cv, gain;
    if (have_acting)
      for (const auto& [mean, t] : average) {
        cv.push_back(acting.at(t).cv);
        gain.push_back(mean);
      }
    std::optional<RankCorrelation> rc;
    try {
      if (cv.size() >= 3) rc = Spearman(cv, gain);
    } catch (const Error&) {
    }
    claim(
        "\"the lower the coefficient of variation (CV) for the acting performance is, the "
        "better the teacher\" (a pattern, no test in the paper: Spearman r < 0 over the six "
        "teachers' CV and mean improvement)",
        rc ? FromBool(rc->r < 0) : Verdict::kNotTested,
        rc ? fmt::format("r = {:.2f}, one-tailed p = {:.3g}, n = {}", rc->r, rc->p.less, rc->n)
           : "n/a",
        rule::kPattern);
  }
  w.md << "\n";
}

}  // namespace ltt::report
