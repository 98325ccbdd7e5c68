// The report on synthetic stores: claims are judged as the paper states them, stores made at
// other sizes count no claims, extra panels are reported, budget finishes say over how many
// trials, and the acting policy's own statistics are shown.
#include "report/report.h"

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/stats/descriptives.h"
#include "ltt/store/result_store.h"
#include "ltt/store/summaries.h"
#include "report/report_common.h"
#include "temp_dir.h"

namespace ltt {
namespace {

using testing::ReadBytes;
using testing::TempDir;

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// A student trial's summary as the runner stores it; what a test does not give is a plain
// value the report does not look at.
nlohmann::json TrialJson(double score, const std::string& panel = "default",
                         const std::string& teacher = "every-4", int advice = 0,
                         std::optional<int> budget_finish = std::nullopt) {
  TrialSummary s;
  s.panel = panel;
  s.student = "sarsa:depth";
  s.teacher = teacher;
  s.average_score = score;
  s.mean_training_score = score;
  s.advice_used = advice;
  s.budget_finish_episode = budget_finish;
  s.acting_instance = 0;
  return s.ToJson();
}

// An acting policy's summary; a gap left NaN is stored as null, as for a policy whose games
// gave no gaps.
ActingSummary Acting(double mean, double sd, double cv, double td_error_pct) {
  ActingSummary s;
  s.group = "shared";
  s.mean = mean;
  s.sd = sd;
  s.cv = cv;
  s.median = mean;
  s.td_error_pct = td_error_pct;
  s.mean_length = 900;
  s.games = 500;
  s.gamma = 0.999;
  s.algorithm = "q";
  s.gap_p50 = s.gap_p90 = s.gap_share_100 = s.gap_share_200 = kNoValue;
  return s;
}

// 2000 + offset + a per-trial level shared by every arm + a per-arm jitter of size amp
double Score(double offset, int t, int k, double amp) {
  return 2000 + offset + ((t * 37) % 11 - 5) * 10.0 + (((t * 7 + k * 13) % 5) - 2) * amp;
}

struct ArmSpec {
  std::string name, panel, teacher, intention;
  double offset = 0, amp = 5;
  int finished = 0;  // trials (the first ones) whose budget ran out
};

std::string Config(int trials, const std::vector<ArmSpec>& arms,
                   const std::string& experiment = "advice-distribution") {
  std::string c = fmt::format(
      "[experiment]\nname = \"{}\"\nseed = 1\ntrials = {}\n\n[protocol]\n"
      "episodes = 1000\neval_every = 10\neval_games = 30\n\n[[acting]]\nname = \"shared\"\n"
      "file = \"x.policy\"\neval_games = 500\n",
      experiment, trials);
  for (const auto& a : arms)
    c += fmt::format(
        "\n[[arm]]\nname = \"{}\"\npanel = \"{}\"\nstudent = \"sarsa:depth\"\nteacher = "
        "\"{}\"\nintention = \"{}\"\n{}",
        a.name, a.panel, a.teacher, a.intention,
        a.teacher == "none" ? "" : "acting = \"shared\"\n");
  return c;
}

// The low panel of table "perf" (and any extra arms): every method 100 points above no
// advice unless `tweak` changes it.
std::vector<ArmSpec> LowPanel() {
  return {{"low/none", "low", "none", "unknown", -100},
          {"low/early", "low", "early", "unknown", -50},
          {"low/importance", "low", "importance:t=200", "unknown", 0},
          {"low/qteach-off-unknown", "low", "qteach-off", "unknown", 0},
          {"low/zimmer", "low", "zimmer", "known", 60},
          {"low/qteach-off-known", "low", "qteach-off", "known", 40},
          {"low/mistake", "low", "mistake:t=100", "known", 20, 5, 4},
          {"low/qteach-on", "low", "qteach-on", "known", 15}};
}

std::string WriteStore(const TempDir& dir, const std::string& file, int trials,
                       const std::vector<ArmSpec>& arms, bool acting_gaps = true,
                       const std::string& experiment = "advice-distribution") {
  Manifest m;
  m.config_text = Config(trials, arms, experiment);
  m.config_hash = "test";
  const std::string path = dir.File(file);
  ResultStore store = ResultStore::Open(path, m);
  for (std::size_t k = 0; k < arms.size(); ++k)
    for (int t = 0; t < trials; ++t) {
      TrialRecord r;
      r.arm = arms[k].name;
      r.trial = t;
      const double s = Score(arms[k].offset, t, static_cast<int>(k), arms[k].amp);
      r.curve = {{0, 250, 1, 0}, {1000, s, 1, 10}};
      r.episodes = {{0, s, 100, 10}, {1, s, 100, 0}};
      r.summary = TrialJson(s, arms[k].panel, arms[k].teacher, 10,
                            t < arms[k].finished ? std::optional<int>(900 + t) : std::nullopt);
      store.Put(r);
    }
  TrialRecord acting;
  acting.arm = "acting/shared";
  ActingSummary shared = Acting(3600.0, 1080.0, 0.3, 1.0);
  shared.median = 3500.0;
  if (acting_gaps) shared.gap_p50 = 42.5;
  acting.summary = shared.ToJson();
  store.Put(acting);
  return path;
}

std::string Report(const TempDir& dir, const std::vector<std::string>& stores,
                   ReportResult* result = nullptr) {
  ReportOptions o;
  o.stores = stores;
  o.out_dir = dir.File("report");
  o.figures = false;
  const ReportResult r = WriteReport(o);
  if (result) *result = r;
  return ReadBytes(r.report_path);
}

// the first line of the report that contains `needle` ("" if none)
std::string LineWith(const std::string& md, const std::string& needle) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.find(needle) != std::string::npos) return line;
  return "";
}

