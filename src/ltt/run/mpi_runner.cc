#include "ltt/run/mpi_runner.h"

#include <fmt/core.h>

#include <chrono>
#include <deque>
#include <map>
#include <optional>

#include "ltt/core/error.h"
#include "ltt/run/job_cost.h"
#include "ltt/run/job_runner.h"
#include "ltt/run/job_wire.h"
#include "ltt/run/mpi_transport.h"
#include "ltt/run/runner.h"
#include "ltt/store/result_store.h"

namespace ltt {
namespace {

// Tags of the scheduling protocol. A worker's output doubles as its request for the next job.
constexpr int kTagJob = 1;       // rank 0 -> worker: a JobMessage
constexpr int kTagFinished = 2;  // rank 0 -> worker: no more jobs, return
constexpr int kTagOutput = 3;    // worker -> rank 0: a JobOutput

// Rank 0's outcome of a step only it performs, shared so that every rank stops together
// instead of leaving the others waiting in a collective that never comes.
void ShareOutcome(MPI_Comm comm, std::string rank0_error) {
  mpi::BroadcastString(comm, rank0_error);
  if (!rank0_error.empty()) throw Error(rank0_error);
}

// Rank 0: hands out the jobs of each stage and stores what comes back.
class Coordinator {
 public:
  Coordinator(MPI_Comm comm, const ExperimentConfig& config, const std::vector<Job>& plan,
              ResultStore& store, RunSummary& summary)
      : comm_(comm),
        size_(mpi::Size(comm)),
        config_(config),
        plan_(plan),
        store_(store),
        summary_(summary),
        assigned_(static_cast<std::size_t>(size_)) {
    for (int w = 1; w < size_; ++w) idle_.push_back(w);
  }

  void RunStage(const std::vector<std::size_t>& jobs) {
    // what earlier stages produced (this run or a previous one), as RunExperiment reads it
    artifacts_.clear();
    for (const std::string& name : store_.ArtifactNames())
      artifacts_[name] = *store_.GetArtifact(name);
    if (size_ == 1) {  // no one to hand jobs to
      for (std::size_t index : jobs)
        Store(plan_[index], RunJob(config_, plan_[index], JobFor(index).inputs));
      return;
    }
    std::size_t next = 0;
    int busy = 0;
    for (;;) {
      for (; next < jobs.size() && !idle_.empty(); ++next, ++busy) {
        const int worker = idle_.front();
        idle_.pop_front();
        assigned_[static_cast<std::size_t>(worker)] = jobs[next];
        mpi::SendBytes(comm_, EncodeJobMessage(JobFor(jobs[next])), worker, kTagJob);
      }
      if (busy == 0) return;  // every job handed out and back: the next stage may read them
      mpi::Message m = mpi::Receive(comm_, MPI_ANY_SOURCE);
      if (m.tag != kTagOutput)
        throw Error(fmt::format("rank {} sent unexpected tag {}", m.source, m.tag));
      --busy;
      idle_.push_back(m.source);
      const Job& job = plan_[*assigned_[static_cast<std::size_t>(m.source)]];
      JobOutput out = DecodeJobOutput(m.bytes);
      if (out.record.arm != job.arm || out.record.trial != job.trial)
        throw Error(fmt::format("rank {} returned {} #{} for job {} #{}", m.source, out.record.arm,
                                out.record.trial, job.arm, job.trial));
      Store(job, out);
    }
  }

  void Finish() {
    for (int worker : idle_) mpi::SendBytes(comm_, "", worker, kTagFinished);
  }

 private:
  JobMessage JobFor(std::size_t index) const {
    const Job& job = plan_[index];
    JobMessage m{index, job.arm, job.trial, {}};
    // a missing input is left out: RunJob then fails the job with the same record as in
    // `ltt run`, where the input is missing from its artifact map too
    for (const std::string& name : JobInputs(config_, job))
      if (auto it = artifacts_.find(name); it != artifacts_.end()) m.inputs.insert(*it);
    return m;
  }

  void Store(const Job& job, const JobOutput& out) {
    // the artifact first: a crash between the two writes only redoes this job
    if (!out.record.failed && !out.artifact_name.empty())
      store_.PutArtifact(out.artifact_name, out.artifact_text);
    store_.Put(out.record);
    ++summary_.ran;
    if (out.record.failed) {
      ++summary_.failed;
      summary_.errors.push_back(job.arm + " #" + std::to_string(job.trial) + ": " +
                                out.record.error);
    }
  }

