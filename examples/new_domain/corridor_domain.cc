#include "corridor_domain.h"

#include "corridor_environment.h"
#include "ltt/learn/selected_views.h"

namespace ltt::examples {

CorridorDomain::CorridorDomain(int length, double slip) : length_(length), slip_(slip) {
  const CorridorEnvironment probe(length, slip);  // checks the parameters, gives the sizes
  views_ = {{"table", probe.ViewSize(CorridorEnvironment::kTableView), true,
             "one-hot (cell, action): a linear learner over it is a Q-table"},
            {"position", probe.ViewSize(CorridorEnvironment::kPositionView), false,
             "x, 1 - x and 1 in the action's own block"}};
}

std::unique_ptr<Environment> CorridorDomain::MakeEnvironment(
    const std::vector<std::string>& views) const {
  // the student's view must be view 0 and the acting policy's the next: SelectedViews
  // orders the environment's views as asked, and refuses a name it does not have
  return std::make_unique<SelectedViews>(std::make_unique<CorridorEnvironment>(length_, slip_),
                                         views);
}

LearnerParams CorridorDomain::StudentParams(const std::string& algorithm) const {
  // a small tabular task: large steps, short horizon, one-step updates for every algorithm
  LearnerParams p;
  p.alpha = 0.1;
  p.epsilon = 0.1;
  p.gamma = 0.95;
  p.lambda = 0.0;
  if (algorithm == "r") p.beta = LearnerParams::Defaults("r").beta;
  return p;
}

ValueForm CorridorDomain::StudentValueForm(const std::string& view) const {
  // the table is complete without a bias; the position view carries its own constant, and
  // a bias on top does no harm
  return view == "table" ? ValueForm{false, 0.0} : ValueForm{};
}

DomainEntry CorridorDomainEntry() {
  DomainEntry e;
  e.name = "corridor";
  e.summary = "a 1-D walk: the goal at the right end, a trap at the left";
  e.params = {ParamSpec::Whole("length", 10, 3, 1000, "cells, the trap and the goal included"),
              ParamSpec::Number("slip", 0.1, 0, 1, "the chance a move goes the other way")};
  e.make = [](const ParamValues& p) {
    return std::make_unique<CorridorDomain>(p.Whole("length"), p.Number("slip"));
  };
  return e;
}

}  // namespace ltt::examples
