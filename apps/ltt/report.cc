// ltt report: the paper's tables and figures from results stores;
// ltt reproduce: run the paper's four experiments in order (resuming) and write the report.
#include "report/report.h"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "ltt/core/error.h"
#include "ltt/run/runner.h"
#include "progress.h"

namespace ltt::cli {
namespace {

struct ReportCliOptions {
  std::vector<std::string> stores;
  std::string out = "report";
  std::string python = "/usr/bin/python3";
  bool no_figures = false;
};

void PrintResult(const ReportResult& r) {
  fmt::print("report written to {}\n", r.report_path);
  if (r.paper) fmt::print("{}\n", ClaimsLine(r));  // claims belong to the paper's experiments
  if (r.figures_unavailable)                       // loudly: the report lacks its figures
    fmt::print(stderr, "ltt: warning: {}; report.md has the tables only\n", r.figures_note);
  if (r.figures_skipped)
    fmt::print("{}\n", r.figures_note);
  else
    fmt::print("{} figures written\n", r.figures.size());
}

// The experiments folder: given, or beside the working directory, or of the source tree
// this binary was built in (it lives in build/apps/ltt).
std::string FindExperiments(const std::string& given) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!given.empty()) {
    if (!fs::is_directory(given, ec)) throw Error("--experiments " + given + ": no such folder");
    return given;
  }
  if (fs::is_regular_file("experiments/teachers.toml", ec)) return "experiments";
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path candidate = exe.parent_path() / ".." / ".." / ".." / "experiments";
    if (fs::is_regular_file(candidate / "teachers.toml", ec))
      return fs::weakly_canonical(candidate).string();
  }
  throw Error(
      "cannot find the experiments folder (run from the repository, or pass --experiments DIR)");
}

struct ReproduceOptions {
  std::string scale = "quick", out, experiments, python = "/usr/bin/python3";
  int jobs = 0;
  bool no_figures = false;
};

void RunReproduce(const ReproduceOptions& o) {
  const std::string dir = FindExperiments(o.experiments);
  const std::string out = o.out.empty() ? "reproduction-" + o.scale : o.out;
  std::error_code ec;
  std::filesystem::create_directories(out + "/stores", ec);
  if (ec) throw Error(out + "/stores: cannot create the folder: " + ec.message());
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string scale = o.scale == "full" ? "" : o.scale;
  std::vector<std::string> stores;
  std::string note = fmt::format(
      "Command: `ltt reproduce --scale {}` with {} threads. Wall time per experiment (this run):",
      o.scale, jobs);
  const auto start = std::chrono::steady_clock::now();
  // in dependency order: teachers first (their table), then the experiments that use them
  for (const std::string name :
       {"teachers", "advice-quality", "teacher-selection", "advice-distribution"}) {
    const ExperimentConfig config = LoadExperiment(dir + "/" + name + ".toml", scale);
    RunOptions options;
    options.store_path = out + "/stores/" + name + ".db";
    options.jobs = jobs;
    options.ltt_version = LTT_VERSION;
    options.git_commit = LTT_GIT_COMMIT;
    std::unique_ptr<Progress> bar;
    options.progress = [&](int done, int total, const TrialRecord& last) {
      if (!bar) bar = std::make_unique<Progress>(name, total);
      bar->Update(done, JobHeadline(last));
    };
    const RunSummary s = RunExperiment(config, options);
    bar.reset();
    fmt::print("{:<20} {:>4} jobs ({} already stored, {} failed) in {:.1f} s\n", name, s.planned,
               s.skipped, s.failed, s.seconds);
    for (const auto& e : s.errors) fmt::print(stderr, "failed: {}\n", e);
    note += fmt::format(" {} {:.0f} s;", name, s.seconds);
    stores.push_back(options.store_path);
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  note +=
      fmt::format(" total {:.0f} s ({:.1f} min). Commit {}.", total, total / 60, LTT_GIT_COMMIT);
  ReportOptions r;
  r.stores = stores;
  r.out_dir = out;
  r.python = o.python;
  r.figures = !o.no_figures;
  r.title_note = note;
  PrintResult(WriteReport(r));
}

}  // namespace

void AddReport(CLI::App& app) {
  auto o = std::make_shared<ReportCliOptions>();
  CLI::App* cmd =
      app.add_subcommand("report", "Write report.md (tables, claims, figures) from results stores");
  cmd->add_option("stores", o->stores,
                  "Results stores: of the paper's experiments (tables, claims) or any other "
                  "(statistics and figures per panel)")
      ->required();
  cmd->add_option("--out", o->out, "Report folder")->capture_default_str();
  cmd->add_option("--python", o->python, "python3 with matplotlib, for the figures")
      ->capture_default_str();
  cmd->add_flag("--no-figures", o->no_figures, "Tables only");
  cmd->callback([o] {
    ReportOptions r;
    r.stores = o->stores;
    r.out_dir = o->out;
    r.python = o->python;
    r.figures = !o->no_figures;
    PrintResult(WriteReport(r));
  });

  auto p = std::make_shared<ReproduceOptions>();
  CLI::App* rep = app.add_subcommand(
      "reproduce", "Run the paper's four experiments (resuming) and write the report");
  rep->add_option("--scale", p->scale,
                  "quick (minutes), full (the paper's sizes) or tiny (a smoke test)")
      ->check(CLI::IsMember({"tiny", "quick", "full"}))
      ->capture_default_str();
  rep->add_option("--out", p->out, "Output folder (default: reproduction-SCALE)");
  rep->add_option("--jobs,-j", p->jobs, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  rep->add_option("--experiments", p->experiments,
                  "Folder of the experiment files (default: found beside the build)");
  rep->add_option("--python", p->python, "python3 with matplotlib, for the figures")
      ->capture_default_str();
  rep->add_flag("--no-figures", p->no_figures, "Tables only");
  rep->callback([p] { RunReproduce(*p); });
}

}  // namespace ltt::cli
