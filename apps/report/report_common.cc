#include "report/report_common.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ltt/core/error.h"
#include "ltt/core/fnv1a.h"
#include "ltt/core/summary.h"
#include "ltt/core/text_file.h"
#include "ltt/core/toml_keys.h"
#include "ltt/run/experiment_config.h"
#include "ltt/stats/descriptives.h"
#include "ltt/stats/power.h"
#include "ltt/stats/t_test.h"
#include "ltt/store/result_store.h"

namespace ltt::report {
namespace {

// The paper's sizes.
constexpr int kPaperTrials = 30, kPaperEpisodes = 1000, kPaperEvalEvery = 10, kPaperEvalGames = 30,
              kPaperActingEpisodes = 1000, kPaperActingGames = 500, kPaperSessions = 500,
              kPaperBudget = 1000, kPaperSelectionTeachers = 30;

int IntAt(const toml::node_view<const toml::node> node, int fallback) {
  return static_cast<int>(node.value_or(static_cast<std::int64_t>(fallback)));
}

}  // namespace

std::vector<std::string> PaperSizeDeviations(const toml::table& config) {
  std::vector<std::string> out;
  auto check = [&](const std::string& what, int ours, int paper) {
    if (ours != paper) out.push_back(fmt::format("{} {} (paper: {})", what, ours, paper));
  };
  const ExperimentConfig defaults;
  const bool has_arms = config["arm"].as_array() && !config["arm"].as_array()->empty();
  if (has_arms) {
    check("trials", IntAt(config["experiment"]["trials"], defaults.trials), kPaperTrials);
    check("training episodes", IntAt(config["protocol"]["episodes"], defaults.episodes),
          kPaperEpisodes);
    check("evaluation every", IntAt(config["protocol"]["eval_every"], defaults.eval_every),
          kPaperEvalEvery);
    check("games per evaluation point",
          IntAt(config["protocol"]["eval_games"], defaults.eval_games), kPaperEvalGames);
  }
  const ActingBlock acting_defaults;
  if (const auto* acting = config["acting"].as_array())
    for (const auto& node : *acting) {
      const auto* t = node.as_table();
      if (!t) continue;
      const std::string name = (*t)["name"].value_or(std::string("?"));
      if (!t->contains("file")) {
        check("acting policy " + name + ": training episodes",
              IntAt((*t)["episodes"], acting_defaults.episodes), kPaperActingEpisodes);
        check("acting policy " + name + ": evaluation games",
              IntAt((*t)["eval_games"], acting_defaults.eval_games), kPaperActingGames);
        // the teacher-selection experiment's 30 identical teachers
        if (const int count = IntAt((*t)["count"], acting_defaults.count); count > 1)
          check("acting policy " + name + ": instances", count, kPaperSelectionTeachers);
      }
    }
  const TeacherBlock teacher_defaults;
  if (const auto* teachers = config["teacher"].as_array())
    for (const auto& node : *teachers) {
      const auto* t = node.as_table();
      if (!t) continue;
      const std::string name = (*t)["name"].value_or(std::string("?"));
      check("teacher " + name + ": training sessions",
            IntAt((*t)["sessions"], teacher_defaults.training.sessions), kPaperSessions);
      check("teacher " + name + ": budget", IntAt((*t)["budget"], teacher_defaults.training.budget),
            kPaperBudget);
    }
  if (const auto* arms = config["arm"].as_array())
    for (const auto& node : *arms) {
      const auto* t = node.as_table();
      if (!t) continue;
      check("arm " + (*t)["name"].value_or(std::string("?")) + ": budget",
            IntAt((*t)["budget"], ArmBlock{}.trial.budget), kPaperBudget);
    }
  // one line per kind of difference is enough to say why; keep the first few
  if (out.size() > 6) {
    const std::size_t more = out.size() - 5;
    out.resize(5);
    out.push_back(fmt::format("and {} more", more));
  }
  return out;
}

const std::vector<TrialRecord>* StoreData::Arm(const std::string& arm) const {
  const auto it = arms.find(arm);
  return it == arms.end() ? nullptr : &it->second;
}

int StoreData::trials() const { return IntAt(config["experiment"]["trials"], 30); }
int StoreData::episodes() const {
  return IntAt(config["protocol"]["episodes"], ExperimentConfig{}.episodes);
}
int StoreData::eval_every() const {
  return IntAt(config["protocol"]["eval_every"], ExperimentConfig{}.eval_every);
}
int StoreData::eval_games() const {
  return IntAt(config["protocol"]["eval_games"], ExperimentConfig{}.eval_games);
}

int StoreData::ActingInt(const std::string& acting_name, const char* key) const {
  const ActingBlock defaults;
  const int fallback = std::string_view(key) == "episodes"     ? defaults.episodes
                       : std::string_view(key) == "eval_games" ? defaults.eval_games
                                                               : defaults.count;
  if (const auto* acting = config["acting"].as_array())
    for (const auto& node : *acting)
      if (const auto* t = node.as_table(); t && (*t)["name"].value_or(std::string()) == acting_name)
        return IntAt((*t)[key], fallback);
  return fallback;
}

const toml::table* StoreData::ArmBlock(const std::string& arm_name) const {
  if (const auto* arms_config = config["arm"].as_array())
    for (const auto& node : *arms_config)
      if (const auto* t = node.as_table(); t && (*t)["name"].value_or(std::string()) == arm_name)
        return t;
  return nullptr;
}

StoreData LoadStore(const std::string& path) {
  StoreData d;
  d.path = path;
  ResultStore store = ResultStore::OpenReadOnly(path);
  const Manifest m = store.manifest();
  d.commit = m.git_commit;
  // a store is input like any file: its config meets the same guard as an experiment file
  CheckTomlKeyDepth(m.config_text, path + ": the stored config");
  try {
    d.config = toml::parse(m.config_text);
    d.name = d.config["experiment"]["name"].value_or(std::string());
    d.scale = d.config["experiment"]["scale"].value_or(std::string());
  } catch (const toml::parse_error&) {
    throw Error(path + ": the stored config is not readable TOML");
  }
  d.deviations = PaperSizeDeviations(d.config);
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

namespace {

std::string Where(const StoreData& d, const TrialRecord& r) {
  return d.path + ": record " + r.arm + "/" + std::to_string(r.trial);
}

}  // namespace

TrialSummary TrialOf(const StoreData& d, const TrialRecord& r) {
  return TrialSummary::FromJson(r.summary, Where(d, r));
}

ActingSummary ActingOf(const StoreData& d, const TrialRecord& r) {
  return ActingSummary::FromJson(r.summary, Where(d, r));
}

TeacherSummary TeacherOf(const StoreData& d, const TrialRecord& r) {
  return TeacherSummary::FromJson(r.summary, Where(d, r));
}

std::string FitFileStem(const std::string& stem) {
  if (stem.size() <= kMaxFileStem) return stem;
  const std::uint64_t hash = Fnv1a64(stem);
  std::size_t cut = kMaxFileStem - 17;
  // never split a UTF-8 sequence: back up over continuation bytes
  while (cut > 0 && (static_cast<unsigned char>(stem[cut]) & 0xC0) == 0x80) --cut;
  return stem.substr(0, cut) + fmt::format("-{:016x}", hash);
}

std::string F(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}f}", v, digits);
}

