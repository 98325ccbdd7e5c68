// n environments of one domain stepped together, EnvPool-style: a fixed pool of worker
// threads, each stepping its own fixed slice of the environments, and every output written
// into buffers allocated once, so a step neither creates threads nor allocates. What Python's
// ltt.make_vec and `ltt bench vec-random` run.
//
// Seeds: environment i's episode k is seeded with EpisodeSeed(EnvSeed(seed, i), k), a function
// of (seed, i, k) only, so the results are the same for any number of threads, and a single
// environment whose root seed is EnvSeed(seed, i) plays environment i's episodes.
//
// Auto-reset, the "next step" convention of EnvPool and Gymnasium's vector environments: the
// step that ends an episode reports the last state's observation with terminated or truncated
// set and the finished episode's score and steps; the next Step ignores that environment's
// action, starts its next episode and reports the new episode's first observation with reward
// 0, neither flag set, score 0 and steps 0.
#pragma once

#include <cstdint>
#include <exception>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "ltt/core/rng.h"
#include "ltt/learn/domain.h"
#include "ltt/learn/observation.h"
#include "ltt/vec/round_sync.h"

namespace ltt {

// The seed of episode k of an environment whose root seed is `root`.
inline std::uint64_t EpisodeSeed(std::uint64_t root, std::uint64_t episode) {
  return DeriveSeed(root, episode, 21);
}
// The root seed of environment i of a vector environment seeded with `seed`.
inline std::uint64_t EnvSeed(std::uint64_t seed, std::uint64_t index) {
  return DeriveSeed(seed, index, 22);
}

// The most environments one vector environment holds, and threads it steps them on: each
// environment and its buffers take memory up front (10^9 Pac-Man environments asked for
// about 24 GB), so a size beyond these is an error naming the limit, not an allocation.
inline constexpr int kMaxVectorEnvironments = 4096;
inline constexpr int kMaxVectorThreads = 256;

// The view of `domain` with this name; throws ltt::Error naming the domain's views otherwise.
const ViewInfo& FindViewOrThrow(const Domain& domain, const std::string& view);

class VectorEnvironment {
 public:
  // Throws ltt::Error for a bad view, n < 1 or threads outside 1..n.
  VectorEnvironment(std::shared_ptr<const Domain> domain, const std::string& view, int n,
                    int threads, std::uint64_t seed);
  ~VectorEnvironment();
  VectorEnvironment(const VectorEnvironment&) = delete;
  VectorEnvironment& operator=(const VectorEnvironment&) = delete;

  // Every environment starts its episode 0 (as after construction).
  void Reset();
  // One decision of every environment: actions[i] is environment i's action id. Throws
  // ltt::Error naming the environment and its legal ids when one is not legal, before any
  // environment steps.
  void Step(std::span<const std::int64_t> actions);

  int size() const { return n_; }
  int threads() const { return threads_; }
  int num_features() const { return features_; }
  bool sparse() const { return sparse_; }
  int active_per_row() const { return active_per_row_; }  // sparse views; 0 for dense
  const Domain& domain() const { return *domain_; }
  const std::string& view() const { return view_; }
  Environment& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }

  // The outputs of the last Reset or Step, indexed [env][action id][feature] and [env].
  // Rows of actions that are not legal are 0; a sparse view's rows are one-hot, with the
  // indices of their ones in active() ([env][action id][k], -1 in rows not legal).
  std::span<float> obs() { return obs_; }
  std::span<std::int32_t> active() { return active_; }
  std::span<std::uint8_t> mask() { return mask_; }  // 1 where the action id is legal
  std::span<double> reward() { return reward_; }
  std::span<std::uint8_t> terminated() { return terminated_; }
  std::span<std::uint8_t> truncated() { return truncated_; }
  std::span<double> score() { return score_; }
  std::span<std::int32_t> steps() { return steps_; }
  std::span<std::int64_t> episode() { return episode_; }  // the episode number (from 0)

 private:
  void Work(int slice);                      // steps or resets the slice's environments
  void StepOne(int i, std::int64_t action);  // one environment, then its outputs
  void StartEpisode(int i);
  void WriteOutputs(int i);
  void Run(bool reset);  // every slice, the calling thread taking slice 0
  void WorkerLoop(int slice);

  std::shared_ptr<const Domain> domain_;
  std::string view_;
  int n_, threads_, features_ = 0, active_per_row_ = 0;
  bool sparse_ = false;
  std::uint64_t seed_;
  std::vector<std::unique_ptr<Environment>> envs_;
  std::vector<Observation> observations_;
  std::vector<std::uint8_t> done_;  // the episode ended: reset on the next Step

  std::vector<float> obs_;
  std::vector<std::int32_t> active_;
  std::vector<std::uint8_t> mask_, terminated_, truncated_;
  std::vector<double> reward_, score_;
  std::vector<std::int32_t> steps_;
  std::vector<std::int64_t> episode_;

  // the job of the current round, written before sync_.Start and read by the workers
  const std::int64_t* actions_ = nullptr;
  bool reset_ = false;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // one per slice
  RoundSync sync_;
  std::vector<std::thread> workers_;
};

// A uniformly random legal action per environment, drawn from `rng`, for every environment
// of `vec` until `seconds` have passed; returns environment steps per second. The workload of
// `ltt bench vec-random`, also run from Python beside the same loop written in numpy.
double RandomPolicyStepsPerSecond(VectorEnvironment& vec, Rng& rng, double seconds);

}  // namespace ltt
