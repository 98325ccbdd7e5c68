#include "ltt/run/runner.h"

#include <atomic>
#include <chrono>
#include <ctime>
#include <map>
#include <mutex>
#include <thread>

#include "ltt/core/error.h"
#include "ltt/run/job_cost.h"
#include "ltt/run/job_runner.h"
#include "ltt/store/result_store.h"

namespace ltt {
namespace {

std::string Now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

ResultStore OpenRunStore(const ExperimentConfig& config, const RunOptions& options) {
  Manifest manifest;
  manifest.config_text = config.resolved_text;
  manifest.config_hash = config.hash;
  manifest.ltt_version = options.ltt_version;
  manifest.git_commit = options.git_commit;
  manifest.created_at = Now();
  manifest.shard_index = options.shard.index;
  manifest.shard_count = options.shard.count;
  return ResultStore::Open(options.store_path, manifest);
}

RunSummary RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.jobs < 1) throw Error("--jobs " + std::to_string(options.jobs) + ": expected >= 1");
  ResultStore store = OpenRunStore(config, options);

  const std::vector<Job> plan = PlanJobs(config, options.shard);
  RunSummary summary;
  summary.planned = static_cast<int>(plan.size());
  // Every shard runs the prerequisite jobs (its trials need their artifacts), but only shard 0
  // stores their records: each shard's copy would differ in `seconds`, and merging refuses
  // records that differ. The other shards skip a prerequisite whose artifact is stored.
  const bool store_prerequisites = options.shard.index == 0;
  auto stored = [&](const Job& job) {
    if (job.kind == JobKind::kTrial || store_prerequisites) return store.Has(job.arm, job.trial);
    const std::size_t b = static_cast<std::size_t>(job.block);
    const std::string artifact =
        job.kind == JobKind::kActing   ? ActingArtifact(config.acting[b].name, job.trial)
        : job.kind == JobKind::kSelect ? SelectedActingArtifact(config.acting[b].name)
                                       : TeacherArtifact(config.teachers[b].name);
    return store.GetArtifact(artifact).has_value();
  };
  std::vector<std::size_t> todo[kStages];  // plan indices, by stage
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (stored(plan[i])) {
      ++summary.skipped;
      continue;
    }
    todo[static_cast<int>(plan[i].kind)].push_back(i);
  }
  for (auto& stage : todo) CostliestFirst(config, plan, stage);
  int total = 0;
  for (const auto& stage : todo) total += static_cast<int>(stage.size());
  std::atomic<int> finished{0};
  std::mutex mutex;  // guards summary and the progress callback
  for (int stage = 0; stage < kStages; ++stage) {
    // what earlier stages produced (this run or a previous one), read-only during the stage
    std::map<std::string, std::string> artifacts;
    for (const std::string& name : store.ArtifactNames())
      artifacts[name] = *store.GetArtifact(name);
    const auto& jobs = todo[stage];
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;  // a store error stops the run (after the others finish)
    auto worker = [&] {
      try {
        for (std::size_t i = next++; i < jobs.size(); i = next++) {
          const Job& job = plan[jobs[i]];
          JobOutput out = RunJob(config, job, artifacts);
          // the artifact first: a crash between the two writes only redoes this job
          if (!out.record.failed && !out.artifact_name.empty())
            store.PutArtifact(out.artifact_name, out.artifact_text);
          if (job.kind == JobKind::kTrial || store_prerequisites) store.Put(out.record);
          std::lock_guard<std::mutex> lock(mutex);
          ++summary.ran;
          if (out.record.failed) {
            ++summary.failed;
            summary.errors.push_back(job.arm + " #" + std::to_string(job.trial) + ": " +
                                     out.record.error);
          }
          const int done = ++finished;
          if (options.progress) options.progress(done, total, out.record);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
      }
    };
    const int threads = std::min<int>(options.jobs, static_cast<int>(jobs.size()));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    if (!jobs.empty()) worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ltt
