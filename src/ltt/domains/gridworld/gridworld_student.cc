#include "ltt/domains/gridworld/gridworld_student.h"

#include "ltt/learn/make_learner.h"

namespace ltt {

LearnerParams GridworldStudentParams() {
  LearnerParams p = LearnerParams::Defaults("sarsa");
  p.alpha = 0.1;
  p.epsilon = 0.1;
  p.gamma = 0.95;
  p.lambda = 0.9;
  return p;
}

ValueForm GridworldValueForm() { return ValueForm{.bias = false, .initial_weight = 0.0}; }

std::unique_ptr<Learner> MakeGridworldStudent(const GridworldEnvironment& env) {
  return MakeLearner("sarsa", env.ViewSize(GridworldEnvironment::kTableView),
                     GridworldStudentParams(), GridworldValueForm());
}

}  // namespace ltt
