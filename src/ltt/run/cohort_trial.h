// A trial of several students taught side by side (teach/cohort_run.h), built from a trial
// config by name as RunTrial builds one: N students of config.student, each with its own
// environment, learner, acting policy and teacher instance, and a budget of config.budget
// per student or for the whole cohort.
#pragma once

#include <cstdint>

#include "ltt/run/trial.h"
#include "ltt/teach/cohort_run.h"

namespace ltt {

constexpr int kMostCohortStudents = 1024;

// Throws ltt::Error for a bad config (as RunTrial does) or students outside 1..1024.
CohortResult RunCohortTrial(const TrialSpec& config, int students, BudgetSharing sharing,
                            std::uint64_t seed);

}  // namespace ltt
