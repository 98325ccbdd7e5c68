// Runs an experiment's plan across the ranks of an MPI job (the ltt-mpi executable; only it
// links MPI). Rank 0 owns the store: it plans, skips finished jobs and, stage by stage,
// hands jobs one at a time to whichever worker rank is idle, storing each output as it comes
// back, exactly as RunExperiment does. Workers never touch the store: a job message carries
// the texts of the job's inputs. Jobs are pure functions of (config, job), so the store ends
// up as `ltt run` would fill it (up to TrialRecord::seconds) for any number of ranks. With
// one rank, rank 0 runs the jobs itself.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "ltt/run/experiment_config.h"
#include "ltt/run/runner.h"

namespace ltt {

// Every rank loads the experiment itself (the file must be on a file system all nodes share)
// and checks that it resolved the same config as rank 0, whose hash rank 0 broadcasts.
// Collective: when any rank fails to load or differs, every rank throws ltt::Error, with a
// message that names the rank and says what went wrong (meant to be printed by rank 0).
ExperimentConfig LoadExperimentOnAllRanks(MPI_Comm comm, const std::string& path,
                                          const std::string& scale,
                                          const std::vector<std::string>& overrides);

// Collective. `options.jobs` and `options.progress` are not used (a rank runs one job at a
// time), and `options.shard` must be the whole plan (0/1). Returns the run's summary on rank 0 and
// an empty one on the others. A failure before the first job is handed out (e.g. the store cannot
// be opened) throws ltt::Error on every rank; a failure later (a store write, a malformed message)
// prints one line on the failing rank and calls MPI_Abort, since busy workers cannot be stopped
// otherwise.
RunSummary RunExperimentMpi(MPI_Comm comm, const ExperimentConfig& config,
                            const RunOptions& options);

}  // namespace ltt
