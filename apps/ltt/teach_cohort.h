// ltt teach --students N: several students taught side by side by one teaching policy, each
// with its own budget or sharing one (src/ltt/run/cohort_trial.h).
#pragma once

#include <cstdint>
#include <string>

#include "ltt/run/trial.h"

namespace ltt::cli {

struct CohortOutput {
  std::string student, teacher, intention, sharing;  // as given, for the report
  bool json = false;
};

void RunTeachCohort(const TrialSpec& config, int students, std::uint64_t seed,
                    const CohortOutput& out);

}  // namespace ltt::cli
