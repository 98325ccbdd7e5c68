// `ltt report`: reads the stores, writes each experiment's section (sections.h), runs the
// figure script and writes the claims summary.
#include "report/report.h"

#include <fmt/core.h>
#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "report/figure_script.h"
#include "report/generic_section.h"
#include "report/paper_numbers.h"
#include "report/report_common.h"
#include "report/sections.h"

namespace ltt {
namespace {

using report::StoreData;
using report::Verdict;

const StoreData* Find(const std::vector<StoreData>& stores, const std::string& name) {
  for (const auto& s : stores)
    if (s.name == name) return &s;
  return nullptr;
}

// A report with a store of the paper's experiments is a reproduction of the paper; one of other
// experiments only is titled by their names, with no word about the paper.
void Header(const std::vector<StoreData>& stores, const std::string& note, bool paper,
            report::ReportWriter& w) {
  if (paper) {
    w.md << "# ltt reproduction of \"Learning to Teach Reinforcement Learning Agents\"\n\n";
  } else {
    w.md << "# " << (stores.size() == 1 ? "Experiment " : "Experiments ");
    for (std::size_t i = 0; i < stores.size(); ++i)
      w.md << (i ? ", " : "") << "\"" << stores[i].name << "\"";
    w.md << "\n\n";
  }
  std::vector<std::string> off, paper_stores;
  for (const auto& s : stores)
    if (report::IsPaperExperiment(s.name)) {
      paper_stores.push_back(s.name);
      if (!s.paper_sizes()) off.push_back(s.name);
    }
  if (!off.empty()) {
    w.md << "> **Not comparable with the paper.** ";
    if (off.size() == paper_stores.size())
      w.md << "No store of the paper's experiments was made at the paper's sizes";
    else {
      w.md << "These stores were not made at the paper's sizes: ";
      for (std::size_t i = 0; i < off.size(); ++i) w.md << (i ? ", " : "") << off[i];
    }
    w.md << " (30 trials of 1000 training episodes, scored every 10 episodes on 30 games; "
            "teachers trained 1000 episodes and evaluated on 500 games; learned teachers "
            "trained for 500 sessions; budget 1000). Their numbers are shown, their claims are "
            "not tested and not counted.\n\n";
  }
  if (!note.empty()) w.md << note << "\n\n";
  w.md << "| experiment | scale | sizes | trials stored | failed | job time (s) | commit "
          "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : stores) {
    std::size_t n = 0;
    for (const auto& [_, v] : s.arms) n += v.size();
    w.md << "| " << s.name << " | "
         << (!s.scale.empty()                    ? s.scale
             : report::IsPaperExperiment(s.name) ? "full"
                                                 : "–")
         << " | "
         << (!report::IsPaperExperiment(s.name) ? "–"
             : s.paper_sizes()                  ? "the paper's"
                                                : "not the paper's")
         << " | " << n << " | " << s.failed << " | " << report::F(s.job_seconds, 1) << " | "
         << s.commit << " |\n";
  }
  w.md << "\n";
}

void SummarySection(report::ReportWriter& w, ReportResult& result) {
  w.md << "## Claims\n\nEach claim quotes the paper and is tested as the text says; the "
          "\"rule\" column says what \"held\" needs for each. Where the paper says one method "
          "or correlation is significantly better, held needs the paper's direction and a "
          "significant test. A claim of no significant difference between methods also needs "
          "the direction and a test with power "
       << report::kPowerNeeded
       << " to find the paper's difference, else it is \"underpowered\". A claim that a "
          "correlation is not significant is judged by equivalence instead: ours must not be "
          "significant either and the paper's r must lie inside our 95% CI (with the paper's 30 "
          "teachers no test has power "
       << report::kPowerNeeded
       << " to find an r the paper itself calls insignificant, so a power rule could never "
          "pass). \"Not shown\": a difference the claim needs is not significant, so the data "
          "neither show nor contradict it. Rules marked \"no test\" compare means only.\n\n"
          "| claim | rule | result |\n|---|---|---|\n";
  for (const report::Claim& c : w.claims) {
    ++result.claims_total;
    switch (c.verdict) {
      case Verdict::kHeld:
        ++result.claims_held;
        break;
      case Verdict::kNotShown:
        ++result.claims_not_shown;
        break;
      case Verdict::kUnderpowered:
        ++result.claims_underpowered;
        break;
      case Verdict::kNotAtPaperSizes:
        ++result.claims_not_at_paper_sizes;
        break;
      case Verdict::kNotTested:
        ++result.claims_not_tested;
        break;
      case Verdict::kNotHeld:
        break;
    }
    w.md << "| " << c.text << " | " << (c.rule.empty() ? "–" : c.rule) << " | "
         << report::VerdictText(c.verdict) << " |\n";
  }
  w.md << "\n" << ClaimsLine(result) << "\n";
}

// Each experiment once: the same store given twice (also by another path: device and inode)
// or two stores of one experiment would repeat its section and count its claims twice.
void CheckEachExperimentOnce(const std::vector<StoreData>& stores) {
  for (std::size_t i = 0; i < stores.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      struct stat a = {};
      struct stat b = {};
      if (::stat(stores[i].path.c_str(), &a) == 0 && ::stat(stores[j].path.c_str(), &b) == 0 &&
          a.st_dev == b.st_dev && a.st_ino == b.st_ino)
        throw Error(stores[i].path + ": the same store as " + stores[j].path +
                    " (give each store once)");
      if (stores[i].name == stores[j].name)
        throw Error(stores[i].path + ": a second store of experiment '" + stores[i].name + "' (" +
                    stores[j].path +
                    " is one already); give one store per experiment (ltt merge joins shards)");
    }
}

// The sections of the paper's experiments, and a line for each one not given.
void PaperSections(const std::vector<StoreData>& stores, report::ReportWriter& w) {
  // table "teacherperf": from the teachers store, else from advice-quality (same teachers)
  const StoreData* teachers = Find(stores, "teachers");
  const StoreData* quality = Find(stores, "advice-quality");
  const bool quality_has_teachers = quality && !report::TeacherActing(*quality).empty();
  if (teachers)
    report::TeachersSection(*teachers, quality_has_teachers ? quality : nullptr, w);
  else if (quality_has_teachers)
    report::TeachersSection(*quality, nullptr, w);
  else
    w.md << "## teachers\n\nNo store with the six teachers was given.\n\n";
  const std::vector<
      std::pair<std::string, std::function<void(const StoreData&, report::ReportWriter&)>>>
      sections = {{"advice-quality", report::AdviceQualitySection},
                  {"teacher-selection", report::TeacherSelectionSection},
                  {"advice-distribution", report::AdviceDistributionSection}};
  for (const auto& [name, section] : sections) {
    bool found = false;
    for (const auto& s : stores)
      if (s.name == name) {
        section(s, w);
        found = true;
      }
    if (!found) w.md << "## " << name << "\n\nNo store for this experiment was given.\n\n";
  }
}

}  // namespace

