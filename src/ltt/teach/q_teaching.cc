#include "ltt/teach/q_teaching.h"

#include <algorithm>

#include "ltt/teach/teaching_state.h"

namespace ltt {

QTeaching::QTeaching(const LearnedTeacherConfig& config)
    : LearnedTeacher(config),
      state_(static_cast<std::size_t>(config_.state_size()), 0.0),
      // the form not in use is held at its smallest
      afterstate_(config_.budget, std::max(1, config_.afterstate() ? config_.budget_tiles : 1),
                  config_.afterstate() ? config_.state_size() : 0, config_.params.alpha,
                  config_.params.gamma, config_.params.lambda) {
  if (config_.afterstate()) UseOtherForm(&afterstate_);
}

void QTeaching::SetTraining(bool training, double epsilon) {
  training_ = training;
  epsilon_ = training ? epsilon : 0.0;
  if (!config_.afterstate()) linear_.SetTraining(training, epsilon);
}

void QTeaching::BeginSession() {
  started_ = ended_ = false;
  advised_last_ = false;
  pending_reward_ = 0.0;
  session_return_ = 0.0;
  linear_.Begin();
  afterstate_.Begin();
}

double QTeaching::AdviceReward(const AdviceContext& c) const {
  // how much better the advised action is than the baseline action
  int baseline = c.values.worst;
  if (config_.kind == TeacherKind::kQTeachOn) baseline = c.intended.value_or(c.values.worst);
  return c.values.q[static_cast<std::size_t>(c.values.best)] -
         c.values.q[static_cast<std::size_t>(baseline)];
}

// Q_T(advise) = r_T + gamma W(b - 1, x), Q_T(no-advise) = gamma W(b, x); epsilon-greedy while
// training, and the previous afterstate learns from this state's greedy value.
bool QTeaching::DecideAfterstate(const AdviceContext& c, Rng& rng) {
  const double gamma = config_.params.gamma;
  const int b = c.budget_left;
  const double reward = AdviceReward(c);
  const double advise_value = reward + gamma * afterstate_.Value(b - 1, state_);
  const double wait_value = gamma * afterstate_.Value(b, state_);
  const bool greedy = advise_value > wait_value;  // ties: keep the budget
  bool advise = greedy;
  if (training_ && epsilon_ > 0 && rng.Uniform() < epsilon_) advise = rng.Below(2) == 1;
  if (training_)
    afterstate_.Learn(std::max(advise_value, wait_value), advise ? b - 1 : b, state_,
                      advise != greedy);
  if (advise) session_return_ += reward;
  return advise;
}

bool QTeaching::ShouldAdvise(const AdviceContext& c, Rng& rng) {
  if (ended_) return false;
  BuildTeachingState(config_, advised_last_, c, state_);
  bool advise = false;
  if (config_.afterstate()) {
    advise = DecideAfterstate(c, rng);
  } else {
    advise = linear_.Decide(state_, pending_reward_, rng);
    pending_reward_ = advise ? AdviceReward(c) : 0.0;
    session_return_ += pending_reward_;
  }
  started_ = true;
  advised_last_ = advise;
  return advise;
}

void QTeaching::EndSession() {
  if (started_ && !ended_) {
    if (config_.afterstate()) {
      if (training_) afterstate_.LearnTerminal();
    } else {
      linear_.End(pending_reward_);
    }
  }
  ended_ = true;
}

}  // namespace ltt
