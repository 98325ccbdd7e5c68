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

// The table's cells by "student/teacher": each student's improvement with that teacher.
using QualityCells = std::map<std::string, MeanCi>;
// Teachers by mean improvement, largest first: (mean, teacher).
using Ranking = std::vector<std::pair<double, std::string>>;

// A cell the table has no data for reads as an empty interval (n = 0).
const MeanCi& CellAt(const QualityCells& cell, const std::string& key) {
  static const MeanCi kEmpty{};
  const auto it = cell.find(key);
  return it == cell.end() ? kEmpty : it->second;
}

void QualityIntro(const StoreData& d, ReportWriter& w) {
  w.md << "## Figure \"RLearning\": advice quality against the teacher's discount\n\n";
  w.ScaleNote(d);
  w.md << fmt::format(
      "Improvement of each student's average score with Every-4-Steps advice over the same "
      "student without advice: the mean of the {} paired differences (trials share seeds by "
      "index) with their 95% CI; * marks a CI that excludes 0. Students trained {} episodes, "
      "scored every {} episodes on {} games. The teachers are those of table \"teacherperf\". "
      "Figure: `figures/advice_quality.png`.\n\n",
      d.trials(), d.episodes(), d.eval_every(), d.eval_games());
}

// The table (and its figure's data): one row per student, one column per teacher.
QualityCells QualityTable(const StoreData& d, ReportWriter& w) {
  w.md << "| student gamma |";
  for (const auto& t : kTeachers) w.md << " " << t << " |";
  w.md << "\n|---|";
  for (std::size_t i = 0; i < kTeachers.size(); ++i) w.md << "---|";
  w.md << "\n";
  auto& csv = w.Csv("advice_quality.csv", "student,teacher,improvement,ci_low,ci_high,n");
  QualityCells cell;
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
                           d.trials()));
  return cell;
}

// Each teacher's mean improvement over the five students, of the teachers with all five.
Ranking MeanImprovements(const QualityCells& cell, ReportWriter& w) {
  Ranking average;
  for (const auto& t : kTeachers) {
    double sum = 0;
    int n = 0;
    for (const auto& s : kStudents)
      if (const MeanCi& c = CellAt(cell, s + "/" + t); c.n > 0) sum += c.mean, ++n;
    if (n == static_cast<int>(kStudents.size())) average.emplace_back(sum / n, t);
  }
  std::sort(average.rbegin(), average.rend());
  w.md << "\nMean improvement over the five students: ";
  for (std::size_t i = 0; i < average.size(); ++i)
    w.md << (i ? ", " : "") << average[i].second << " " << F(average[i].first, 0);
  w.md << ".\n\n";
  return average;
}

void RLearningClaim(const StoreData& d, ReportWriter& w, const std::string& text, Verdict v,
                    const std::string& ev, const char* rule) {
  w.AddClaim("RLearning", {text, v, ev, rule}, d.paper_sizes());
}

void ClaimRLearningHelpsAll(const StoreData& d, const QualityCells& cell, ReportWriter& w) {
  bool all = true, any = false;
  std::string ev;
  for (const auto& s : kStudents) {
    const MeanCi& c = CellAt(cell, s + "/r-learning");
    if (c.n == 0) continue;
    any = true;
    all = all && c.mean > 0;
    ev += (ev.empty() ? "" : ", ") + s + ": " + F(c.mean, 0);
  }
  RLearningClaim(d, w,
                 "\"R-Learning advising improved all student's score whatever their gamma value\" "
                 "(mean improvement > 0 for every student)",
                 any ? FromBool(all) : Verdict::kNotTested, ev.empty() ? "no data" : ev,
                 rule::kSign);
}

void ClaimNegativeTransfer(const StoreData& d, const QualityCells& cell, ReportWriter& w) {
  const MeanCi& neg = CellAt(cell, "0.2/q-gamma-0.2");
  RLearningClaim(d, w,
                 "\"a gamma=0.2 [teacher] for a gamma=0.2 student results to significant negative "
                 "transfer\" (95% CI below 0)",
                 neg.has_ci() ? FromBool(neg.high < 0) : Verdict::kNotTested, neg.Text(0),
                 rule::kCiBelowZero);
}

