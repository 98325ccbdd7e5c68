// Where the student goes: a gridworld seen through a decorator that counts the cell of every
// decision (every Step) in the episodes it is told to count. A teaching trial runs its
// training episodes and its greedy evaluation games in one environment; the study counts
// only the training episodes, which it recognises by their seeds (an evaluation game would
// be counted only if its 64-bit seed equalled a training episode's).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>

#include "ltt/domains/gridworld/advice_map_teacher.h"
#include "ltt/domains/gridworld/gridworld_environment.h"

namespace ltt {

class VisitCountingEnvironment final : public Environment {
 public:
  explicit VisitCountingEnvironment(GridworldEnvironment& env) : env_(env) {}

  // Count the episodes reset with one of these seeds (all episodes when never called).
  void CountOnlySeeds(std::unordered_set<std::uint64_t> seeds) {
    only_ = std::move(seeds);
    filter_ = true;
  }

  int ViewIndex(const std::string& name) const override { return env_.ViewIndex(name); }
  int ViewSize(int view) const override { return env_.ViewSize(view); }
  void Reset(std::uint64_t episode_seed) override {
    env_.Reset(episode_seed);
    counting_ = !filter_ || only_.count(episode_seed) > 0;
  }
  bool terminal() const override { return env_.terminal(); }
  void Observe(int view, Observation& out) override { env_.Observe(view, out); }
  double Step(int action_id) override {
    if (counting_) ++visits_[static_cast<std::size_t>(CellIndex(env_.cell()))];
    return env_.Step(action_id);
  }
  double episode_return() const override { return env_.episode_return(); }
  int episode_steps() const override { return env_.episode_steps(); }
  // the rest of the environment passes through unchanged (a loaded state starts an episode
  // like Reset, so it is counted by the same rule)
  bool truncated() const override { return env_.truncated(); }
  std::string DescribeState() const override { return env_.DescribeState(); }
  std::string FeatureName(int view, int i) const override { return env_.FeatureName(view, i); }
  std::string SaveState() const override { return env_.SaveState(); }
  void LoadState(std::string_view text, std::uint64_t episode_seed) override {
    env_.LoadState(text, episode_seed);
    counting_ = !filter_ || only_.count(episode_seed) > 0;
  }

  const AdviceCounts& visits() const { return visits_; }

 private:
  GridworldEnvironment& env_;
  std::unordered_set<std::uint64_t> only_;
  bool filter_ = false, counting_ = true;
  AdviceCounts visits_{};
};

}  // namespace ltt
