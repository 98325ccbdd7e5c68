// The messages of the MPI driver (ltt-mpi): a job handed to a worker rank, and the job's
// output sent back. Workers never open the store, so a job message carries the texts of the
// job's input artifacts. Encoded as CBOR, which is binary-safe for any artifact text; every
// double travels as its 64-bit pattern, so records arrive bit for bit as RunJob made them.
// No MPI here: these are plain bytes, testable without an MPI job.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "ltt/run/job_runner.h"

namespace ltt {

struct JobMessage {
  std::size_t index = 0;  // into PlanJobs(config, shard), which every rank computes itself
  std::string arm;        // the job's arm and trial, so a worker can tell that its plan agrees
  int trial = 0;
  std::map<std::string, std::string> inputs;  // artifact name -> text, for JobInputs
};

std::string EncodeJobMessage(const JobMessage& message);
JobMessage DecodeJobMessage(const std::string& bytes);  // throws ltt::Error when malformed

std::string EncodeJobOutput(const JobOutput& output);
JobOutput DecodeJobOutput(const std::string& bytes);  // throws ltt::Error when malformed

}  // namespace ltt