void ClaimSameGammaNotBest(const StoreData& d, const QualityCells& cell, ReportWriter& w) {
  Ranking column;
  for (const auto& t : kTeachers)
    if (const MeanCi& c = CellAt(cell, "0.999/" + t); c.n > 0) column.emplace_back(c.mean, t);
  std::sort(column.rbegin(), column.rend());
  RLearningClaim(d, w,
                 "\"a gamma=0.999 teacher is not the most helpful for a gamma=0.999 student\"",
                 column.size() == kTeachers.size() ? FromBool(column[0].second != "q-gamma-0.999")
                                                   : Verdict::kNotTested,
                 column.empty() ? "no data" : "most helpful: " + column[0].second, rule::kOrder);
}

void ClaimEpisodicTeachersBest(const StoreData& d, const QualityCells& cell, const Ranking& average,
                               bool complete, ReportWriter& w) {
  // "the most helpful to all students", read as a ranking in every student's row
  int top = 0, rows = 0;
  std::string ev;
  for (const auto& s : kStudents) {
    Ranking row;
    for (const auto& t : kTeachers)
      if (const MeanCi& c = CellAt(cell, s + "/" + t); c.n > 0) row.emplace_back(c.mean, t);
    if (row.size() != kTeachers.size()) continue;
    std::sort(row.rbegin(), row.rend());
    ++rows;
    top += IsTopTwo(row) ? 1 : 0;
    ev += fmt::format("{}student {}: {}, {}", ev.empty() ? "" : "; ", s, row[0].second,
                      row[1].second);
  }
  RLearningClaim(
      d, w,
      "\"The teacher with the episodic gamma value, gamma = 0.999 and the no discounting "
      "R-Learning one were the most helpful to all students\", tested per student: the two "
      "have the two highest mean improvements for every student",
      rows == static_cast<int>(kStudents.size()) ? FromBool(top == rows) : Verdict::kNotTested,
      fmt::format("top two in {} of {} students: {}", top, rows, ev.empty() ? "n/a" : ev),
      rule::kOrder);
  RLearningClaim(
      d, w,
      "the same, tested on average: gamma 0.999 and R-learning have the two highest mean "
      "improvements over the five students",
      complete ? FromBool(IsTopTwo(average)) : Verdict::kNotTested,
      complete ? "top two: " + average[0].second + ", " + average[1].second : "n/a", rule::kOrder);
}

// Every other teacher's five-student mean improvement against the best actor's, paired by
// trial index, Bonferroni-corrected over the other teachers.
struct AgainstBestActor {
  bool better_shown = false, worse_shown = true;
  std::string parts;
  int pairs = 0, comparisons = 0;
};

AgainstBestActor CompareWithBestActor(const StoreData& d, const std::string& best_actor) {
  AgainstBestActor out;
  const auto base = FiveStudentMean(d, best_actor);
  out.comparisons = static_cast<int>(kTeachers.size()) - 1;
  for (const auto& t : kTeachers) {
    if (t == best_actor) continue;
    const auto other = FiveStudentMean(d, t);
    std::vector<double> x, y;
    for (const auto& [i, value] : other)
      if (const auto it = base.find(i); it != base.end()) {
        x.push_back(value);
        y.push_back(it->second);
      }
    out.pairs = std::max(out.pairs, static_cast<int>(x.size()));
    double diff = kNaN, p = kNaN;
    if (x.size() >= 2) {
      diff = 0;
      for (std::size_t i = 0; i < x.size(); ++i)
        diff += (x[i] - y[i]) / static_cast<double>(x.size());
      try {
        p = std::min(1.0, PairedTTest(x, y).p.two_sided * out.comparisons);
      } catch (const Error&) {  // differences that do not vary: no test, not significant
        p = 1.0;
      }
    }
    out.better_shown = out.better_shown || (diff > 0 && p < 0.05);
    out.worse_shown = out.worse_shown && diff < 0 && p < 0.05;
    out.parts += fmt::format("{}{} {:+.1f}, p = {:.3g}", out.parts.empty() ? "" : "; ", t, diff, p);
  }
  return out;
}

