// Teaching on Ms. Pac-Man: builds the environment (student and acting feature views), the
// student, the acting policy and the teacher from names and files, and runs one trial or
// trains a learned teacher. What `ltt teach`, `ltt train-teacher` and the runner call.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/game/rules.h"
#include "ltt/learn/policy_file.h"
#include "ltt/pacman/student_spec.h"
#include "ltt/teach/teacher_file.h"
#include "ltt/teach/teaching_run.h"

namespace ltt {

struct PacmanTrialConfig {
  StudentSpec student;
  std::string teacher = "none";          // teacher spec (teacher_spec.h)
  const Policy* acting = nullptr;        // required unless the teacher is "none"
  const TeacherFile* learned = nullptr;  // for learned teachers (else their policy=FILE)
  TeachingSetup setup;
  Rules rules = Rules::Paper();
  bool update_acting = false;  // learn Q_Sigma while teaching (off: it stays frozen)
};

TeachingTrialResult RunPacmanTrial(const PacmanTrialConfig& config, std::uint64_t seed,
                                   const ProgressFn& progress = {});

struct PacmanTeacherTraining {
  StudentSpec student;
  std::string kind = "qteach-off";  // qteach-off | qteach-on | zimmer
  const Policy* acting = nullptr;
  TeacherTrainingSetup setup;
  // the teacher's learner parameters and teaching-state options; its kind, intention,
  // budget, horizon and acting size come from the fields above
  LearnedTeacherConfig options;
  Rules rules = Rules::Paper();
};

// Trains a learned teacher; the file records its settings (seed, sessions, session time).
TeacherFile TrainPacmanTeacher(const PacmanTeacherTraining& config, std::uint64_t seed,
                               const ProgressFn& progress = {});

}  // namespace ltt