const char* const kOffFirst = "off-student-policy Q-Teaching performs best";

TEST(ReportTest, AtLeastClaimWithTheWrongSignIsNotHeld) {
  TempDir dir;
  auto arms = LowPanel();
  arms[3].offset = -5;  // off-student Q-Teaching 5 points below Importance Advising: n.s.
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, arms)});
  const std::string line = LineWith(md, kOffFirst);
  ASSERT_FALSE(line.empty()) << md;
  EXPECT_NE(line.find("**not held**"), std::string::npos) << line;
}

TEST(ReportTest, AtLeastClaimWithTheSignAndPowerIsHeld) {
  TempDir dir;
  auto arms = LowPanel();
  arms[3].offset = 5;  // 5 points above, not significant, and the test could find 21.85
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, arms)});
  const std::string line = LineWith(md, kOffFirst);
  EXPECT_NE(line.find("**held**"), std::string::npos) << line;
  EXPECT_NE(line.find("(6 pairs in the figure)"), std::string::npos) << line;
}

TEST(ReportTest, AtLeastClaimWithoutPowerIsUnderpowered) {
  TempDir dir;
  auto arms = LowPanel();
  arms[3].offset = 5;
  arms[3].amp = arms[2].amp = 300;  // noise far above the paper's 21.85 difference
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, arms)});
  EXPECT_NE(LineWith(md, kOffFirst).find("**underpowered**"), std::string::npos) << md;
  EXPECT_NE(md.find("underpowered"), std::string::npos);
}

TEST(ReportTest, KnownFigureIsItsOwnBonferroniFamily) {
  TempDir dir;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())});
  const std::string line = LineWith(md, "Zimmer above off-student Q-Teaching");
  EXPECT_NE(line.find("(10 pairs in the figure)"), std::string::npos) << line;
  EXPECT_NE(line.find("**held**"), std::string::npos) << line;  // 20 points, tiny noise
  // Mistake Correcting "comes third" is an order of means, not a significance claim
  EXPECT_NE(LineWith(md, "comes third").find("**held**"), std::string::npos);
}

