// What the report's sections share: a store read into arms, numbers and intervals, the
// paper-sizes check, claims and their verdicts, and the paired tests of one figure's methods.
// Internal to ltt_report.
#pragma once

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ltt/core/text_file.h"
#include "ltt/store/records.h"
#include "ltt/store/summaries.h"

namespace ltt::report {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One experiment's store, indexed by arm.
struct StoreData {
  std::string path, name, scale, commit;
  toml::table config;                                    // the stored resolved configuration
  std::map<std::string, std::vector<TrialRecord>> arms;  // finished trials, by trial index
  int failed = 0;
  double job_seconds = 0;
  // how the stored sizes differ from the paper's ("trials 2 (paper: 30)"); empty: the paper's
  std::vector<std::string> deviations;

  bool paper_sizes() const { return deviations.empty(); }
  const std::vector<TrialRecord>* Arm(const std::string& arm) const;
  // [protocol] values (the project's defaults when the file leaves them out)
  int trials() const;
  int episodes() const;
  int eval_every() const;
  int eval_games() const;
  // a value of the [[acting]] block `name` ("episodes", "eval_games", "count")
  int ActingInt(const std::string& acting_name, const char* key) const;
  const toml::table* ArmBlock(const std::string& arm_name) const;
};

StoreData LoadStore(const std::string& path);

// The stored sizes against the paper's (30 trials, 1000 episodes, evaluation every 10
// episodes with 30 games, acting policies trained 1000 episodes and evaluated on 500 games,
// 500 teacher-training sessions, budget 1000): one line per difference.
std::vector<std::string> PaperSizeDeviations(const toml::table& config);

// A finished record's typed summary; a record that breaks its kind's contract is an error
// naming the store, the record and the key.
TrialSummary TrialOf(const StoreData& d, const TrialRecord& r);
ActingSummary ActingOf(const StoreData& d, const TrialRecord& r);
TeacherSummary TeacherOf(const StoreData& d, const TrialRecord& r);
std::string F(double v, int digits = 1);

// The longest figure-file stem (the part of a figure's file name from its panel): with the kind
// before it ("aggregate_"), the extension and a writer's temporary suffix, a name stays far
// below the 255 bytes a file name may have.
constexpr std::size_t kMaxFileStem = 120;

// `stem` itself when it is at most kMaxFileStem bytes; else its first bytes, "-" and 16 hex
// digits of a hash of the whole (FNV-1a), kMaxFileStem bytes in all: the same stem always
// gives the same name, and two long stems that start alike still differ.
std::string FitFileStem(const std::string& stem);

struct MeanCi {
  double mean = kNaN, low = kNaN, high = kNaN;
  int n = 0;
  bool has_ci() const { return std::isfinite(low); }
  std::string Text(int digits = 1) const;
  bool Excludes(double v) const { return has_ci() && (v < low || v > high); }
};
MeanCi Ci(const std::vector<double>& v);

// The average score of every finished trial of an arm, by trial index.
std::map<int, double> Metric(const StoreData& d, const std::string& arm);
std::vector<double> Values(const std::map<int, double>& m);
// Paired differences a - b over the trial indices both have.
std::vector<double> Differences(const std::map<int, double>& a, const std::map<int, double>& b);

// kNotShown: the data neither show the claim nor contradict it (a difference the claim needs
// is not significant).
enum class Verdict { kHeld, kNotHeld, kNotShown, kUnderpowered, kNotTested, kNotAtPaperSizes };
std::string VerdictText(Verdict v);
Verdict FromBool(const std::optional<bool>& held);

struct Claim {
  std::string text;
  Verdict verdict = Verdict::kNotTested;
  std::string evidence;
  std::string rule;  // what "held" needs for this claim (the claims table's "rule" column)
};

// The rules the claims are judged by, as the claims table names them.
namespace rule {
inline constexpr const char* kOrder = "order of the means (no test)";
inline constexpr const char* kSign = "sign of the means (no test)";
inline constexpr const char* kCiBelowZero = "95% CI of the paired differences below 0";
inline constexpr const char* kWelch = "significant: one-sided Welch, Bonferroni over the five";
inline constexpr const char* kPaired =
    "significant: paired t, Bonferroni over the pairs of the paper's figure";
inline constexpr const char* kNoDifference =
    "no difference: the paper's sign, not significant (paired t, Bonferroni over the figure's "
    "pairs), power 0.8 to find the paper's difference";
inline constexpr const char* kBestTeacher =
    "significant: the best actor above the second (one-sided Welch) and another teacher's "
    "five-student mean improvement above the best actor's (paired t over trial indices, "
    "Bonferroni over the five); else not shown";
inline constexpr const char* kPattern = "sign of Spearman r (no test)";
inline constexpr const char* kCorrelation = "significant: one-tailed Spearman p < 0.05";
inline constexpr const char* kEquivalent =
    "equivalence: not significant (p >= 0.05) and the paper's r inside our 95% CI (Fisher z)";
}  // namespace rule

// The power a "no significant difference" claim needs before it counts as held.
constexpr double kPowerNeeded = 0.8;

// The paired t-tests among the methods of one figure of the paper, Bonferroni-corrected over
// that figure's own k(k-1)/2 pairs (the family the paper corrects over).
class Family {
 public:
  struct Pair {
    int n = 0;
    double difference = kNaN, sd = kNaN, p = kNaN, p_adjusted = kNaN;
    bool significant = false;
  };
  Family(const StoreData& d, const std::vector<std::string>& arms, double alpha = 0.05);
  // a - b; nullopt when either arm is missing or there are fewer than 2 pairs
  std::optional<Pair> Get(const std::string& a, const std::string& b) const;
  int pairs() const { return m_; }
  double alpha() const { return alpha_; }
  int n() const { return n_; }
  std::string Evidence(const std::string& a, const std::string& b) const;
  // the power of the a - b test to find `effect` (with the observed SD), at the family's level
  double Power(const std::string& a, const std::string& b, double effect) const;