std::string ClaimsLine(const ReportResult& r) {
  const int tested = r.claims_total - r.claims_not_at_paper_sizes - r.claims_not_tested;
  if (tested == 0 && r.claims_not_at_paper_sizes > 0)
    return fmt::format(
        "No claim was counted: the {} claims come from stores not made at the paper's sizes "
        "(not comparable with the paper).",
        r.claims_not_at_paper_sizes);
  std::string line =
      fmt::format("{} of {} claims tested at the paper's sizes held", r.claims_held, tested);
  if (r.claims_not_shown) line += fmt::format(", {} not shown", r.claims_not_shown);
  if (r.claims_underpowered) line += fmt::format(", {} underpowered", r.claims_underpowered);
  if (r.claims_not_at_paper_sizes)
    line += fmt::format("; {} not tested at this scale", r.claims_not_at_paper_sizes);
  if (r.claims_not_tested) line += fmt::format("; {} without data", r.claims_not_tested);
  return line + ".";
}

ReportResult WriteReport(const ReportOptions& o) {
  if (o.stores.empty()) throw Error("report: no stores given");
  // every store is read before the folder is made, so a bad store leaves nothing behind
  std::error_code ec;
  std::vector<StoreData> stores;
  std::vector<NamedFile> inputs;
  for (const auto& path : o.stores) {
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such results store");
    stores.push_back(report::LoadStore(path));
    inputs.push_back({path, "store"});
  }
  CheckEachExperimentOnce(stores);
  // before anything is written: a store may sit in the folder under a name the report writes
  for (const auto& [name, what] :
       {std::pair{"report.md", "report"}, std::pair{"plot_report.py", "figure script"},
        std::pair{"figures.log", "figure log"}})
    CheckNotSameFile(o.out_dir + "/" + name, what, inputs);
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw Error(o.out_dir + ": cannot create the report folder: " + ec.message());
  report::ReportWriter w(o.out_dir, inputs);
  bool paper = false;
  for (const auto& s : stores) paper = paper || report::IsPaperExperiment(s.name);
  Header(stores, o.title_note, paper, w);
  if (paper) PaperSections(stores, w);
  // any other experiment: the statistics of `ltt stats` and the figures of `ltt plot`
  std::optional<report::PlotData> plot;
  std::vector<std::pair<const StoreData*, report::PlotStats>> others;
  std::vector<report::PlotPanel> panels;
  std::set<std::string> generic_figures;
  for (const auto& s : stores) {
    if (report::IsPaperExperiment(s.name)) continue;
    if (!plot) plot.emplace(w);
    others.emplace_back(&s, report::ComputePlotStats(s.path));
    for (auto& p : plot->AddStore(s, others.back().second)) {
      for (const auto& kind : p.kinds)
        generic_figures.insert("figures/" + kind + "_" + p.stem + ".png");
      panels.push_back(std::move(p));
    }
  }
  ReportResult result;
  result.paper = paper;
  w.WriteData();  // the figures' data, before the script reads it
  // figures: the embedded script, run with Debian's python3
  const std::string script = o.out_dir + "/plot_report.py";
  w.Write(script, report::PlotScriptText(), "figure script");
  std::string figures_failed;
  if (o.figures) {
    const std::string log_path = o.out_dir + "/figures.log";
    CheckNotSameFile(log_path, "figure log", inputs);
    // the script writes no figure over a store (--keep); "--": a report folder whose name
    // begins with "-" is still the folder, not an option
    std::vector<std::string> args;
    for (const auto& path : o.stores) args.insert(args.end(), {"--keep", path});
    args.insert(args.end(), {"--", o.out_dir});
    const report::FigureRun run = report::RunFigureScript(o.python, script, args, log_path);
    result.figures = run.written;
    if (run.outcome == report::FigureRun::Outcome::kUnavailable) {
      result.figures_skipped = true;
      result.figures_unavailable = true;
      result.figures_note = "figures were skipped: " + run.detail +
                            "; python3 with matplotlib is needed for them (see figures.log)";
    } else if (run.outcome == report::FigureRun::Outcome::kFailed) {
      result.figures_skipped = true;
      figures_failed = run.detail;
      result.figures_note = "the figure script failed: " + run.detail + " (see figures.log)";
    }
  } else {
    result.figures_skipped = true;
    result.figures_note = "figures were skipped (--no-figures)";
  }
  for (const auto& [s, stats] : others) report::GenericSection(*s, stats, panels, o.out_dir, w.md);
  // the paper's figures in a section of their own; the others are in their panel's section
  std::vector<std::string> listed;
  for (const auto& f : result.figures) {
    const std::string rel = std::filesystem::path(f).lexically_relative(o.out_dir).string();
    if (!generic_figures.contains(rel)) listed.push_back(rel);
  }
  if (paper || result.figures_skipped || !listed.empty()) w.md << "## Figures\n\n";
  if (result.figures_skipped)
    w.md << result.figures_note
         << ". The tables above are complete; the data of every figure is in `data/`.\n\n";
  for (const auto& rel : listed) {
    w.md << "![" << rel << "](" << rel << ")\n\n";
    for (const auto& c : w.captions)
      if (c.figure == rel) w.md << "*" << c.text << "*\n\n";
  }
  if (paper) SummarySection(w, result);
  result.report_path = o.out_dir + "/report.md";
  w.Write(result.report_path, w.md.str(), "report");
  if (!figures_failed.empty())
    throw Error(o.out_dir + "/figures.log: the figure script failed: " + figures_failed + "; " +
                result.report_path + " has the tables only");
  return result;
}

}  // namespace ltt
