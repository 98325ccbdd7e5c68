#include "ltt/learn/learner.h"

#include <cmath>

#include "ltt/core/error.h"
#include "ltt/learn/learner_entry.h"
#include "ltt/learn/learner_param_schema.h"

namespace ltt {

LearnerParams LearnerParams::Defaults(const std::string& algorithm) {
  return FindLearnerEntry(algorithm, "learner").defaults;
}

void LearnerParams::Validate() const {
  for (const LearnerParamField& f : LearnerParamFields()) {
    const double value = this->*f.member;
    const bool above = f.lo_open ? value > f.lo : value >= f.lo;
    if (!(std::isfinite(value) && above && value <= f.hi))
      throw Error(std::string(f.key) + " = " + std::to_string(value) + ": expected " +
                  LearnerParamRange(f));
  }
}

void Learner::StartEpisode(const Observation& first, bool test, Rng& rng) {
  test_ = test;
  q_.ClearTraces();
  Evaluate(first, rng);
}

void Learner::Evaluate(const Observation& obs, Rng& rng) {
  current_.CopyFrom(obs);
  const int n = obs.num_actions();
  best_ = 0;
  for (int i = 0; i < n; ++i) {
    q_values_[static_cast<std::size_t>(i)] = q_.Value(obs.row(i));
    if (q_values_[static_cast<std::size_t>(i)] > q_values_[static_cast<std::size_t>(best_)])
      best_ = i;
  }
  chosen_ = best_;
  // exploration draws a number only while training
  if (!test_ && rng.Uniform() < params_.epsilon)
    chosen_ = static_cast<int>(rng.Below(static_cast<std::uint32_t>(n)));
  executed_ = chosen_;
}

double Learner::TdError(double reward, double q_sa, double next_max, bool terminal) const {
  return reward + (terminal ? 0.0 : params_.gamma * next_max) - q_sa;
}

}  // namespace ltt
