// The plan of an experiment: every job, with its seed, in dependency order. Each job is a
// pure function of (config, job), so results do not depend on how many run at once, on
// which machine, or in which order within a stage.
//   stage 0  acting policies   arm "acting/<name>", trial = instance
//   stage 1  selections        arm "select/<name>", trial 0 ([[acting]] with select = "best")
//   stage 2  learned teachers  arm "teacher/<name>", trial 0
//   stage 3  student trials    arm "<arm name>", trial = index; seeds shared across arms
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ltt/run/experiment_config.h"

namespace ltt {

// The kind is also the job's stage.
enum class JobKind { kActing = 0, kSelect = 1, kTeacher = 2, kTrial = 3 };
constexpr int kStages = 4;

struct Job {
  JobKind kind;
  std::string arm;  // the store's arm name
  int trial = 0;    // trial index or instance
  std::uint64_t seed = 0;
  int block = 0;  // index into config.acting (acting, select) / teachers / arms
};

struct Shard {
  int index = 0, count = 1;
  static Shard Parse(const std::string& text);  // "i/N", 0 <= i < N
};

// Jobs of all stages; a shard keeps every prerequisite job (stages 0 to 2, which its
// trials need) and its share of the student trials (trial job k goes to shard k mod N).
std::vector<Job> PlanJobs(const ExperimentConfig& config, const Shard& shard = {});

std::string ActingArtifact(const std::string& name, int instance);  // "acting/<name>#<i>"
std::string SelectedActingArtifact(const std::string& name);        // "acting/<name>#best"
std::string TeacherArtifact(const std::string& name);               // "teacher/<name>"
// The seed of instance i of an [[acting]] (what its policy file records).
std::uint64_t ActingSeed(const ExperimentConfig& config, const ActingBlock& acting, int instance);
// Which acting instance a trial of an arm uses (0 when the block selects the best: which
// one that is is known only once the instances ran).
int ActingInstanceOf(const ExperimentConfig& config, const ArmBlock& arm, int trial);
// The artifact a user of [[acting]] `acting` reads: the selected policy for select = "best",
// else instance `instance`.
std::string ActingInput(const ExperimentConfig& config, const std::string& acting, int instance);

}  // namespace ltt