TEST(ReportTest, PaperSizedStoreCountsItsClaims) {
  TempDir dir;
  ReportResult r;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())}, &r);
  EXPECT_EQ(md.find("Not comparable"), std::string::npos);
  EXPECT_GT(r.claims_held, 0);
  EXPECT_EQ(r.claims_not_at_paper_sizes, 0);
  EXPECT_NE(md.find("claims tested at the paper's sizes held"), std::string::npos);
}

TEST(ReportTest, SmallStoreIsNotComparableAndCountsNoClaims) {
  TempDir dir;
  ReportResult r;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 3, LowPanel())}, &r);
  EXPECT_NE(md.find("Not comparable with the paper"), std::string::npos);
  EXPECT_NE(md.find("trials 3 (paper: 30)"), std::string::npos);
  EXPECT_NE(md.find("not tested at this scale"), std::string::npos);
  for (const char* verdict : {"**held**", "**not held**", "**not shown**", "**underpowered**"})
    EXPECT_EQ(md.find(verdict), std::string::npos) << verdict;
  EXPECT_EQ(r.claims_held, 0);
  EXPECT_EQ(r.claims_not_at_paper_sizes, r.claims_total);
  EXPECT_NE(md.find("No claim was counted"), std::string::npos);
  EXPECT_EQ(md.find("claims tested at the paper's sizes held"), std::string::npos);
  EXPECT_EQ(ClaimsLine(r).find(" of "), std::string::npos) << ClaimsLine(r);
}

TEST(ReportTest, BudgetFinishSaysOverHowManyTrials) {
  TempDir dir;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())});
  EXPECT_NE(LineWith(md, "| Mistake Correcting | known |").find("901.5 (4 of 30)"),
            std::string::npos)
      << md;
  EXPECT_NE(LineWith(md, "| Early Advising | not known |").find("lasted (0 of 30)"),
            std::string::npos);
}

TEST(ReportTest, GainOverNoAdviceBesideThePapers) {
  TempDir dir;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())});
  EXPECT_NE(md.find("| method | intention | gain (ours) | gain (paper) |"), std::string::npos);
  // Zimmer: 160 above no advice here; the paper's 2145.35 - 1485.01
  const std::string gain = md.substr(md.find("gain (paper)"));
  EXPECT_NE(LineWith(gain, "| Zimmer | known |").find("| 660.3 |"), std::string::npos) << gain;
}

TEST(ReportTest, ActingPolicyScoreAndGapsOrDashes) {
  TempDir dir;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())});
  const std::string line = LineWith(md, "| shared | 500 |");
  EXPECT_NE(line.find("3600.0"), std::string::npos) << md;
  EXPECT_NE(line.find("42.5"), std::string::npos) << line;
  EXPECT_NE(line.find("–"), std::string::npos) << line;  // gap_p90 is not recorded
  TempDir other;
  const std::string without = Report(other, {WriteStore(other, "s.db", 30, LowPanel(), false)});
  EXPECT_NE(LineWith(without, "| shared | 500 |").find("| – | – | – | – |"), std::string::npos);
}

TEST(ReportTest, PanelsThePaperDoesNotHaveAreReportedWithoutClaims) {
  TempDir dir;
  auto arms = LowPanel();
  arms.push_back({"low-trained/none", "low-trained", "none", "unknown", -100});
  arms.push_back({"low-trained/early", "low-trained", "early", "unknown", -20});
  ReportResult with_extra, without;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, arms)}, &with_extra);
  EXPECT_NE(md.find("### Panels the paper does not have"), std::string::npos);
  EXPECT_NE(md.find("Panel \"low-trained\""), std::string::npos);
  const std::string extra = md.substr(md.find("Panel \"low-trained\""));
  EXPECT_NE(LineWith(extra, "| Early Advising | not known |"), "");
  TempDir plain;
  Report(plain, {WriteStore(plain, "s.db", 30, LowPanel())}, &without);
  EXPECT_EQ(with_extra.claims_total, without.claims_total);  // no claims for the extra panel
}