void ClaimBestPerformerNotBestTeacher(const StoreData& d, const Ranking& average,
                                      const std::map<std::string, ActingStats>& acting,
                                      bool have_acting, ReportWriter& w) {
  // "the best performer is not the best teacher": held only when the data show both halves,
  // that the best actor is the best actor and that another teacher teaches better than it
  Ranking actors;
  for (const auto& [name, a] : acting) actors.emplace_back(a.mean, name);
  std::sort(actors.rbegin(), actors.rend());
  Verdict v = Verdict::kNotTested;
  std::string ev = "n/a";
  if (have_acting && actors.size() >= 2) {
    const std::string best_actor = actors[0].second, second_actor = actors[1].second;
    const double actor_p = WelchLessP(acting.at(second_actor), acting.at(best_actor));
    const bool actor_shown = std::isfinite(actor_p) && actor_p < 0.05;
    const AgainstBestActor c = CompareWithBestActor(d, best_actor);
    v = !actor_shown     ? Verdict::kNotShown
        : c.better_shown ? Verdict::kHeld
        : c.worse_shown  ? Verdict::kNotHeld
                         : Verdict::kNotShown;
    ev = fmt::format(
        "best actor: {} ({:+.1f} over {}, one-sided Welch p = {:.3g}); best teacher by the "
        "mean: {}; each other teacher's five-student mean improvement minus {}'s, paired t "
        "over {} trial indices, Bonferroni over {}: {}",
        best_actor, actors[0].first - actors[1].first, second_actor, actor_p, average[0].second,
        best_actor, c.pairs, c.comparisons, c.parts);
  }
  RLearningClaim(d, w,
                 "\"the best performer is not the best teacher\" (best acting mean vs mean "
                 "improvement over the five students)",
                 v, ev, rule::kBestTeacher);
}

void ClaimLowCvBetter(const StoreData& d, const Ranking& average,
                      const std::map<std::string, ActingStats>& acting, bool have_acting,
                      ReportWriter& w) {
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
  RLearningClaim(
      d, w,
      "\"the lower the coefficient of variation (CV) for the acting performance is, the "
      "better the teacher\" (a pattern, no test in the paper: Spearman r < 0 over the six "
      "teachers' CV and mean improvement)",
      rc ? FromBool(rc->r < 0) : Verdict::kNotTested,
      rc ? fmt::format("r = {:.2f}, one-tailed p = {:.3g}, n = {}", rc->r, rc->p.less, rc->n)
         : "n/a",
      rule::kPattern);
}

}  // namespace

void AdviceQualitySection(const StoreData& d, ReportWriter& w) {
  QualityIntro(d, w);
  const QualityCells cell = QualityTable(d, w);
  const Ranking average = MeanImprovements(cell, w);
  const bool complete = average.size() == kTeachers.size();
  w.md << "Paper claims:\n";
  ClaimRLearningHelpsAll(d, cell, w);
  ClaimNegativeTransfer(d, cell, w);
  ClaimSameGammaNotBest(d, cell, w);
  ClaimEpisodicTeachersBest(d, cell, average, complete, w);
  // claims that join the figure with the teachers' acting statistics (this store's own
  // acting records: the same teachers as table "teacherperf")
  const auto acting = TeacherActing(d);
  const bool have_acting = complete && acting.size() == kTeachers.size();
  ClaimBestPerformerNotBestTeacher(d, average, acting, have_acting, w);
  ClaimLowCvBetter(d, average, acting, have_acting, w);
  w.md << "\n";
}

}  // namespace ltt::report
