// Running one job of the plan: an acting policy's training and evaluation, a learned
// teacher's training, or one student trial. The inputs a job needs from earlier stages
// (policy and teacher texts) are passed in; the output is a store record (and, for the
// first two stages, the artifact text that later stages read).
#pragma once

#include <functional>
#include <map>
#include <string>

#include "ltt/run/plan.h"
#include "ltt/store/records.h"

namespace ltt {

struct JobOutput {
  TrialRecord record;
  std::string artifact_name, artifact_text;  // empty for student trials
};

// `artifacts` maps artifact names to texts (from the store, or from earlier jobs).
// Failures inside the job's work come back as a failed record, never as an exception,
// so one diverging trial does not stop the others.
JobOutput RunJob(const ExperimentConfig& config, const Job& job,
                 const std::map<std::string, std::string>& artifacts);

// The artifacts a job reads (to check they exist before it starts).
std::vector<std::string> JobInputs(const ExperimentConfig& config, const Job& job);

}  // namespace ltt