// The six teachers of table "teacherperf" with their acting scores (gamma 0.9 the best actor
// by far), the manifest of an advice-quality store naming them, and their acting records.
const std::vector<std::pair<std::string, double>> kAdviceQualityTeachers = {
    {"q-gamma-0.05", 2700}, {"q-gamma-0.2", 2650},   {"q-gamma-0.6", 2600},
    {"q-gamma-0.9", 3600},  {"q-gamma-0.999", 2550}, {"r-learning", 2500}};

Manifest AdviceQualityManifest(const std::string& experiment_keys) {
  Manifest m;
  m.config_text = "[experiment]\nname = \"advice-quality\"\nseed = 2013\n" + experiment_keys;
  for (const auto& [name, mean] : kAdviceQualityTeachers)
    m.config_text += "\n[[acting]]\nname = \"" + name + "\"\n";
  m.config_hash = "test";
  return m;
}

void PutAdviceQualityTeachers(ResultStore& store) {
  for (const auto& [name, mean] : kAdviceQualityTeachers) {
    TrialRecord r;
    r.arm = "acting/" + name;
    r.summary = Acting(mean, mean / 4, 0.25, 1.0).ToJson();
    store.Put(r);
  }
}

// Without the teachers store, table "teacherperf" comes from advice-quality's own teachers.
TEST(ReportTest, TeacherTableFromTheAdviceQualityStore) {
  TempDir dir;
  const std::string path = dir.File("q.db");
  {
    ResultStore store = ResultStore::Open(path, AdviceQualityManifest(""));
    PutAdviceQualityTeachers(store);
  }
  ReportResult result;
  const std::string md = Report(dir, {path}, &result);
  EXPECT_NE(md.find("From the advice-quality store. Each teacher trained 1000 episodes, then "
                    "played 500 greedy games alone."),
            std::string::npos)
      << md;
  EXPECT_NE(LineWith(md, "| Q-learning, gamma 0.9 |").find("3600.0"), std::string::npos);
  EXPECT_NE(LineWith(md, "the gamma 0.9 Q-learner is the best actor").find("**held**"),
            std::string::npos);
  EXPECT_NE(LineWith(md, "came up second").find("**held**"), std::string::npos);
}

// An advice-quality store at the paper's sizes: the six teachers' acting records (gamma 0.9 the
// best actor by far) and 30 trials of every student with each teacher and without advice. A
// teacher's score is no advice + its gain + a jitter of size amp that differs by teacher,
// student and trial.
std::string WriteAdviceQualityStore(const TempDir& dir, const std::map<std::string, double>& gain,
                                    double amp) {
  const std::vector<std::string> students = {"0.05", "0.2", "0.6", "0.9", "0.999"};
  const std::string path = dir.File("q.db");
  ResultStore store = ResultStore::Open(path, AdviceQualityManifest("trials = 30\n"));
  PutAdviceQualityTeachers(store);
  for (std::size_t s = 0; s < students.size(); ++s)
    for (int t = 0; t < 30; ++t) {
      const double base = 2000 + ((t * 37) % 11 - 5) * 10.0 + 100.0 * static_cast<double>(s);
      for (std::size_t k = 0; k <= kAdviceQualityTeachers.size(); ++k) {
        TrialRecord r;
        r.trial = t;
        const bool none = k == kAdviceQualityTeachers.size();
        r.arm = "student-" + students[s] + "/" + (none ? "none" : kAdviceQualityTeachers[k].first);
        const double jitter =
            ((t * 11 + static_cast<int>(k) * 13 + static_cast<int>(s * s) * 3) % 7) - 3;
        const auto g = none ? gain.end() : gain.find(kAdviceQualityTeachers[k].first);
        const double score = base + (none ? 0 : jitter * amp + (g == gain.end() ? 0 : g->second));
        r.summary = TrialJson(score);
        store.Put(r);
      }
    }
  return path;
}

