// `ltt report`: reads the stores, writes each experiment's section (sections.h), runs the
// figure script and writes the claims summary.
#include "ltt/report/report.h"

#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "ltt/core/error.h"
#include "ltt/report/paper_numbers.h"
#include "ltt/report/report_common.h"
#include "ltt/report/sections.h"

namespace ltt {

extern const char* const kPlotScript;

namespace {

using report::StoreData;
using report::Verdict;

const StoreData* Find(const std::vector<StoreData>& stores, const std::string& name) {
  for (const auto& s : stores)
    if (s.name == name) return &s;
  return nullptr;
}

void Header(const std::vector<StoreData>& stores, const std::string& note,
            report::ReportWriter& w) {
  w.md << "# ltt reproduction of \"Learning to Teach Reinforcement Learning Agents\"\n\n";
  std::vector<std::string> off;
  for (const auto& s : stores)
    if (!s.paper_sizes()) off.push_back(s.name);
  if (!off.empty()) {
    w.md << "> **Not comparable with the paper.** ";
    if (off.size() == stores.size())
      w.md << "No store was made at the paper's sizes";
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
    w.md << "| " << s.name << " | " << (s.scale.empty() ? "full" : s.scale) << " | "
         << (s.paper_sizes() ? "the paper's" : "not the paper's") << " | " << n << " | " << s.failed
         << " | " << report::F(s.job_seconds, 1) << " | " << s.commit << " |\n";
  }
  w.md << "\n";
}

void Summary(report::ReportWriter& w, ReportResult& result) {
  w.md << "## Claims\n\nEach claim quotes the paper and is tested as the text says: \"held\" "
          "needs the paper's direction and, where the paper says significant, a significant "
          "test; a claim of no significant difference also needs the direction and a test "
          "with power "
       << report::kPowerNeeded
       << " to find the paper's difference, else it is \"underpowered\".\n\n| claim | result "
          "|\n|---|---|\n";
  for (const report::Claim& c : w.claims) {
    ++result.claims_total;
    switch (c.verdict) {
      case Verdict::kHeld:
        ++result.claims_held;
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
    w.md << "| " << c.text << " | " << report::VerdictText(c.verdict) << " |\n";
  }
  w.md << "\n" << ClaimsLine(result) << "\n";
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
  for (const auto& path : o.stores) {
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such results store");
    stores.push_back(report::LoadStore(path));
  }
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw Error(o.out_dir + ": cannot create the report folder: " + ec.message());
  report::ReportWriter w(o.out_dir);
  Header(stores, o.title_note, w);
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
  ReportResult result;
  // figures: the embedded script, run with Debian's python3
  const std::string script = o.out_dir + "/plot_report.py";
  {
    std::ofstream f(script);
    f << kPlotScript;
  }
  if (o.figures) {
    const std::string command =
        o.python + " " + script + " " + o.out_dir + " > " + o.out_dir + "/figures.log 2>&1";
    const int rc = std::system(command.c_str());
    std::ifstream log(o.out_dir + "/figures.log");
    for (std::string line; std::getline(log, line);)
      if (line.size() > 4 && line.substr(line.size() - 4) == ".png") result.figures.push_back(line);
    if (rc != 0) {
      result.figures_skipped = true;
      result.figures_note = "figures were skipped: " + o.python +
                            " with matplotlib is not available (see figures.log)";
    }
  } else {
    result.figures_skipped = true;
    result.figures_note = "figures were skipped (--no-figures)";
  }
  w.md << "## Figures\n\n";
  if (result.figures_skipped)
    w.md << result.figures_note
         << ". The tables above are complete; the data of every figure is in `data/`.\n\n";
  for (const auto& f : result.figures) {
    const std::string rel = std::filesystem::path(f).lexically_relative(o.out_dir).string();
    w.md << "![" << rel << "](" << rel << ")\n\n";
    for (const auto& c : w.captions)
      if (c.figure == rel) w.md << "*" << c.text << "*\n\n";
  }
  Summary(w, result);
  result.report_path = o.out_dir + "/report.md";
  std::ofstream f(result.report_path);
  if (!f) throw Error(result.report_path + ": cannot write");
  f << w.md.str();
  return result;
}

}  // namespace ltt
