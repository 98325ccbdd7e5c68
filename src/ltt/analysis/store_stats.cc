#include "ltt/analysis/store_stats.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>
#include <tuple>

#include "ltt/core/error.h"
#include "ltt/core/fnv1a.h"
#include "ltt/core/rng.h"
#include "ltt/core/summary.h"
#include "ltt/stats/aggregate.h"
#include "ltt/stats/bootstrap.h"
#include "ltt/stats/descriptives.h"
#include "ltt/stats/learning_curve.h"
#include "ltt/stats/probability_of_improvement.h"
#include "ltt/stats/t_test.h"
#include "ltt/store/result_store.h"
#include "ltt/store/summaries.h"

namespace ltt {
namespace {

constexpr std::uint64_t kIqmStream = 1;
constexpr std::uint64_t kPoiStream = 2;

enum class Kind { kTrial, kActing, kTeacher, kSelection, kOther };

// "arm/trial", how messages name a record.
std::string RecordName(const TrialRecord& r) { return r.arm + "/" + std::to_string(r.trial); }

// What the typed summaries' errors say a record is.
std::string Where(const TrialRecord& r) { return "record " + RecordName(r); }

// A stored number that may be null (a NaN the store could not keep as a number): nothing then.
std::optional<double> FiniteOrNull(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// FNV-1a: bootstrap seeds are derived from arm names rather than positions, so adding an arm
// to a store leaves every other arm's intervals unchanged.
std::uint64_t NameHash(std::string_view text) { return Fnv1a64(text); }

std::string ArmSuffix(const std::string& arm) {
  const auto slash = arm.find('/');
  return slash == std::string::npos ? arm : arm.substr(slash + 1);
}

Kind KindOf(const TrialRecord& r) {
  const std::string kind = SummaryKind(r.summary, Where(r));
  if (kind == TrialSummary::kKind) return Kind::kTrial;
  if (kind == ActingSummary::kKind) return Kind::kActing;
  if (kind == TeacherSummary::kKind) return Kind::kTeacher;
  if (kind == SelectionSummary::kKind) return Kind::kSelection;
  if (!kind.empty() || !r.failed) return Kind::kOther;
  // a trial that failed before it could write its summary still belongs to its arm
  if (r.arm.starts_with("acting/")) return Kind::kActing;
  if (r.arm.starts_with("teacher/")) return Kind::kTeacher;
  if (r.arm.starts_with("select/")) return Kind::kSelection;
  return Kind::kTrial;
}

double Mean(const std::vector<double>& values) { return Summarize(values).mean; }

std::optional<double> MeanOrNull(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return Mean(values);
}

void CheckOptions(const StatsOptions& o) {
  ParseStatsMetric(o.metric);
  if (o.resamples < 1) {
    throw Error("--resamples is " + std::to_string(o.resamples) + ", expected at least 1");
  }
  // every interval keeps all its replicates (8 bytes each): bounded, so a typo cannot ask for
  // gigabytes
  if (o.resamples > kMaxResamples) {
    throw Error("--resamples is " + std::to_string(o.resamples) + ", expected at most " +
                std::to_string(kMaxResamples));
  }
  if (!(o.level > 0.0 && o.level < 1.0)) {
    throw Error("confidence level is " + fmt::format("{:g}", o.level) +
                ", expected a value in (0, 1)");
  }
  if (!(o.alpha > 0.0 && o.alpha < 1.0)) {
    throw Error("alpha is " + fmt::format("{:g}", o.alpha) + ", expected a value in (0, 1)");
  }
}

// The curve's area as the reference harness computed it, or nothing for a trial without one.
std::optional<double> CurveArea(const TrialRecord& r) {
  if (r.curve.empty()) return std::nullopt;
  std::vector<double> scores;
  for (std::size_t i = 0; i < r.curve.size(); ++i) {
    if (!std::isfinite(r.curve[i].mean_score)) {
      throw Error("record " + RecordName(r) + ": curve point " + std::to_string(i) +
                  " has mean_score " + fmt::format("{:g}", r.curve[i].mean_score) +
                  ", expected a finite number");
    }
    scores.push_back(r.curve[i].mean_score);
  }
  return CurveAreaSum(scores);
}

// A stored score the statistics need: null (a NaN the trial wrote) cannot be compared.
double FiniteScore(const TrialRecord& r, StatsMetric metric, double value) {
  if (!std::isfinite(value))
    throw Error("record " + RecordName(r) + ": summary field '" + StatsMetricName(metric) +
                "' is null, expected a finite number");
  return value;
}

double MetricValue(const TrialRecord& r, const TrialSummary& s, StatsMetric metric) {
  switch (metric) {
    case StatsMetric::kAverageScore:
      return FiniteScore(r, metric, s.average_score);
    case StatsMetric::kMeanTrainingScore:
      return FiniteScore(r, metric, s.mean_training_score);
    case StatsMetric::kAuc:
      if (const auto area = CurveArea(r)) return *area;
      throw Error("record " + RecordName(r) +
                  " has no learning curve, expected curve points for metric auc");
  }
  throw Error("MetricValue: unknown metric");  // unreachable: the switch covers the enum
}

// A student trial and its summary, read once.
struct TrialEntry {
  const TrialRecord* record;
  TrialSummary summary;
};

// The records of one arm, sorted by trial index.
struct ArmRecords {
  std::vector<TrialEntry> ok;
  int failed = 0;
};

// An arm's panel, student and teacher must agree across its trials; a runner that wrote
// two panels for one arm would otherwise be reported under whichever came first. `label`
// names the field in the message.
std::string AgreedField(const std::string& arm, const ArmRecords& records,
                        const std::vector<TrialEntry>& failed, std::string TrialSummary::*field,
                        const char* label, const std::string& fallback) {
  std::optional<std::string> agreed;
  const TrialRecord* first = nullptr;
  auto visit = [&](const TrialEntry& e) {
    const std::string& value = e.summary.*field;
    if (!agreed) {
      agreed = value;
      first = e.record;
    } else if (value != *agreed) {
      throw Error("record " + RecordName(*e.record) + ": summary field '" + label + "' is '" +
                  value + "' but record " + RecordName(*first) + " has '" + *agreed +
                  "', expected one value for arm " + arm);
    }
  };
  for (const TrialEntry& e : records.ok) visit(e);
  for (const TrialEntry& e : failed) visit(e);
  return agreed ? *agreed : fallback;
}

ArmStats DescribeArm(const std::string& arm, const ArmRecords& records,
                     const std::vector<TrialEntry>& failed, StatsMetric metric,
                     const StatsOptions& o) {
  ArmStats a;
  a.arm = arm;
  a.panel = AgreedField(arm, records, failed, &TrialSummary::panel, "panel", "default");
  a.student = AgreedField(arm, records, failed, &TrialSummary::student, "student", "");
  a.teacher = AgreedField(arm, records, failed, &TrialSummary::teacher, "teacher", "");
  a.n = static_cast<int>(records.ok.size());
  a.failed = records.failed;
  std::vector<double> values, areas, advice, finish;
  bool every_curve = true;
  for (const auto& [r, summary] : records.ok) {
    const double v = MetricValue(*r, summary, metric);
    a.values.emplace_back(r->trial, v);
    values.push_back(v);
    if (const auto area = CurveArea(*r)) {
      areas.push_back(*area);
    } else {
      every_curve = false;
    }
    advice.push_back(summary.advice_used);
    if (const std::optional<int> episode = summary.budget_finish_episode) {
      finish.push_back(*episode);
      ++a.budget_finished;
    } else {
      ++a.budget_unfinished;
    }
  }
  if (!values.empty()) {
    a.mean = Mean(values);
    if (values.size() >= 2) {
      const Descriptives d = Describe(values, o.level);
      a.sd = d.summary.sd;
      a.cv = d.cv;
      a.ci_low = d.ci.low;
      a.ci_high = d.ci.high;
    }
    const BootstrapInterval iqm =
        StratifiedBootstrapCi(ScoreMatrix::SingleTask(values), AggregateIqm,
                              DeriveSeed(o.seed, NameHash(arm), kIqmStream),
                              {.resamples = o.resamples, .level = o.level});
    a.iqm = iqm.estimate;
    a.iqm_ci_low = iqm.ci.low;
    a.iqm_ci_high = iqm.ci.high;
  }
  if (every_curve) a.auc_mean = MeanOrNull(areas);
  a.advice_used_mean = MeanOrNull(advice);
  a.budget_finish_episode_mean = MeanOrNull(finish);
  return a;
}

// The metric of both arms on the trial indices present in both, in index order.
void PairByTrial(const ArmStats& a, const ArmStats& b, std::vector<double>& xa,
                 std::vector<double>& xb) {
  auto i = a.values.begin();
  auto j = b.values.begin();
  while (i != a.values.end() && j != b.values.end()) {
    if (i->first < j->first) {
      ++i;
    } else if (j->first < i->first) {
      ++j;
    } else {
      xa.push_back((i++)->second);
      xb.push_back((j++)->second);
    }
  }
}

std::vector<double> Metric(const ArmStats& a) {
  std::vector<double> v;
  for (const auto& [trial, value] : a.values) v.push_back(value);
  return v;
}

void PairedTest(ArmComparison& c, const std::vector<double>& xa, const std::vector<double>& xb,
                std::size_t family, const StatsOptions& o) {
  std::vector<double> differences;
  for (std::size_t i = 0; i < xa.size(); ++i) differences.push_back(xa[i] - xb[i]);
  c.n_pairs = static_cast<int>(differences.size());
  if (differences.empty()) {
    c.notes.push_back("paired t-test: no trial index is present in both arms");
    return;
  }
  const Summary d = Summarize(differences);
  c.mean_difference = d.mean;
  if (differences.size() < 2) {
    c.notes.push_back("paired t-test: 1 paired trial, expected at least 2");
    return;
  }
  if (d.sd == 0.0) {
    // e.g. a teacher that never advised: the same seeds give the same scores
    c.notes.push_back("paired t-test: every paired difference is " + fmt::format("{:g}", d.mean) +
                      " (zero variance)");
    return;
  }
  const TTest t = PairedTTest(xa, xb);
  c.paired_t = t.t;
  c.paired_df = t.df;
  c.paired_p = t.p.two_sided;
  // the family is every pair of the panel, tested or not, so a pair that could not be
  // tested does not make the others look more significant
  c.p_adjusted = std::min(1.0, t.p.two_sided * static_cast<double>(family));
  c.significant = *c.p_adjusted < o.alpha;
}

void WelchTest(ArmComparison& c, const std::vector<double>& xa, const std::vector<double>& xb) {
  if (xa.size() < 2 || xb.size() < 2) {
    c.notes.push_back("Welch t-test: " + std::to_string(xa.size()) + " and " +
                      std::to_string(xb.size()) + " trials, expected at least 2 in each arm");
    return;
  }
  if (Summarize(xa).sd == 0.0 && Summarize(xb).sd == 0.0) {
    c.notes.push_back("Welch t-test: both arms have zero variance");
    return;
  }
  const TTest t = WelchTTest(xa, xb);
  c.welch_difference = t.estimate;
  c.welch_t = t.t;
  c.welch_df = t.df;
  c.welch_p = t.p.two_sided;
  c.welch_p_greater = t.p.greater;
  c.welch_p_less = t.p.less;
}

ArmComparison Compare(const ArmStats& a, const ArmStats& b, std::size_t family,
                      const StatsOptions& o) {
  ArmComparison c;
  c.first = a.arm;
  c.second = b.arm;
  std::vector<double> pa, pb;
  PairByTrial(a, b, pa, pb);
  PairedTest(c, pa, pb, family, o);
  const std::vector<double> xa = Metric(a), xb = Metric(b);
  WelchTest(c, xa, xb);
  if (xa.empty() || xb.empty()) {
    c.notes.push_back("probability of improvement: an arm has no trials");
    return c;
  }
  const BootstrapInterval poi =
      ProbabilityOfImprovementCi(ScoreMatrix::SingleTask(xa), ScoreMatrix::SingleTask(xb),
                                 DeriveSeed(o.seed, NameHash(a.arm + '\n' + b.arm), kPoiStream),
                                 {.resamples = o.resamples, .level = o.level});
  c.poi = poi.estimate;
  c.poi_ci_low = poi.ci.low;
  c.poi_ci_high = poi.ci.high;
  return c;
}

std::vector<PanelStats> ComparePanels(const std::vector<ArmStats>& arms, const StatsOptions& o) {
  std::map<std::string, std::vector<const ArmStats*>> by_panel;
  for (const ArmStats& a : arms) by_panel[a.panel].push_back(&a);
  std::vector<PanelStats> panels;
  for (const auto& [name, members] : by_panel) {
    PanelStats p;
    p.panel = name;
    const std::size_t k = members.size();
    const std::size_t family = k * (k - 1) / 2;
    for (std::size_t i = 0; i < k; ++i) {
      p.arms.push_back(members[i]->arm);
      for (std::size_t j = i + 1; j < k; ++j) {
        p.comparisons.push_back(Compare(*members[i], *members[j], family, o));
      }
    }
    panels.push_back(std::move(p));
  }
  return panels;
}

std::vector<Improvement> Improvements(const std::vector<ArmStats>& arms, const StatsOptions& o) {
  const auto base = std::find_if(arms.begin(), arms.end(),
                                 [&](const ArmStats& a) { return a.arm == o.baseline; });
  if (base == arms.end()) {
    std::string names;
    for (const ArmStats& a : arms) names += (names.empty() ? "" : ", ") + a.arm;
    throw Error("--baseline '" + o.baseline + "' is not a student-trial arm of the store, " +
                "expected one of: " + (names.empty() ? "(none)" : names));
  }
  std::vector<Improvement> out;
  for (const ArmStats& a : arms) {
    if (a.panel != base->panel || a.arm == base->arm) continue;
    Improvement imp;
    imp.panel = a.panel;
    imp.baseline = base->arm;
    imp.arm = a.arm;
    std::vector<double> xa, xb, differences;
    PairByTrial(a, *base, xa, xb);
    for (std::size_t i = 0; i < xa.size(); ++i) differences.push_back(xa[i] - xb[i]);
    imp.n_pairs = static_cast<int>(differences.size());
    imp.mean_difference = MeanOrNull(differences);
    if (differences.size() >= 2) {
      const Descriptives d = Describe(differences, o.level);
      imp.sd = d.summary.sd;
      imp.ci_low = d.ci.low;
      imp.ci_high = d.ci.high;
    }
    out.push_back(std::move(imp));
  }
  return out;
}

// An acting group's records, each with its summary, read once.
struct ActingRecords {
  std::vector<std::pair<const TrialRecord*, ActingSummary>> ok;
  int failed = 0;
};

ActingGroup DescribeActing(const std::string& group, const ActingRecords& records) {
  ActingGroup g;
  g.group = group;
  g.failed = records.failed;
  std::vector<double> mean, sd, cv, td;
  auto keep = [](std::vector<double>& all, const std::optional<double>& v) {
    if (v) all.push_back(*v);
  };
  for (const auto& [r, summary] : records.ok) {
    ActingInstance i;
    i.arm = r->arm;
    i.index = summary.index;
    i.mean = FiniteOrNull(summary.mean);
    i.sd = FiniteOrNull(summary.sd);
    i.cv = FiniteOrNull(summary.cv);
    i.td_error_pct = FiniteOrNull(summary.td_error_pct);
    keep(mean, i.mean);
    keep(sd, i.sd);
    keep(cv, i.cv);
    keep(td, i.td_error_pct);
    g.instances.push_back(i);
  }
  std::sort(g.instances.begin(), g.instances.end(),
            [](const ActingInstance& a, const ActingInstance& b) {
              return std::tie(a.index, a.arm) < std::tie(b.index, b.arm);
            });
  g.mean = MeanOrNull(mean);
  g.sd = MeanOrNull(sd);
  g.cv = MeanOrNull(cv);
  g.td_error_pct = MeanOrNull(td);
  return g;
}

TeacherStats DescribeTeacher(const TrialRecord& r) {
  TeacherStats t;
  t.arm = r.arm;
  t.failed = r.failed;
  // a teacher job that threw stored its kind only, so its name is its arm's
  if (r.failed && HoldsOnlyKind(r.summary)) {
    t.name = ArmSuffix(r.arm);
    t.error = r.error;
    return t;
  }
  const TeacherSummary s = TeacherSummary::FromJson(r.summary, Where(r));
  t.name = s.name;
  if (r.failed) {
    t.error = r.error;
    return t;
  }
  t.teacher_kind = s.teacher_kind;
  t.mean_session_episodes = FiniteOrNull(s.mean_session_episodes);
  return t;
}

StoreStats Compute(const std::vector<TrialRecord>& records, const StatsOptions& o) {
  if (records.empty()) throw Error("store holds no records, expected at least one trial");
  const StatsMetric metric = ParseStatsMetric(o.metric);
  StoreStats s;
  s.store = o.store;
  s.metric = StatsMetricName(metric);
  s.baseline = o.baseline;
  s.seed = o.seed;
  s.resamples = o.resamples;
  s.level = o.level;
  s.alpha = o.alpha;
  s.records = static_cast<int>(records.size());

  std::vector<const TrialRecord*> sorted;
  for (const TrialRecord& r : records) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const TrialRecord* a, const TrialRecord* b) {
    return std::tie(a->arm, a->trial) < std::tie(b->arm, b->trial);
  });
  std::map<std::string, ArmRecords> trial_arms;
  std::map<std::string, ActingRecords> acting;
  // the failed trials that wrote their summary (a student that diverged), whose panel,
  // student and teacher must agree with their arm's
  std::map<std::string, std::vector<TrialEntry>> failed_trials;
  for (const TrialRecord* r : sorted) {
    switch (KindOf(*r)) {
      case Kind::kTrial: {
        ArmRecords& arm = trial_arms[r->arm];
        if (r->failed) {
          ++arm.failed;
          if (!HoldsOnlyKind(r->summary))
            failed_trials[r->arm].push_back({r, TrialSummary::FromJson(r->summary, Where(*r))});
        } else {
          arm.ok.push_back({r, TrialSummary::FromJson(r->summary, Where(*r))});
        }
        break;
      }
      case Kind::kActing: {
        if (r->failed && HoldsOnlyKind(r->summary)) {
          ++acting[ArmSuffix(r->arm)].failed;
          break;
        }
        ActingSummary summary = ActingSummary::FromJson(r->summary, Where(*r));
        ActingRecords& group = acting[summary.group];
        if (r->failed) {
          ++group.failed;
        } else {
          group.ok.emplace_back(r, std::move(summary));
        }
        break;
      }
      case Kind::kTeacher:
        s.teachers.push_back(DescribeTeacher(*r));
        break;
      case Kind::kSelection:  // which acting instance was picked: its record says it all
        break;
      case Kind::kOther:
        ++s.ignored_records;
        break;
    }
  }
  for (const auto& [arm, group] : trial_arms) {
    s.arms.push_back(DescribeArm(arm, group, failed_trials[arm], metric, o));
  }
  s.panels = ComparePanels(s.arms, o);
  if (!o.baseline.empty()) s.improvements = Improvements(s.arms, o);
  for (const auto& [name, group] : acting) s.acting.push_back(DescribeActing(name, group));
  return s;
}

}  // namespace