  MPI_Comm comm_;
  int size_;
  const ExperimentConfig& config_;
  const std::vector<Job>& plan_;
  ResultStore& store_;
  RunSummary& summary_;
  std::map<std::string, std::string> artifacts_;
  std::deque<int> idle_;                              // workers waiting for a job
  std::vector<std::optional<std::size_t>> assigned_;  // by rank: the plan index it runs
};

// A worker rank: runs what rank 0 sends until told to stop.
void Serve(MPI_Comm comm, const ExperimentConfig& config, const std::vector<Job>& plan) {
  for (;;) {
    const mpi::Message m = mpi::Receive(comm, 0);
    if (m.tag == kTagFinished) return;
    if (m.tag != kTagJob) throw Error(fmt::format("unexpected tag {} from rank 0", m.tag));
    const JobMessage job = DecodeJobMessage(m.bytes);
    if (job.index >= plan.size() || plan[job.index].arm != job.arm ||
        plan[job.index].trial != job.trial)
      throw Error(fmt::format("job {} ({} #{}) is not in this rank's plan of {} jobs", job.index,
                              job.arm, job.trial, plan.size()));
    mpi::SendBytes(comm, EncodeJobOutput(RunJob(config, plan[job.index], job.inputs)), 0,
                   kTagOutput);
  }
}

}  // namespace

ExperimentConfig LoadExperimentOnAllRanks(MPI_Comm comm, const std::string& path,
                                          const std::string& scale,
                                          const std::vector<std::string>& overrides) {
  const int rank = mpi::Rank(comm), size = mpi::Size(comm);
  std::optional<ExperimentConfig> config;
  std::string error;
  try {
    config = LoadExperiment(path, scale, overrides);
  } catch (const std::exception& e) {
    error = e.what();
  }
  ShareOutcome(comm, rank == 0 ? error : "");
  std::string hash = rank == 0 ? config->hash : "";
  mpi::BroadcastString(comm, hash);
  const int mine = config && config->hash == hash ? size : rank;
  int first_bad = size;
  MPI_Allreduce(&mine, &first_bad, 1, MPI_INT, MPI_MIN, comm);
  if (first_bad == size) return std::move(*config);
  // rank 0 reports the first rank that differs, in that rank's words
  std::string detail =
      config ? fmt::format(
                   "it resolved config {} where rank 0 has {}; is {} on a file system "
                   "all nodes share, with the same contents?",
                   config->hash, hash, path)
             : error;
  if (rank == first_bad) mpi::SendBytes(comm, detail, 0, 0);
  if (rank == 0) detail = mpi::Receive(comm, first_bad).bytes;
  throw Error(fmt::format("rank {} cannot run this experiment: {}", first_bad, detail));
}

RunSummary RunExperimentMpi(MPI_Comm comm, const ExperimentConfig& config,
                            const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // the ranks of one job share the whole plan; shards are for separate `ltt run`s
  if (options.shard.count != 1) throw Error("ltt-mpi runs whole plans, not shards");
  const int rank = mpi::Rank(comm);
  const std::vector<Job> plan = PlanJobs(config, options.shard);
  RunSummary summary;
  std::optional<ResultStore> store;
  std::vector<std::size_t> todo[kStages];  // plan indices of what is not stored yet, by stage
  std::string error;
  if (rank == 0) {
    try {
      store.emplace(OpenRunStore(config, options));
      summary.planned = static_cast<int>(plan.size());
      for (std::size_t i = 0; i < plan.size(); ++i) {
        if (store->Has(plan[i].arm, plan[i].trial)) {
          ++summary.skipped;
        } else {
          todo[static_cast<int>(plan[i].kind)].push_back(i);
        }
      }
      for (auto& stage : todo) CostliestFirst(config, plan, stage);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  ShareOutcome(comm, error);
  try {
    if (rank != 0) {
      Serve(comm, config, plan);
      return {};
    }
    Coordinator coordinator(comm, config, plan, *store, summary);
    for (const auto& stage : todo)
      coordinator.RunStage(stage);  // in order: later ones read earlier artifacts
    coordinator.Finish();
  } catch (const std::exception& e) {
    mpi::Abort(comm, rank == 0 ? e.what() : fmt::format("rank {}: {}", rank, e.what()));
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ltt
