// The training of one learned teacher, typed: the domain, the students it teaches, its kind,
// the acting policy, the schedule (sessions, horizon, span), the budget, the intention and
// the teacher's own settings. `[[teacher]]` blocks, `ltt train-teacher` and the conformance
// tests fill one in and hand it to TrainLearnedTeacher (trial.h), which validates it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/domain.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/student_spec.h"
#include "ltt/run/intention.h"
#include "ltt/teach/teaching_config.h"
#include "ltt/teach/teaching_defaults.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {

struct TeacherTrainingSpec {
  std::shared_ptr<const Domain> domain;  // required: no layer below the CLI picks one
  StudentSpec student;                   // the students taught while it learns
  std::string kind = "qteach-off";  // a learned teacher's name: qteach-off | qteach-on | zimmer
  const Policy* acting = nullptr;   // required
  int sessions = kDefaultTrainingSessions;
  int horizon = kDefaultTeachingHorizon;  // H: Q-Teaching sessions end at this student episode
  int zimmer_span = kDefaultZimmerSpan;   // Zimmer: a session is the student's whole run
  int budget = kDefaultBudget;
  Intention intention = Intention::kUnknown;
  double epsilon_start = kDefaultTeachingEpsilonStart;  // epsilon_k = start * (1 - k / sessions)
  // the teacher's learner parameters and teaching-state options; its kind, intention,
  // budget, horizon and acting size come from the fields above (on a domain whose acting
  // view is sparse, the acting features stay out of the teaching state)
  LearnedTeacherConfig options;

  // Every field that is out of range or missing, one line each; empty when it can run.
  std::vector<std::string> Problems() const;
  void Validate() const;  // throws ltt::Error holding Problems(), one a line
  // The teaching layer's settings of the training (teach/teaching_run.h).
  TeacherTrainingSetup Setup() const;
};

// Several teachers, each trained from its own seed, the best kept by a validation run: each
// candidate teaches `validation_trials` students (the protocol's training episodes, no
// evaluation games) on seeds of a stream no evaluation uses, scored by their mean
// training-episode score.
struct TeacherSelection {
  int candidates = 5;
  int validation_trials = 3;
  TrainingProtocol protocol;  // the validation students' training (episodes; no evaluation)
};

}  // namespace ltt