const char* const kBestPerformer = "RLearning: \"the best performer is not the best teacher\"";

// The best actor a few points behind another teacher in noise of +-150: the data do not show that
// it is the worse teacher. Before: "held" on the order of the means alone.
TEST(ReportTest, BestPerformerNotBestTeacherNeedsASignificantDifference) {
  TempDir dir;
  ReportResult r;
  const std::string md =
      Report(dir, {WriteAdviceQualityStore(dir, {{"q-gamma-0.999", 5}}, 50)}, &r);
  const std::string line = LineWith(md, "the best performer is not the best teacher");
  EXPECT_NE(line.find("**not shown**"), std::string::npos) << line;
  EXPECT_NE(line.find("paired t over 30 trial indices, Bonferroni over 5"), std::string::npos)
      << line;
  EXPECT_NE(LineWith(md, kBestPerformer).find("**not shown**"), std::string::npos);
  EXPECT_EQ(r.claims_not_shown, 1);
  EXPECT_NE(md.find(", 1 not shown"), std::string::npos) << md;
}

TEST(ReportTest, BestPerformerNotBestTeacherHeldOnASignificantDifference) {
  TempDir dir;
  const std::string md = Report(dir, {WriteAdviceQualityStore(dir, {{"q-gamma-0.999", 100}}, 5)});
  EXPECT_NE(LineWith(md, kBestPerformer).find("**held**"), std::string::npos) << md;
  TempDir other;  // the best actor significantly the best teacher: the claim is contradicted
  const std::string contra =
      Report(other, {WriteAdviceQualityStore(other, {{"q-gamma-0.9", 100}}, 5)});
  EXPECT_NE(LineWith(contra, kBestPerformer).find("**not held**"), std::string::npos) << contra;
}

// 30 teachers whose mean and student score correlate at r = 0.285 (one-tailed p 0.064) and
// whose TD-error % does not correlate with the student score (r = -0.01).
std::string WriteSelectionStore(const TempDir& dir) {
  Manifest m;
  m.config_text =
      "[experiment]\nname = \"teacher-selection\"\nseed = 1\ntrials = 30\n\n[[acting]]\nname = "
      "\"q-teacher\"\ncount = 30\n";
  m.config_hash = "test";
  const std::string path = dir.File("sel.db");
  ResultStore store = ResultStore::Open(path, m);
  for (int i = 0; i < 30; ++i) {
    TrialRecord a;
    a.arm = "acting/q-teacher";
    a.trial = i;
    const double mean = 2500 + 10.0 * i;
    a.summary = Acting(mean, 800.0, 800.0 / mean, (i * 2) % 31).ToJson();
    store.Put(a);
    TrialRecord s;
    s.arm = "every-4";
    s.trial = i;
    s.summary = TrialJson(3000.0 + i + 6 * ((7 * i) % 30));
    store.Put(s);
  }
  return path;
}

// "insignificant on the limit" and "no correlation" reproduced: held by equivalence (the
// paper's r inside our CI, ours not significant). Before: "underpowered", which no test at the
// paper's 30 teachers could escape.
TEST(ReportTest, InsignificantCorrelationsAreJudgedByEquivalence) {
  TempDir dir;
  ReportResult r;
  const std::string md = Report(dir, {WriteSelectionStore(dir)}, &r);
  const std::string limit = LineWith(md, "- teacher mean vs student score");
  EXPECT_NE(limit.find("**held**"), std::string::npos) << limit;
  EXPECT_NE(limit.find("r = 0.28 ["), std::string::npos) << limit;
  EXPECT_NE(limit.find("the paper's 0.3 is inside our CI"), std::string::npos) << limit;
  const std::string none = LineWith(md, "- teacher TD-error % vs student score");
  EXPECT_NE(none.find("**held**"), std::string::npos) << none;
  EXPECT_NE(none.find("the paper's -0.05 is inside our CI"), std::string::npos) << none;
  EXPECT_NE(LineWith(md, "| RLearningCor: teacher mean vs student score")
                .find("equivalence: not significant (p >= 0.05) and the paper's r inside our 95% "
                      "CI"),
            std::string::npos)
      << md;
  EXPECT_EQ(r.claims_underpowered, 0);
}

