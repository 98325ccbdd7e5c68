// Teaching on any registered domain: builds the environment (student and acting feature
// views), the student, the acting policy and the teacher from names and files, and runs one
// trial or trains a learned teacher. What `ltt teach`, `ltt train-teacher` and the runner
// call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ltt/learn/domain.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/student_spec.h"
#include "ltt/teach/teacher_file.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {

struct TrialConfig {
  std::shared_ptr<const Domain> domain;  // null: Pac-Man with the paper's rules
  StudentSpec student;
  std::string teacher = "none";          // teacher spec (teacher_spec.h)
  const Policy* acting = nullptr;        // required unless the teacher is "none"
  const TeacherFile* learned = nullptr;  // for learned teachers (else their policy=FILE)
  TeachingSetup setup;
  bool update_acting = false;  // learn Q_Sigma while teaching (off: it stays frozen)
};

TeachingTrialResult RunTrial(const TrialConfig& config, std::uint64_t seed,
                             const ProgressFn& progress = {});

// A student or teacher made by the caller rather than by name: a program's own objects (the
// Python module's learners and teachers). Null members are made from the config as above.
// A ready student learns in place and looks through config.student.features; a ready
// teacher replaces config.teacher and says itself whether it needs the intention.
struct TrialParts {
  Learner* student = nullptr;
  Teacher* teacher = nullptr;
};

TeachingTrialResult RunTrial(const TrialConfig& config, std::uint64_t seed, const TrialParts& parts,
                             const ProgressFn& progress = {});

struct TeacherTrainingConfig {
  std::shared_ptr<const Domain> domain;  // null: Pac-Man with the paper's rules
  StudentSpec student;
  std::string kind = "qteach-off";  // qteach-off | qteach-on | zimmer
  const Policy* acting = nullptr;
  TeacherTrainingSetup setup;
  // the teacher's learner parameters and teaching-state options; its kind, intention,
  // budget, horizon and acting size come from the fields above (on a domain whose acting
  // view is sparse, the acting features stay out of the teaching state)
  LearnedTeacherConfig options;
};

// Trains a learned teacher; the file records its settings (seed, sessions, session time).
TeacherFile TrainLearnedTeacher(const TeacherTrainingConfig& config, std::uint64_t seed,
                                const ProgressFn& progress = {});

// Several teachers, each trained from its own seed, the best kept by a validation run: each
// candidate teaches `validation_trials` students (the protocol's training episodes, no
// evaluation games) on seeds of a stream no evaluation uses, scored by their mean
// training-episode score. Every candidate's score is kept in the file, so the spread shows.
struct TeacherSelection {
  int candidates = 5;
  int validation_trials = 3;
  TrainingProtocol protocol;  // the validation students' training (episodes; no evaluation)
};

TeacherFile TrainSelectedTeacher(const TeacherTrainingConfig& config,
                                 const TeacherSelection& selection, std::uint64_t seed,
                                 const ProgressFn& progress = {});

// Checks a policy against the domain it is used on, before anything runs: its domain line
// (absent: Pac-Man), its feature view and its weight count; returns the view. Throws
// ltt::Error "SOURCE: a policy for gridworld (view table), used on pacman: ...".
const ViewInfo& CheckPolicyFits(const Domain& domain, const Policy& policy,
                                const std::string& source);

// Checks a learned teacher's file against the domain and the acting policy it teaches with:
// the domain it was trained on, the acting policy's view and that view's size.
void CheckTeacherFileFits(const Domain& domain, const TeacherFile& file, const Policy& acting,
                          const std::string& source);

// A learner for a policy file: its algorithm, its parameters, the domain's value form, its
// weights. Throws when the policy's view is not the domain's or its size differs.
std::unique_ptr<Learner> LearnerFromPolicy(const Domain& domain, const Policy& policy);

// The pieces a trial is built of, for a program that runs several students at once (a
// cohort, run/cohort_trial.h): the views an environment needs (the student's, then the
// acting policy's when it differs), the acting policy on `env` (checked against the
// domain), and the trial's teacher with its learned file read and checked. A learned
// teacher keeps a pointer to `domain`, which must outlive it.
std::vector<std::string> Views(const std::string& student, const Policy* acting);
ActingPolicy MakeActing(const Domain& domain, const Policy& policy, const Environment& env);
std::unique_ptr<Teacher> MakeTrialTeacher(const TrialConfig& config, const Domain& domain,
                                          const Environment& env, const ActingPolicy& acting);

}  // namespace ltt
