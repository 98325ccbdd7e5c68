// Teaching on any registered domain: builds the environment (student and acting feature
// views), the student, the acting policy and the teacher from a TrialSpec (trial_spec.h) or
// a TeacherTrainingSpec (teacher_training_spec.h), and runs one trial or trains a learned
// teacher. Each spec is validated first. What `ltt teach`, `ltt train-teacher` and the runner
// call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ltt/learn/domain.h"
#include "ltt/learn/policy_file.h"
#include "ltt/run/teacher_training_spec.h"
#include "ltt/run/trial_spec.h"
#include "ltt/teach/teacher_file.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {

TeachingTrialResult RunTrial(const TrialSpec& spec, std::uint64_t seed,
                             const ProgressFn& progress = {});

// A student or teacher made by the caller rather than by name: a program's own objects (the
// Python module's learners and teachers). Null members are made from the spec as above.
// A ready student learns in place and looks through spec.student.features; a ready
// teacher replaces spec.teacher and says itself whether it needs the intention.
struct TrialParts {
  Learner* student = nullptr;
  Teacher* teacher = nullptr;
};

TeachingTrialResult RunTrial(const TrialSpec& spec, std::uint64_t seed, const TrialParts& parts,
                             const ProgressFn& progress = {});

// Trains a learned teacher; the file records its settings (seed, sessions, session time).
TeacherFile TrainLearnedTeacher(const TeacherTrainingSpec& spec, std::uint64_t seed,
                                const ProgressFn& progress = {});

// Several teachers, each trained from its own seed, the best kept by a validation run
// (TeacherSelection, teacher_training_spec.h). Every candidate's score is kept in the file,
// so the spread shows.
TeacherFile TrainSelectedTeacher(const TeacherTrainingSpec& spec, const TeacherSelection& selection,
                                 std::uint64_t seed, const ProgressFn& progress = {});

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
std::unique_ptr<Teacher> MakeTrialTeacher(const TrialSpec& config, const Domain& domain,
                                          const Environment& env, const ActingPolicy& acting);

}  // namespace ltt