// The same r of 0.285 with the paper's value outside our CI, or a significant r, is not held.
TEST(ReportTest, EquivalenceNeedsThePapersValueInsideOurCi) {
  TempDir dir;
  Manifest m;
  m.config_text =
      "[experiment]\nname = \"teacher-selection\"\nseed = 1\ntrials = 30\n\n[[acting]]\nname = "
      "\"q-teacher\"\ncount = 30\n";
  m.config_hash = "test";
  const std::string path = dir.File("sel.db");
  {
    ResultStore store = ResultStore::Open(path, m);
    for (int i = 0; i < 30; ++i) {
      TrialRecord a;
      a.arm = "acting/q-teacher";
      a.trial = i;
      a.summary = Acting(2500.0 + i, 800.0, 0.3, 1.0 + i).ToJson();
      store.Put(a);
      TrialRecord s;  // student score rising with the teacher's mean: r = 1, significant
      s.arm = "every-4";
      s.trial = i;
      s.summary = TrialJson(3000.0 + i);
      store.Put(s);
    }
  }
  const std::string md = Report(dir, {path});
  EXPECT_NE(LineWith(md, "- teacher mean vs student score").find("**not held**"), std::string::npos)
      << md;
  EXPECT_NE(LineWith(md, "- teacher TD-error % vs student score").find("**not held**"),
            std::string::npos)
      << md;
}

// Each significance mark names the family it is corrected over, and each claim its rule.
TEST(ReportTest, MarksNameTheirFamilyAndClaimsTheirRule) {
  TempDir dir;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 30, LowPanel())});
  EXPECT_NE(md.find("A known-intention method's family: Zimmer; Off-student Q-Teaching; Mistake "
                    "Correcting; On-student Q-Teaching; No advice (10 pairs)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Any other method's family: Off-student Q-Teaching; Importance Advising; "
                    "Early Advising; No advice (6 pairs)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| claim | rule | result |"), std::string::npos);
  EXPECT_NE(LineWith(md, "| perf (low): intention known: Zimmer above off-student")
                .find("| significant: paired t, Bonferroni over the pairs of the paper's figure |"),
            std::string::npos)
      << md;
  EXPECT_NE(LineWith(md, "| perf (low): intention known: \"Zimmer's method performs best")
                .find("| order of the means (no test) |"),
            std::string::npos);
}

TEST(ReportTest, PaperSizesFromTheStoredConfig) {
  EXPECT_TRUE(report::PaperSizeDeviations(toml::parse(Config(30, LowPanel()))).empty());
  const auto tiny = report::PaperSizeDeviations(
      toml::parse("[experiment]\ntrials = 2\n[protocol]\nepisodes = 3\n[[acting]]\nname = \"t\"\n"
                  "episodes = 5\neval_games = 3\n[[teacher]]\nname = \"z\"\nsessions = 2\n[[arm]]\n"
                  "name = \"a\"\n"));
  const std::vector<std::string> expected = {"trials 2 (paper: 30)",
                                             "training episodes 3 (paper: 1000)",
                                             "acting policy t: training episodes 5 (paper: 1000)",
                                             "acting policy t: evaluation games 3 (paper: 500)",
                                             "teacher z: training sessions 2 (paper: 500)"};
  EXPECT_EQ(tiny, expected);
}

