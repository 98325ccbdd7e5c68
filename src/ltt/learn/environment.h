// An episodic task as learners and teachers see it: legal actions with feature vectors
// under one or more named feature views, rewards, and episode ends. Pac-Man implements it
// (src/ltt/pacman); the learning and teaching layers know nothing else of the domain.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/learn/observation.h"

namespace ltt {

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
};

}  // namespace ltt
