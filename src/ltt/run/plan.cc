#include "ltt/run/plan.h"

#include <charconv>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/core/fnv1a.h"
#include "ltt/core/rng.h"

namespace ltt {
namespace {

std::uint64_t NameKey(const std::string& name) { return Fnv1a64LegacyBasis(name); }

}  // namespace

Shard Shard::Parse(const std::string& text) {
  // digits only on both sides: strtol would also take "/2" as 0/2, " 1/2", "+1/2" and overflow
  auto number = [](std::string_view part, int& out) {
    const char* end = part.data() + part.size();
    const auto [ptr, ec] = std::from_chars(part.data(), end, out);
    return !part.empty() && part[0] != '-' && ec == std::errc() && ptr == end;
  };
  const auto slash = text.find('/');
  Shard s;
  const bool ok = slash != std::string::npos &&
                  number(std::string_view(text).substr(0, slash), s.index) &&
                  number(std::string_view(text).substr(slash + 1), s.count);
  if (!ok || s.count < 1 || s.index < 0 || s.index >= s.count)
    throw Error("--shard '" + text + "': expected i/N with 0 <= i < N (e.g. 0/4)");
  return s;
}

std::string ActingArtifact(const std::string& name, int instance) {
  return "acting/" + name + "#" + std::to_string(instance);
}
std::string SelectedActingArtifact(const std::string& name) { return "acting/" + name + "#best"; }
std::string TeacherArtifact(const std::string& name) { return "teacher/" + name; }

std::uint64_t ActingSeed(const ExperimentConfig& c, const ActingBlock& a, int instance) {
  return DeriveSeed(c.seed ^ NameKey(a.name), static_cast<std::uint64_t>(instance), 32);
}

std::string ActingInput(const ExperimentConfig& c, const std::string& acting, int instance) {
  const ActingBlock* a = c.FindActing(acting);
  if (a && a->select == "best") return SelectedActingArtifact(acting);
  return ActingArtifact(acting, instance);
}

int ActingInstanceOf(const ExperimentConfig& config, const ArmBlock& arm, int trial) {
  const ActingBlock* a = config.FindActing(arm.acting);
  if (!a || !arm.acting_per_trial) return 0;
  return trial % a->count;
}

std::vector<Job> PlanJobs(const ExperimentConfig& c, const Shard& shard) {
  std::vector<Job> jobs;
  for (std::size_t b = 0; b < c.acting.size(); ++b)
    for (int i = 0; i < c.acting[b].count; ++i)
      jobs.push_back({JobKind::kActing, "acting/" + c.acting[b].name, i,
                      ActingSeed(c, c.acting[b], i), static_cast<int>(b)});
  // picking the best instance draws nothing: its seed is only a label
  for (std::size_t b = 0; b < c.acting.size(); ++b)
    if (c.acting[b].select == "best")
      jobs.push_back({JobKind::kSelect, "select/" + c.acting[b].name, 0,
                      DeriveSeed(c.seed ^ NameKey(c.acting[b].name), 0, 34), static_cast<int>(b)});
  for (std::size_t b = 0; b < c.teachers.size(); ++b)
    jobs.push_back({JobKind::kTeacher, "teacher/" + c.teachers[b].name, 0,
                    DeriveSeed(c.seed ^ NameKey(c.teachers[b].name), 0, 33), static_cast<int>(b)});
  // trial seeds depend on the trial index only: every arm sees the same games (paired)
  int k = 0;
  for (int t = 0; t < c.trials; ++t)
    for (std::size_t b = 0; b < c.arms.size(); ++b, ++k)
      if (k % shard.count == shard.index)
        jobs.push_back({JobKind::kTrial, c.arms[b].name, t,
                        DeriveSeed(c.seed, static_cast<std::uint64_t>(t), 31),
                        static_cast<int>(b)});
  return jobs;
}

}  // namespace ltt