  // "a > b, significantly": held when a - b is positive and significant
  Verdict Greater(const std::string& a, const std::string& b) const;
  // "a >= b, not significant": held when a - b >= 0, is not significant and the test had the
  // power to find the paper's difference `paper_effect`; underpowered when it had not
  Verdict AtLeastNotSignificant(const std::string& a, const std::string& b,
                                double paper_effect) const;
  // "a is not significantly worse than b": held when a - b is not significantly negative and
  // the test had the power to find the paper's difference; underpowered when it had not
  Verdict NotSignificantlyWorse(const std::string& a, const std::string& b,
                                double paper_effect) const;

 private:
  std::map<std::string, std::map<int, double>> values_;
  double alpha_;
  int m_ = 0, n_ = 0;
};

// Combines verdicts of a claim made of parts: not tested if any part is, else not held if any
// part is, else not shown if any part is, else underpowered if any part is, else held.
Verdict AllOf(const std::vector<Verdict>& parts);

class ReportWriter {
 public:
  // Makes out/data (ltt::Error naming the folder when it cannot). `inputs` are the files the
  // command reads: no file the report writes may be one of them.
  ReportWriter(std::string out, std::vector<NamedFile> inputs);
  std::ostringstream md;
  std::vector<Claim> claims;
  struct Caption {
    std::string figure, text;
  };
  std::vector<Caption> captions;

  // The figure data file data/NAME, started with its header line: kept in memory until
  // WriteData() writes every one atomically (so a report never has a CSV cut part-way).
  std::ostream& Csv(const std::string& name, const std::string& header);
  // Writes every data/*.csv (Write); throws ltt::Error on any failure.
  void WriteData() const;
  // Writes one file of the report atomically (ltt::WriteTextFileAtomically), refusing one that
  // is an input (ltt::CheckNotSameFile).
  void Write(const std::string& path, const std::string& text, const std::string& what) const;
  const std::vector<NamedFile>& inputs() const { return inputs_; }
  // Writes the claim as a list item and keeps it for the summary; a claim of a store not made
  // at the paper's sizes is "not tested at this scale" whatever the numbers say.
  void AddClaim(const std::string& section, Claim c, bool paper_sizes);
  // The note each section of a store not made at the paper's sizes starts with ("" if it was).
  void ScaleNote(const StoreData& d);
  void AddCaption(const std::string& figure, const std::string& text) {
    captions.push_back({figure, text});
  }
  const std::string& out() const { return out_; }

 private:
  std::string out_;
  std::vector<NamedFile> inputs_;
  std::map<std::string, std::ostringstream> data_;  // nodes stay put: Csv() hands out references
};

}  // namespace ltt::report
