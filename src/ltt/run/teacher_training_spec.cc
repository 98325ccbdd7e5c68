#include "ltt/run/teacher_training_spec.h"

#include "ltt/core/text_file.h"
#include "ltt/run/trial_spec.h"

namespace ltt {

std::vector<std::string> TeacherTrainingSpec::Problems() const {
  std::vector<std::string> out;
  if (!acting) out.push_back("training a teacher needs an acting policy");
  if (!domain) out.push_back(std::string("teacher training: ") + kNoDomainGiven);
  const auto at_least = [&](const char* name, int value, int least) {
    if (value < least)
      out.push_back(std::string(name) + " " + std::to_string(value) +
                    ": expected >= " + std::to_string(least));
  };
  at_least("sessions", sessions, 1);
  at_least("horizon", horizon, 1);
  at_least("span", zimmer_span, 1);
  at_least("budget", budget, 0);
  if (!(epsilon_start >= 0 && epsilon_start <= 1))
    out.push_back("epsilon " + ExactNumber(epsilon_start) + ": expected a number in 0..1");
  return out;
}

void TeacherTrainingSpec::Validate() const { ThrowProblems(Problems()); }

TeacherTrainingSetup TeacherTrainingSpec::Setup() const {
  TeacherTrainingSetup s;
  s.sessions = sessions;
  s.horizon = horizon;
  s.zimmer_span = zimmer_span;
  s.budget = budget;
  s.intention_known = IsKnown(intention);
  s.epsilon_start = epsilon_start;
  return s;
}

}  // namespace ltt
