// Several students taught side by side by one teaching policy: a cohort. Each student has
// its own environment, learner, seed streams and teacher instance (the same policy; an
// instance keeps only one student's context). The students train in lockstep: they start
// each training episode together and take their decisions in turn, student 0 first, so that
// with a shared budget no student can spend the cohort's advice before the others have
// started. Evaluation games are never advised, as in a single trial.
//
// Budgets: `each` gives every student B pieces of advice of its own; `shared` gives the
// cohort B pieces in all, which any student may spend. With one student both are the
// single-student trial, and a cohort of one gives RunTeachingTrial's result bit for bit.
#pragma once

#include <vector>

#include "ltt/teach/teaching_run.h"

namespace ltt {

enum class BudgetSharing { kEach, kShared };

// One student of a cohort: all of it owned by the caller, alive for the whole run.
struct CohortMember {
  Environment* env = nullptr;
  Learner* learner = nullptr;
  int view = 0;                    // the student's view of `env`
  ActingPolicy* acting = nullptr;  // null: no advice
  Teacher* teacher = nullptr;      // null: no advice
  RunSeeds seeds;
};

struct CohortResult {
  std::vector<TeachingTrialResult> students;  // one per member, as a single trial reports it
  int advice_used = 0;                        // by the whole cohort
  // shared budget: the 1-based training episode in which the cohort's budget ran out
  std::optional<int> shared_finish_episode;
};

// Student i's seeds: student 0 has the trial's own, so that a cohort of one is the trial.
RunSeeds CohortSeeds(std::uint64_t trial_seed, int student);

CohortResult RunCohort(const std::vector<CohortMember>& members, const TeachingSetup& setup,
                       BudgetSharing sharing);

}  // namespace ltt
