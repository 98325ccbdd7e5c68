// The plan of an experiment: every job, with its seed, in dependency order. Each job is a
// pure function of (config, job), so results do not depend on how many run at once, on
// which machine, or in which order within a stage.
//   stage 0  acting policies   arm "acting/<name>", trial = instance
//   stage 1  learned teachers  arm "teacher/<name>", trial 0
//   stage 2  student trials    arm "<arm name>", trial = index; seeds shared across arms
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ltt/run/experiment_config.h"

namespace ltt {

enum class JobKind { kActing = 0, kTeacher = 1, kTrial = 2 };

struct Job {
  JobKind kind;
  std::string arm;  // the store's arm name
  int trial = 0;    // trial index or instance
  std::uint64_t seed = 0;
  int block = 0;  // index into config.acting / teachers / arms
};

struct Shard {
  int index = 0, count = 1;
  static Shard Parse(const std::string& text);  // "i/N", 0 <= i < N
};

// Jobs of all stages; a shard keeps every prerequisite job (stages 0 and 1, which its
// trials need) and its share of the student trials (trial job k goes to shard k mod N).
std::vector<Job> PlanJobs(const ExperimentConfig& config, const Shard& shard = {});

std::string ActingArtifact(const std::string& name, int instance);  // "acting/<name>#<i>"
std::string TeacherArtifact(const std::string& name);               // "teacher/<name>"
// Which acting instance a trial of an arm uses.
int ActingInstance(const ExperimentConfig& config, const ArmBlock& arm, int trial);

}  // namespace ltt
