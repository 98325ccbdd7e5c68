// ltt run: an experiment file's plan, on all cores, into a results store that resumes.
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "domain_option.h"
#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"
#include "ltt/run/runner.h"
#include "progress.h"

namespace ltt::cli {
namespace {

struct RunCliOptions {
  std::string experiment, scale, store, shard = "0/1";
  std::vector<std::string> overrides;
  std::string domain;
  int jobs = 0;
  bool dry_run = false;
};

const char* KindName(JobKind k) {
  return k == JobKind::kActing    ? "acting"
         : k == JobKind::kSelect  ? "select"
         : k == JobKind::kTeacher ? "teacher"
                                  : "trial";
}

void RunRun(const RunCliOptions& o) {
  std::vector<std::string> overrides = o.overrides;
  // --domain is the override experiment.domain, said the way the other commands say it
  if (!o.domain.empty()) overrides.push_back("experiment.domain=\"" + o.domain + "\"");
  const ExperimentConfig config = LoadExperiment(o.experiment, o.scale, overrides);
  // a bad given policy is the experiment's error: say so before a store holds failed trials
  for (const ActingBlock& a : config.acting) {
    if (a.file.empty()) continue;
    try {
      ParsePolicy(a.file_text, a.file, {}, FileDomains());
    } catch (const Error& e) {
      throw Error(o.experiment + ": [[acting]] " + a.name + ": " + e.what());
    }
  }
  const Shard shard = Shard::Parse(o.shard);
  const std::vector<Job> plan = PlanJobs(config, shard);
  std::string store = o.store;
  if (store.empty()) store = config.name + (config.scale.empty() ? "" : "-" + config.scale) + ".db";
  if (o.dry_run) {
    fmt::print("experiment {} (scale {}), config {}, {} jobs{}\n", config.name,
               config.scale.empty() ? "none" : config.scale, config.hash, plan.size(),
               shard.count > 1 ? fmt::format(" in shard {}/{}", shard.index, shard.count) : "");
    for (const Job& j : plan)
      fmt::print("  {:<8} {:<32} #{:<4} seed {}\n", KindName(j.kind), j.arm, j.trial, j.seed);
    return;
  }
  // the store is written: it must be none of the files the experiment reads
  std::vector<NamedFile> inputs = {{o.experiment, "experiment file"}};
  for (const ActingBlock& a : config.acting)
    if (!a.file.empty())
      inputs.push_back(
          {(std::filesystem::path(o.experiment).parent_path() / a.file).string(), "acting policy"});
  CheckNotSameFile(store, "store", inputs);
  RunOptions options;
  options.store_path = store;
  options.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.shard = shard;
  options.ltt_version = LTT_VERSION;
  options.git_commit = LTT_GIT_COMMIT;
  Progress progress("run " + config.name, 1);
  std::unique_ptr<Progress> bar;
  options.progress = [&](int done, int total, const TrialRecord& last) {
    if (!bar) bar = std::make_unique<Progress>("run " + config.name, total);
    bar->Update(done, JobHeadline(last));
  };
  const RunSummary s = RunExperiment(config, options);
  bar.reset();
  fmt::print(
      "{}: {} jobs planned, {} already stored, {} run ({} failed) in {:.1f} s with {} threads -> "
      "{}\n",
      config.name, s.planned, s.skipped, s.ran, s.failed, s.seconds, options.jobs, store);
  for (const std::string& e : s.errors) fmt::print(stderr, "failed: {}\n", e);
  if (s.failed > 0)
    throw Error(fmt::format("{} of {} jobs failed (stored as failed; run again to retry them)",
                            s.failed, s.ran));
}

}  // namespace

void AddRun(CLI::App& app) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Run an experiment file into a results store (resumes)");
  cmd->add_option("experiment", o->experiment, "Experiment file (TOML)")->required();
  cmd->add_option("overrides", o->overrides,
                  "key=value overrides, e.g. experiment.trials=5 protocol.episodes=200");
  AddDomainOption(cmd, o->domain)
      ->description("Run the experiment on this domain (the override experiment.domain=NAME)");
  cmd->add_option("--scale", o->scale, "Apply the experiment's [scale.NAME] overrides");
  cmd->add_option("--jobs,-j", o->jobs, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--store", o->store, "Results store (default: NAME[-SCALE].db)");
  cmd->add_option("--shard", o->shard,
                  "Run only shard i of N (i/N); merge the stores with ltt merge")
      ->capture_default_str();
  cmd->add_flag("--dry-run", o->dry_run, "Print the plan (jobs and seeds) and stop");
  cmd->callback([o] { RunRun(*o); });
}

}  // namespace ltt::cli
