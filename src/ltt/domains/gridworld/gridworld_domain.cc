#include "ltt/domains/gridworld/gridworld_domain.h"

#include "ltt/domains/gridworld/gridworld_environment.h"
#include "ltt/domains/gridworld/gridworld_student.h"
#include "ltt/learn/selected_views.h"

namespace ltt {

GridworldDomain::GridworldDomain(double slip) : slip_(slip) {
  views_ = {{"table", GridworldEnvironment::kTableFeatures, true,
             "one-hot (cell, action): a linear learner over it is a Q-table"},
            {"coords", GridworldEnvironment::kCoordsFeatures, false,
             "row, column, distances to the goal and the damaging cell, per action"}};
}

int GridworldDomain::episode_limit() const { return GridworldLayout::kMaxSteps; }

std::unique_ptr<Environment> GridworldDomain::MakeEnvironment(
    const std::vector<std::string>& views) const {
  return std::make_unique<SelectedViews>(std::make_unique<GridworldEnvironment>(slip_), views);
}

LearnerParams GridworldDomain::StudentParams(const std::string& algorithm) const {
  LearnerParams p = GridworldStudentParams();
  if (algorithm == "q") p.lambda = 0.0;  // one-step tabular Q-learning
  return p;
}

ValueForm GridworldDomain::StudentValueForm(const std::string& view) const {
  // the table is complete without a bias; the coarse view needs its own constant
  return view == "table" ? GridworldValueForm() : ValueForm{};
}

DomainEntry GridworldDomainEntry() {
  DomainEntry e;
  e.name = "gridworld";
  e.summary = "the paper's 10 x 10 gridworld: reach the goal, keep away from the damaging cell";
  e.score_unit = "return: +100 goal, -100 damage, -1 a step";
  e.params = {ParamSpec::Number("slip", 0.1, 0, 1,
                                "the chance a move is replaced by a uniformly random one")};
  e.make = [](const ParamValues& p) { return std::make_unique<GridworldDomain>(p.Number("slip")); };
  return e;
}

}  // namespace ltt