std::string ReportError(const ReportOptions& o) {
  try {
    WriteReport(o);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// Every file of the report is checked as it is written: past a file-size limit the report is
// an error (and nothing is left cut part-way), not a success with truncated files. Run in a
// child process, which alone gets the limit; the store is switched out of WAL mode so that
// reading it needs no 32 KiB -shm file.
TEST(ReportTest, AFileSizeLimitIsAnErrorNotATruncatedReport) {
  const TempDir dir;
  const std::string path = WriteStore(dir, "s.db", 30, LowPanel());
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  ReportOptions o;
  o.stores = {path};
  o.out_dir = dir.File("report");
  o.figures = false;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // as ltt's main does
    const rlimit limit{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error = ReportError(o);
    const bool named = error.find("File too large") != std::string::npos;
    ::_exit(error == "no error" ? 10 : named ? 0 : 11);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: the report claimed success; 11: another error";
  EXPECT_FALSE(std::filesystem::exists(dir.File("report/report.md")));
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.File("report")))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

// The figure script is run without a shell: the report folder and python path reach it as
// single arguments whatever they hold (spaces, ;, #), and nothing in them is run.
TEST(ReportTest, TheFigureScriptGetsItsArgumentsWithoutAShell) {
  const TempDir dir;
  const std::string store = WriteStore(dir, "s.db", 3, LowPanel());
  const std::string fake = dir.File("fake python");
  testing::WriteBytes(
      fake,
      "#!/bin/sh\nfor last; do :; done\nprintf '%s\\n' \"$#\" \"$@\" > \"$last/args\"\n"
      "echo \"$last/figures/one.png\"\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  ReportOptions o;
  o.stores = {store};
  o.out_dir = dir.File("my report;touch pwned;#");
  o.python = fake;
  const ReportResult r = WriteReport(o);
  // the store is named to the script as a file it must never write over
  EXPECT_EQ(ReadBytes(o.out_dir + "/args"),
            "5\n" + o.out_dir + "/plot_report.py\n--keep\n" + store + "\n--\n" + o.out_dir + "\n");
  EXPECT_FALSE(std::filesystem::exists("pwned"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("pwned")));
  EXPECT_FALSE(r.figures_skipped);
  EXPECT_EQ(r.figures, std::vector<std::string>{o.out_dir + "/figures/one.png"});
}

// A figure script that fails (not for want of python3 or matplotlib) makes the report an
// error, after report.md is written with the tables; python3 without matplotlib, or no
// python3, keeps the documented tables-only report.
TEST(ReportTest, AFailingFigureScriptIsAnError) {
  const TempDir dir;
  const std::string store = WriteStore(dir, "s.db", 3, LowPanel());
  ReportOptions o;
  o.stores = {store};
  o.out_dir = dir.File("report");
  o.python = "/bin/false";
  const std::string error = ReportError(o);
  EXPECT_NE(error.find("the figure script failed: /bin/false exited with status 1"),
            std::string::npos)
      << error;
  EXPECT_NE(ReadBytes(o.out_dir + "/report.md").find("the figure script failed"),
            std::string::npos);
  const std::string no_matplotlib = dir.File("no-matplotlib");
  testing::WriteBytes(no_matplotlib, "#!/bin/sh\necho 'matplotlib is not available' >&2\nexit 1\n");
  std::filesystem::permissions(no_matplotlib, std::filesystem::perms::owner_all);
  for (const std::string& python : {no_matplotlib, dir.File("no-such-python")}) {
    o.python = python;
    const ReportResult r = WriteReport(o);
    EXPECT_TRUE(r.figures_skipped && r.figures_unavailable) << python;
    EXPECT_NE(ReadBytes(r.report_path).find("figures were skipped"), std::string::npos);
  }
}

// One store per experiment: the same store twice (also by another path) or two stores of one
// experiment would repeat its sections and count its claims twice.
TEST(ReportTest, AnExperimentGivenTwiceIsRefused) {
  const TempDir dir;
  const std::string a = WriteStore(dir, "a.db", 3, LowPanel());
  const std::string b = WriteStore(dir, "b.db", 3, LowPanel());
  ReportOptions o;
  o.out_dir = dir.File("report");
  o.figures = false;
  o.stores = {a, (dir.path() / "." / "a.db").string()};
  EXPECT_EQ(ReportError(o), o.stores[1] + ": the same store as " + a + " (give each store once)");
  o.stores = {a, b};
  EXPECT_EQ(ReportError(o), b + ": a second store of experiment 'advice-distribution' (" + a +
                                " is one already); give one store per experiment (ltt merge "
                                "joins shards)");
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));
}

// A store of an experiment that is not the paper's: titled by its name, a section per panel
// with the columns of `ltt stats` and significance marks, and nothing about the paper.
TEST(ReportTest, AnotherExperimentIsTitledByItsNameWithItsStatsAndNoClaims) {
  const TempDir dir;
  std::vector<ArmSpec> arms = LowPanel();
  arms.push_back({"mine/none", "mine", "none", "unknown", 0});
  ReportResult r;
  const std::string md = Report(dir, {WriteStore(dir, "s.db", 5, arms, true, "my-experiment")}, &r);
  EXPECT_EQ(md.substr(0, md.find('\n')), "# Experiment \"my-experiment\"");
  EXPECT_NE(md.find("### Panel \"low\""), std::string::npos);
  EXPECT_NE(md.find("### Panel \"mine\""), std::string::npos);
  EXPECT_NE(md.find("| arm | panel | n | failed | mean | sd | cv | 95% CI | IQM | IQM 95% CI | "
                    "AUC | advice | budget end | no end |"),
            std::string::npos);
  // Zimmer's arm is 160 points above no advice in every trial: significantly above it
  EXPECT_NE(LineWith(md, "| low/zimmer | low |").find(" *"), std::string::npos) << md;
  EXPECT_NE(LineWith(md, "| low/none | low/zimmer |").find("| **yes** |"), std::string::npos) << md;
  for (const char* paper : {"reproduction", "Claims", "claims", "paper"})
    EXPECT_EQ(md.find(paper), std::string::npos) << paper;
  EXPECT_FALSE(r.paper);
}

// The curves' band is the t interval of the mean over the trials, from the stats library.
TEST(ReportTest, AnotherExperimentsCurveBandIsTheTIntervalOverTrials) {
  const TempDir dir;
  const std::vector<ArmSpec> arms = {{"a", "p", "none", "unknown", 0},
                                     {"b", "p", "none", "unknown", 30}};
  Report(dir, {WriteStore(dir, "s.db", 6, arms, true, "bands")});
  std::vector<double> at;
  for (int t = 0; t < 6; ++t) at.push_back(Score(30, t, 1, 5));
  const Descriptives d = Describe(at);
  const std::string csv = ReadBytes(dir.File("report/data/plot_curves.csv"));
  const std::string row = LineWith(csv, "\"bands_p\",\"b\",1000,");
  ASSERT_FALSE(row.empty()) << csv;
  std::vector<double> cells;
  std::stringstream fields(row.substr(row.find(",1000,") + 6));
  for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(std::stod(cell));
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_DOUBLE_EQ(cells[0], d.summary.mean);
  EXPECT_DOUBLE_EQ(cells[1], d.ci.low);
  EXPECT_DOUBLE_EQ(cells[2], d.ci.high);
  const std::string panels = ReadBytes(dir.File("report/data/plot_panels.csv"));
  EXPECT_NE(panels.find("\"curves;budget;scores;aggregate;poi;profile\""), std::string::npos)
      << panels;
  // the axes name the domain's score unit (a Pac-Man store: game points)
  EXPECT_NE(panels.find(",\"game points\"\n"), std::string::npos) << panels;
}

}  // namespace
}  // namespace ltt
