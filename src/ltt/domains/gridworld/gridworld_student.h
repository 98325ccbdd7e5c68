// The gridworld's student: tabular Sarsa(lambda) over the "table" view (ltt's Sarsa with one
// active feature per state-action is exactly a Q-table with accumulating traces), alpha 0.1,
// epsilon 0.1, gamma 0.95, lambda 0.9, no bias feature, every Q-value starting at 0. With
// -1 per step a zero start is optimistic, so the student explores untried moves on its own.
#pragma once

#include <memory>

#include "ltt/domains/gridworld/gridworld_environment.h"
#include "ltt/learn/learner.h"

namespace ltt {

LearnerParams GridworldStudentParams();
ValueForm GridworldValueForm();

// A fresh student looking through the "table" view.
std::unique_ptr<Learner> MakeGridworldStudent(const GridworldEnvironment& env);

}  // namespace ltt
