#include "ltt/vec/vector_environment.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <utility>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"

namespace ltt {
namespace {

int CheckedThreads(int n, int threads) {
  if (n < 1 || n > kMaxVectorEnvironments)
    throw Error("vector environment: n = " + std::to_string(n) + ": expected 1.." +
                std::to_string(kMaxVectorEnvironments) +
                " (the most environments one vector environment holds)");
  const int most = std::min(n, kMaxVectorThreads);
  if (threads < 1 || threads > most)
    throw Error("vector environment: threads = " + std::to_string(threads) + ": expected 1.." +
                std::to_string(most) + " (at most one thread per environment, and " +
                std::to_string(kMaxVectorThreads) + " in all)");
  return threads;
}

}  // namespace

const ViewInfo& FindViewOrThrow(const Domain& domain, const std::string& view) {
  if (const ViewInfo* info = domain.FindView(view)) return *info;
  std::vector<std::string> names;
  for (const ViewInfo& v : domain.views()) names.push_back(v.name);
  throw Error(domain.name() + ": no feature view '" + view + "' (expected " + NameList(names) +
              ")");
}

VectorEnvironment::VectorEnvironment(std::shared_ptr<const Domain> domain, const std::string& view,
                                     int n, int threads, std::uint64_t seed)
    : domain_(std::move(domain)),
      view_(view),
      n_(n),
      threads_(CheckedThreads(n, threads)),
      seed_(seed),
      sync_(threads_ - 1) {
  const ViewInfo& info = FindViewOrThrow(*domain_, view);
  features_ = info.features;
  sparse_ = info.sparse;
  const auto count = static_cast<std::size_t>(n_);
  for (int i = 0; i < n_; ++i) envs_.push_back(domain_->MakeEnvironment({view}));
  observations_.resize(count);
  done_.assign(count, 0);
  // the shape of a sparse row: the environment says it in its first observation
  envs_[0]->Reset(0);
  envs_[0]->Observe(0, observations_[0]);
  active_per_row_ = sparse_ ? observations_[0].active_per_row() : 0;
  const auto rows = count * static_cast<std::size_t>(kMaxActions);
  obs_.assign(rows * static_cast<std::size_t>(features_), 0.0f);
  active_.assign(rows * static_cast<std::size_t>(active_per_row_), -1);
  mask_.assign(rows, 0);
  terminated_.assign(count, 0);
  truncated_.assign(count, 0);
  reward_.assign(count, 0.0);
  score_.assign(count, 0.0);
  steps_.assign(count, 0);
  episode_.assign(count, 0);
  errors_.resize(static_cast<std::size_t>(threads_));
  for (int slice = 1; slice < threads_; ++slice)
    workers_.emplace_back([this, slice] { WorkerLoop(slice); });
  Reset();
}

VectorEnvironment::~VectorEnvironment() {
  stop_ = true;
  if (!workers_.empty()) sync_.Start();
  for (std::thread& t : workers_) t.join();
}

void VectorEnvironment::Reset() {
  std::fill(done_.begin(), done_.end(), 1);  // every environment starts an episode
  std::fill(episode_.begin(), episode_.end(), -1);
  Run(/*reset=*/true);
}

void VectorEnvironment::Step(std::span<const std::int64_t> actions) {
  if (actions.size() != static_cast<std::size_t>(n_))
    throw Error("vector environment step: " + std::to_string(actions.size()) + " actions for " +
                std::to_string(n_) + " environments");
  // every action checked before any environment moves, so that an error changes nothing
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (done_[u]) continue;  // ignored: this environment starts its next episode
    const std::int64_t a = actions[u];
    if (a >= 0 && a < kMaxActions &&
        mask_[u * static_cast<std::size_t>(kMaxActions) + static_cast<std::size_t>(a)])
      continue;
    std::string legal;
    const Observation& obs = observations_[u];
    for (int k = 0; k < obs.num_actions(); ++k)
      legal += (legal.empty() ? "" : ", ") + std::to_string(obs.action(k));
    throw Error("vector environment step: environment " + std::to_string(i) + ": action " +
                std::to_string(a) + " is not legal (legal: " + legal + ")");
  }
  actions_ = actions.data();
  Run(/*reset=*/false);
}