std::string MeanCi::Text(int digits) const {
  if (n == 0) return "n/a";
  if (!has_ci()) return F(mean, digits) + " (n " + std::to_string(n) + ")";
  return fmt::format("{} [{}, {}]", F(mean, digits), F(low, digits), F(high, digits));
}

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

std::map<int, double> Metric(const StoreData& d, const std::string& arm) {
  std::map<int, double> out;
  if (const auto* trials = d.Arm(arm))
    for (const TrialRecord& r : *trials) out[r.trial] = TrialOf(d, r).average_score;
  return out;
}

std::vector<double> Values(const std::map<int, double>& m) {
  std::vector<double> v;
  for (const auto& [_, x] : m) v.push_back(x);
  return v;
}

std::vector<double> Differences(const std::map<int, double>& a, const std::map<int, double>& b) {
  std::vector<double> d;
  for (const auto& [t, x] : a)
    if (const auto it = b.find(t); it != b.end()) d.push_back(x - it->second);
  return d;
}

std::string VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kHeld:
      return "**held**";
    case Verdict::kNotHeld:
      return "**not held**";
    case Verdict::kNotShown:
      return "**not shown**";
    case Verdict::kUnderpowered:
      return "**underpowered**";
    case Verdict::kNotAtPaperSizes:
      return "not tested at this scale";
    case Verdict::kNotTested:
      break;
  }
  return "not tested";
}

Verdict FromBool(const std::optional<bool>& held) {
  return !held ? Verdict::kNotTested : *held ? Verdict::kHeld : Verdict::kNotHeld;
}

Verdict AllOf(const std::vector<Verdict>& parts) {
  for (const Verdict v :
       {Verdict::kNotTested, Verdict::kNotHeld, Verdict::kNotShown, Verdict::kUnderpowered})
    for (const Verdict p : parts)
      if (p == v) return v;
  return Verdict::kHeld;
}

Family::Family(const StoreData& d, const std::vector<std::string>& arms, double alpha)
    : alpha_(alpha) {
  for (const auto& a : arms)
    if (d.Arm(a)) values_[a] = Metric(d, a);
  const int k = static_cast<int>(values_.size());
  m_ = k * (k - 1) / 2;
  for (const auto& [_, v] : values_) n_ = std::max(n_, static_cast<int>(v.size()));
}

