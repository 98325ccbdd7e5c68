// One trial, typed: the domain, the student, the teacher and what it teaches with, the
// budget, whether the intention is known, and the protocol. Every default is written here
// (or, for numbers the teaching layer shares, in teach/teaching_defaults.h). `[[arm]]`
// blocks, `ltt teach`, `ltt gaps` and Python's run_trial fill one in and hand it to
// RunTrial (trial.h), which validates it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/domain.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/student_spec.h"
#include "ltt/run/intention.h"
#include "ltt/teach/teacher_file.h"
#include "ltt/teach/teaching_defaults.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {

struct TrialSpec {
  std::shared_ptr<const Domain> domain;  // required: no layer below the CLI picks one
  StudentSpec student;                   // parsed on `domain` (StudentSpec::Parse)
  std::string teacher = "none";          // teacher spec (teacher_spec.h)
  const Policy* acting = nullptr;        // required unless the teacher is "none"
  const TeacherFile* learned = nullptr;  // for learned teachers (else their policy=FILE)
  int budget = kDefaultBudget;
  Intention intention = Intention::kUnknown;
  TrainingProtocol protocol;   // 1000 episodes, evaluation every 10 with 30 games
  bool update_acting = false;  // learn Q_Sigma while teaching (off: it stays frozen)
  // When set (with an acting policy), the acting policy's gap at every training decision is
  // appended here; a teacher "none" then never advises.
  std::vector<double>* gaps = nullptr;

  // Every field that is out of range or missing, one line each ("budget -1: expected >= 0");
  // empty when the spec can run. What needs the teacher made (its intention, its acting
  // view) RunTrial checks once it has made it.
  std::vector<std::string> Problems() const;
  // Throws ltt::Error holding Problems(), one a line, when there are any.
  void Validate() const;
  // The teaching layer's settings of the run (teach/teaching_run.h).
  TeachingSetup Setup() const;
};

// What a spec without a domain is told, after what it is ("trial: ").
inline constexpr const char* kNoDomainGiven =
    "domain: none given: expected one, e.g. MakeDomain(\"pacman\")";

// Throws ltt::Error with the lines joined by newlines, when there are any.
void ThrowProblems(const std::vector<std::string>& problems);

}  // namespace ltt
