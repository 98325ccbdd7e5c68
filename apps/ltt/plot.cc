// ltt plot: the figures of any experiment (results stores of `ltt run`) or of learning-curve
// files (`ltt train --curve`). The data and every statistic come from ltt_report's plot data
// (ltt's stats library); the compiled-in figure script, the same one `ltt report` runs, draws.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "report/figure_script.h"
#include "report/plot_data.h"

namespace ltt::cli {
namespace {

struct PlotOptions {
  std::vector<std::string> inputs, formats;
  std::string out = "plots";
  std::string python = "/usr/bin/python3";
};

// "png", "pdf,svg": each a format the script can write.
CLI::Validator FigureFormats() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::stringstream parts(text);
        for (std::string f; std::getline(parts, f, ',');)
          if (f != "png" && f != "pdf" && f != "svg")
            return "'" + (f.size() > 40 ? f.substr(0, 40) + "…" : f) +
                   "' is not a figure format: expected png, pdf or svg (or a comma list of them)";
        if (text.empty() || text.back() == ',') return "an empty figure format in '" + text + "'";
        return "";
      },
      "png|pdf|svg");
}

enum class InputKind { kStore, kCurve };

InputKind Classify(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such file");
  if (!fs::is_regular_file(path, ec))
    throw Error(path + ": not a regular file (expected a results store or a learning-curve CSV)");
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  if (in.gcount() == sizeof head &&
      std::string(head, sizeof head) == std::string("SQLite format 3\0", 16))
    return InputKind::kStore;
  if (report::LooksLikeCurveFile(path)) return InputKind::kCurve;
  throw Error(path +
              ": neither a results store (the SQLite file ltt run writes) nor a learning-curve "
              "CSV (episodes,mean_score,sd_score, as ltt train --curve writes)");
}

void RunPlot(const PlotOptions& o) {
  std::string formats;
  for (const auto& f : o.formats.empty() ? std::vector<std::string>{"png"} : o.formats)
    formats += (formats.empty() ? "" : ",") + f;
  // every input is read and checked before anything is written
  std::vector<report::StoreData> stores;
  std::vector<report::PlotStats> stats;
  std::vector<report::CurveFile> curves;
  std::vector<NamedFile> inputs;
  for (const auto& path : o.inputs) {
    inputs.push_back({path, "input"});
    if (Classify(path) == InputKind::kCurve) {
      curves.push_back(report::ReadCurveFile(path));
      continue;
    }
    stores.push_back(report::LoadStore(path));
    stats.push_back(report::ComputePlotStats(path));
    if (stats.back().score.panels.empty())
      throw Error(path + ": no student trials to plot (the store has only " +
                  (stores.back().arms.empty() ? "failed jobs" : "acting policies or teachers") +
                  ")");
  }
  // before anything is written: an input may sit in the folder under a name plot writes
  for (const auto& [name, what] :
       {std::pair{"figures.md", "figure index"}, std::pair{"data/plot_report.py", "figure script"},
        std::pair{"data/figures.log", "figure log"}})
    CheckNotSameFile(o.out + "/" + name, what, inputs);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the folder: " + ec.message());
  report::ReportWriter w(o.out, inputs);
  report::PlotData data(w);
  std::vector<report::PlotPanel> panels;
  for (std::size_t i = 0; i < stores.size(); ++i)
    for (auto& p : data.AddStore(stores[i], stats[i])) panels.push_back(std::move(p));
  if (!curves.empty()) panels.push_back(data.AddCurveFiles(curves));
  w.WriteData();
  const std::string script = o.out + "/data/plot_report.py";
  w.Write(script, report::PlotScriptText(), "figure script");
  const std::string log = o.out + "/data/figures.log";
  CheckNotSameFile(log, "figure log", inputs);
  // the script writes no figure over an input (--keep); "--": an output folder whose name
  // begins with "-" is still the folder, not an option
  std::vector<std::string> args = {"--format", formats, "--figures", o.out};
  for (const auto& path : o.inputs) args.insert(args.end(), {"--keep", path});
  args.insert(args.end(), {"--", o.out});
  const report::FigureRun run = report::RunFigureScript(o.python, script, args, log);
  if (run.outcome != report::FigureRun::Outcome::kDone)
    throw Error(log + ": no figures: " + run.detail +
                (run.outcome == report::FigureRun::Outcome::kUnavailable
                     ? " (python3 with matplotlib draws them; the data is in " + o.out + "/data)"
                     : std::string()));
  // a caption per figure, in one Markdown page beside them
  std::string md = "# Figures\n\n";
  for (const auto& p : panels)
    for (std::size_t k = 0; k < p.kinds.size(); ++k)
      for (const auto& f : {std::string("png"), std::string("svg"), std::string("pdf")})
        if (formats.find(f) != std::string::npos) {
          const std::string name = p.kinds[k] + "_" + p.stem + "." + f;
          md += (f == "pdf" ? "[" + name + "](" + name + ")" : "![" + name + "](" + name + ")") +
                "\n\n*" + p.captions[k] + "*\n\n";
          break;
        }
  w.Write(o.out + "/figures.md", md, "figure index");
  for (const auto& f : run.written) fmt::print("{}\n", f);
  fmt::print("{} figure files written to {} (captions in {}/figures.md)\n", run.written.size(),
             o.out, o.out);
}

}  // namespace

void AddPlot(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Figures of results stores or learning-curve CSVs (curves, budget, IQM, ...)");
  cmd->add_option("inputs", o->inputs,
                  "Results stores (ltt run) and/or learning-curve CSVs (ltt train --curve)")
      ->required();
  cmd->add_option("--out", o->out, "Folder for the figures (data in OUT/data)")
      ->capture_default_str();
  cmd->add_option("--format", o->formats,
                  "png, pdf or svg; repeatable or a comma list (default png)")
      ->check(FigureFormats());
  cmd->add_option("--python", o->python, "python3 with matplotlib, to draw")->capture_default_str();
  cmd->callback([o] { RunPlot(*o); });
}

}  // namespace ltt::cli