StatsMetric ParseStatsMetric(std::string_view name) {
  if (name == "average_score") return StatsMetric::kAverageScore;
  if (name == "mean_training_score") return StatsMetric::kMeanTrainingScore;
  if (name == "auc") return StatsMetric::kAuc;
  throw Error("unknown metric '" + std::string(name) +
              "', expected average_score, mean_training_score or auc");
}

std::string StatsMetricName(StatsMetric metric) {
  switch (metric) {
    case StatsMetric::kAverageScore:
      return "average_score";
    case StatsMetric::kMeanTrainingScore:
      return "mean_training_score";
    case StatsMetric::kAuc:
      return "auc";
  }
  return "?";
}

StoreStats ComputeStoreStats(const std::vector<TrialRecord>& records, const StatsOptions& options) {
  CheckOptions(options);
  try {
    return Compute(records, options);
  } catch (const Error& e) {
    // a data error is only actionable with the store it came from
    if (options.store.empty()) throw;
    throw Error(options.store + ": " + e.what());
  }
}

StoreStats StatsForStore(const std::string& path, StatsOptions options) {
  CheckOptions(options);  // a bad flag is reported before the store is touched
  options.store = path;
  const ResultStore store = ResultStore::OpenReadOnly(path);
  return ComputeStoreStats(store.Load(), options);
}

}  // namespace ltt