// The calling thread starts the round without waiting (the workers wait there for the job),
// does slice 0 and waits at the end; a worker only reports its slice done and goes back to
// wait for the next job. A late worker then delays only the end of the round.
void VectorEnvironment::Run(bool reset) {
  reset_ = reset;
  if (!workers_.empty()) sync_.Start();
  Work(0);
  if (!workers_.empty()) sync_.WaitDone();
  for (std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(std::exchange(e, nullptr));
}

void VectorEnvironment::WorkerLoop(int slice) {
  std::uint64_t seen = 0;
  for (;;) {
    seen = sync_.WaitStart(seen);
    if (stop_) return;
    Work(slice);
    sync_.Finish();
  }
}

void VectorEnvironment::Work(int slice) {
  // a fixed, contiguous slice per thread: no two threads touch one environment's buffers
  const int lo = static_cast<int>(static_cast<long>(n_) * slice / threads_);
  const int hi = static_cast<int>(static_cast<long>(n_) * (slice + 1) / threads_);
  try {
    for (int i = lo; i < hi; ++i) StepOne(i, reset_ ? 0 : actions_[i]);
  } catch (...) {
    errors_[static_cast<std::size_t>(slice)] = std::current_exception();
  }
}

void VectorEnvironment::StartEpisode(int i) {
  const auto u = static_cast<std::size_t>(i);
  ++episode_[u];
  envs_[u]->Reset(EpisodeSeed(EnvSeed(seed_, u), static_cast<std::uint64_t>(episode_[u])));
  done_[u] = 0;
  reward_[u] = 0.0;
  terminated_[u] = truncated_[u] = 0;
}

void VectorEnvironment::StepOne(int i, std::int64_t action) {
  const auto u = static_cast<std::size_t>(i);
  Environment& env = *envs_[u];
  if (done_[u]) {
    StartEpisode(i);
  } else {
    reward_[u] = env.Step(static_cast<int>(action));
    if (env.terminal()) {
      done_[u] = 1;
      truncated_[u] = env.truncated() ? 1 : 0;
      terminated_[u] = truncated_[u] ? 0 : 1;
    }
  }
  WriteOutputs(i);
}

void VectorEnvironment::WriteOutputs(int i) {
  const auto u = static_cast<std::size_t>(i);
  Environment& env = *envs_[u];
  Observation& obs = observations_[u];
  score_[u] = env.episode_return();
  steps_[u] = env.episode_steps();
  const auto actions = static_cast<std::size_t>(kMaxActions);
  const auto features = static_cast<std::size_t>(features_);
  float* rows = obs_.data() + u * actions * features;
  std::uint8_t* mask = mask_.data() + u * actions;
  if (sparse_) {
    // clear only the ones of the last observation: a sparse view has thousands of features
    const auto k = static_cast<std::size_t>(active_per_row_);
    std::int32_t* active = active_.data() + u * actions * k;
    for (std::size_t a = 0; a < actions; ++a)
      for (std::size_t j = 0; j < k; ++j) {
        std::int32_t& index = active[a * k + j];
        if (index >= 0) rows[a * features + static_cast<std::size_t>(index)] = 0.0f;
        index = -1;
      }
    std::fill(mask, mask + actions, 0);
    env.Observe(0, obs);
    for (int r = 0; r < obs.num_actions(); ++r) {
      const auto a = static_cast<std::size_t>(obs.action(r));
      LTT_CHECK(a < actions);
      mask[a] = 1;
      const std::span<const int> ones = obs.active(r);
      for (std::size_t j = 0; j < k; ++j) {
        active[a * k + j] = ones[j];
        rows[a * features + static_cast<std::size_t>(ones[j])] = 1.0f;
      }
    }
    return;
  }
  std::fill(rows, rows + actions * features, 0.0f);
  std::fill(mask, mask + actions, 0);
  env.Observe(0, obs);
  for (int r = 0; r < obs.num_actions(); ++r) {
    const auto a = static_cast<std::size_t>(obs.action(r));
    LTT_CHECK(a < actions);
    mask[a] = 1;
    const std::span<const double> values = obs.features(r);
    for (std::size_t f = 0; f < features; ++f)
      rows[a * features + f] = static_cast<float>(values[f]);
  }
}

double RandomPolicyStepsPerSecond(VectorEnvironment& vec, Rng& rng, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto n = static_cast<std::size_t>(vec.size());
  constexpr auto kActions = static_cast<std::size_t>(kMaxActions);
  std::vector<std::int64_t> actions(n, 0);
  std::array<std::int64_t, kMaxActions> legal{};
  long steps = 0;
  vec.Reset();
  const auto start = Clock::now();
  double elapsed = 0;
  do {
    for (int batch = 0; batch < 16; ++batch) {
      const std::span<const std::uint8_t> mask = vec.mask();
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t count = 0;
        for (std::size_t a = 0; a < kActions; ++a)
          if (mask[i * kActions + a]) legal[count++] = static_cast<std::int64_t>(a);
        actions[i] = legal[rng.Below(count)];
      }
      vec.Step(actions);
      steps += vec.size();
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return static_cast<double>(steps) / elapsed;
}

}  // namespace ltt
