// An episodic task as learners and teachers see it: legal actions with feature vectors
// under one or more named feature views, rewards, and episode ends. Pac-Man implements it
// (src/ltt/domains/pacman); the learning and teaching layers know nothing else of the domain.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/learn/observation.h"

namespace ltt {

class Environment;
// Whether the step just taken ended the episode for the learner's update: terminal, and not
// a truncation the environment bootstraps through.
bool EndsForLearner(const Environment& env);

class Environment {
 public:
  virtual ~Environment() = default;
  // Feature views, e.g. "depth" and "custom"; -1 for an unknown name.
  virtual int ViewIndex(const std::string& name) const = 0;
  virtual int ViewSize(int view) const = 0;
  // Starts a new episode; all of its randomness flows from `episode_seed`.
  virtual void Reset(std::uint64_t episode_seed) = 0;
  virtual bool terminal() const = 0;
  // The current state's legal actions and their features under `view`.
  virtual void Observe(int view, Observation& out) = 0;
  // Executes the action with this id and returns the reward.
  virtual double Step(int action_id) = 0;
  virtual double episode_return() const = 0;  // the score so far
  virtual int episode_steps() const = 0;
  // The current state in words, for playthroughs a person reads and tests compare (exact:
  // numbers in full precision). Empty when the domain does not say.
  virtual std::string DescribeState() const { return ""; }
  // A short name of feature i of `view`, for people reading features (and Python's
  // feature_names): "f3" unless the domain names its own.
  virtual std::string FeatureName(int /*view*/, int i) const { return "f" + std::to_string(i); }

  // True when the episode has ended by its step limit rather than in a terminal state of the
  // task (Gymnasium's truncation): terminal() holds in both cases, and the training loop stops
  // either way, but a learner bootstrapping on the last state would want to tell them apart.
  virtual bool truncated() const { return false; }
  // Whether a learner bootstraps through a truncation, as through any other step (the
  // episode stops, but its last state is valued as a state the task goes on from), instead
  // of treating it as terminal. Zimmer's Mountain Car students do (a domain option there).
  virtual bool bootstraps_at_truncation() const { return false; }

  // The current state as one line of text that LoadState restores exactly: what the task is
  // in (positions, clocks, score so far), not the random numbers still to come, which after a
  // load flow from the seed given, as after Reset. A saved state lets a person or a test
  // start an episode anywhere, e.g. one step before the limit.
  virtual std::string SaveState() const { throw Error("this environment does not save states"); }
  // Starts an episode in the state of `text` (from SaveState); throws ltt::Error naming the
  // bad field, its value and what was expected, and then leaves the environment unchanged.
  virtual void LoadState(std::string_view /*text*/, std::uint64_t /*episode_seed*/) {
    throw Error("this environment does not load states");
  }
};

inline bool EndsForLearner(const Environment& env) {
  return env.terminal() && !(env.truncated() && env.bootstraps_at_truncation());
}

}  // namespace ltt
