// What an episode loop drives. A plain student is a learner looking through one feature
// view; a teacher wraps a student in another Agent (src/ltt/teach) without the loop
// changing.
#pragma once

#include "ltt/learn/environment.h"
#include "ltt/learn/learner.h"

namespace ltt {

class Agent {
 public:
  virtual ~Agent() = default;
  virtual void StartEpisode(Environment& env, bool test, Rng& rng) = 0;
  // The action id to execute in the current state.
  virtual int Act(Environment& env, Rng& rng) = 0;
  // After env.Step: learn from the reward and look at the new state (if any).
  virtual void AfterStep(Environment& env, double reward, Rng& rng) = 0;
  virtual void EndEpisode(Environment& /*env*/, bool /*test*/) {}
};

// A learner acting on its own, through feature view `view`.
class Student final : public Agent {
 public:
  Student(Learner& learner, int view) : learner_(learner), view_(view) {}
  void StartEpisode(Environment& env, bool test, Rng& rng) override {
    env.Observe(view_, obs_);
    learner_.StartEpisode(obs_, test, rng);
  }
  int Act(Environment& /*env*/, Rng& /*rng*/) override {
    return learner_.current().action(learner_.executed());
  }
  void AfterStep(Environment& env, double reward, Rng& rng) override {
    if (EndsForLearner(env)) {
      learner_.AfterStep(reward, nullptr, rng);
      return;
    }
    env.Observe(view_, obs_);
    learner_.AfterStep(reward, &obs_, rng);
  }
  Learner& learner() { return learner_; }
  int view() const { return view_; }

 private:
  Learner& learner_;
  int view_;
  Observation obs_;
};

}  // namespace ltt
