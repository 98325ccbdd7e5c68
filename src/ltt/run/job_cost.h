// How long a job is expected to run, so that the runners start the costliest jobs of a stage
// first: a long job started last would leave the other workers idle at the stage's end (the
// next stage waits for all of it). Only the order changes: every job is a pure function of
// (config, job), so the store is the same whatever order the jobs run in.
#pragma once

#include <cstddef>
#include <vector>

#include "ltt/run/plan.h"

namespace ltt {

// In units of one depth-feature student step; comparable between jobs of one kind (a stage),
// which is all the ordering needs. A rough model: the episodes a job plays (training and
// evaluation games) times the relative cost of a step of its features and teacher.
double ExpectedCost(const ExperimentConfig& config, const Job& job);

// Orders one stage's jobs (plan indices) by expected cost, highest first; jobs of equal cost
// keep their plan order.
void CostliestFirst(const ExperimentConfig& config, const std::vector<Job>& plan,
                    std::vector<std::size_t>& jobs);

}  // namespace ltt