std::optional<Family::Pair> Family::Get(const std::string& a, const std::string& b) const {
  const auto ia = values_.find(a), ib = values_.find(b);
  if (ia == values_.end() || ib == values_.end()) return std::nullopt;
  std::vector<double> x, y;
  for (const auto& [t, v] : ia->second)
    if (const auto it = ib->second.find(t); it != ib->second.end()) {
      x.push_back(v);
      y.push_back(it->second);
    }
  if (x.size() < 2) return std::nullopt;
  Pair p;
  p.n = static_cast<int>(x.size());
  std::vector<double> diff(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) diff[i] = x[i] - y[i];
  const Summary s = Summarize(diff);
  p.difference = s.mean;
  p.sd = s.sd;
  try {
    p.p = PairedTTest(x, y).p.two_sided;
  } catch (const Error&) {  // differences that do not vary: no test, not significant
    p.p = 1.0;
  }
  p.p_adjusted = std::min(1.0, p.p * std::max(1, m_));
  p.significant = p.p_adjusted < alpha_;
  return p;
}

std::string Family::Evidence(const std::string& a, const std::string& b) const {
  const auto p = Get(a, b);
  if (!p) return a + " - " + b + ": n/a";
  return fmt::format("{} - {} = {:+.1f}, Bonferroni p = {:.3g} ({} pairs in the figure)", a, b,
                     p->difference, p->p_adjusted, m_);
}

double Family::Power(const std::string& a, const std::string& b, double effect) const {
  const auto p = Get(a, b);
  if (!p || !(p->sd > 0) || !std::isfinite(effect)) return kNaN;
  return PairedTPower(effect, p->sd, static_cast<std::size_t>(p->n), alpha_ / std::max(1, m_));
}

Verdict Family::Greater(const std::string& a, const std::string& b) const {
  const auto p = Get(a, b);
  if (!p) return Verdict::kNotTested;
  return p->significant && p->difference > 0 ? Verdict::kHeld : Verdict::kNotHeld;
}

Verdict Family::AtLeastNotSignificant(const std::string& a, const std::string& b,
                                      double paper_effect) const {
  const auto p = Get(a, b);
  if (!p) return Verdict::kNotTested;
  if (p->difference < 0 || p->significant) return Verdict::kNotHeld;
  const double power = Power(a, b, paper_effect);
  return std::isfinite(power) && power >= kPowerNeeded ? Verdict::kHeld : Verdict::kUnderpowered;
}

Verdict Family::NotSignificantlyWorse(const std::string& a, const std::string& b,
                                      double paper_effect) const {
  const auto p = Get(a, b);
  if (!p) return Verdict::kNotTested;
  if (p->significant && p->difference < 0) return Verdict::kNotHeld;
  const double power = Power(a, b, paper_effect);
  return std::isfinite(power) && power >= kPowerNeeded ? Verdict::kHeld : Verdict::kUnderpowered;
}

ReportWriter::ReportWriter(std::string out, std::vector<NamedFile> inputs)
    : out_(std::move(out)), inputs_(std::move(inputs)) {
  std::error_code ec;
  std::filesystem::create_directories(out_ + "/data", ec);
  if (ec) throw Error(out_ + "/data: cannot create the folder: " + ec.message());
}

void ReportWriter::Write(const std::string& path, const std::string& text,
                         const std::string& what) const {
  CheckNotSameFile(path, what, inputs_);
  WriteTextFileAtomically(path, text, what);
}

std::ostream& ReportWriter::Csv(const std::string& name, const std::string& header) {
  auto [it, inserted] = data_.try_emplace(name);
  if (!inserted) throw Error(out_ + "/data/" + name + ": written twice by the report");
  it->second << header << "\n";
  return it->second;
}

void ReportWriter::WriteData() const {
  for (const auto& [name, text] : data_)
    Write(out_ + "/data/" + name, text.str(), "report data file");
}

void ReportWriter::AddClaim(const std::string& section, Claim c, bool paper_sizes) {
  if (!paper_sizes && c.verdict != Verdict::kNotTested) c.verdict = Verdict::kNotAtPaperSizes;
  md << "- " << c.text << ": " << VerdictText(c.verdict) << " (" << c.evidence << ")\n";
  c.text = section + ": " + c.text;
  claims.push_back(std::move(c));
}

void ReportWriter::ScaleNote(const StoreData& d) {
  if (d.paper_sizes()) return;
  md << "> **Not comparable with the paper.** This store was made"
     << (d.scale.empty() ? std::string() : " at scale \"" + d.scale + "\"")
     << " with sizes other than the paper's: ";
  for (std::size_t i = 0; i < d.deviations.size(); ++i) md << (i ? "; " : "") << d.deviations[i];
  md << ". Its numbers are shown, but its claims are not tested at this scale.\n\n";
}

}  // namespace ltt::report
