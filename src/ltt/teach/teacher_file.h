// Trained-teacher files, versioned like learner policies, so learned teachers are saved,
// shipped and reused. Format (one "key value" per line, '#' comments, weights last):
//   ltt-teacher 1
//   domain mountain-car        optional, Pac-Man when absent (then written only for others)
//   kind qteach-off            qteach-off | qteach-on | zimmer
//   intention unknown          known | unknown (adds f4)
//   budget 1000  horizon 500  acting-features custom  acting-size 7
//   alpha 0.002  lambda 0.9  gamma 0.999
//   gap-feature 100  acting-state no      (only when they differ from the paper's state)
//   value-form tiled  tilings 8  episode-bins 30  advice-bins 16  tiling-seed 1
//   acting-sparse yes  epsilon 0.0001  keep-best yes     (Zimmer's tiled form)
//   sessions 500  session-episodes 5.3  budget-finish 2.1  seed 1  command ltt train-teacher ...
//   validation 1980.5 2012.3 1950.0  chosen 1   (optional: candidates' validation scores)
//   bias 0.5
//   weights 22                 then that many lines; must equal 2 * (state size + 1)
//   end
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ltt/core/line_file.h"
#include "ltt/teach/learned_teacher.h"

namespace ltt {

struct TeacherFile {
  LearnedTeacherConfig config;
  std::string domain = kDomainOfUnnamedFiles;  // the domain it was trained on
  std::string acting_features = "custom";
  int sessions = 0;
  std::uint64_t seed = 0;
  std::string command;
  double mean_session_episodes = 0;  // the paper's "session time"
  double mean_budget_finish = 0;     // mean episode the budget ran out in training sessions
  // When several teachers were trained (each from its own seed) and the best kept by
  // validation: every candidate's validation score, in seed order, and which was kept.
  std::vector<double> validation_scores;
  int chosen = 0;
  double bias = 0;
  std::vector<double> weights;

  // A frozen teacher with these weights.
  std::unique_ptr<LearnedTeacher> MakeTeacher() const;
  static TeacherFile FromTeacher(const LearnedTeacher& teacher, const std::string& acting_features);
};

TeacherFile ParseTeacherFile(const std::string& text, const std::string& source);
TeacherFile ReadTeacherFile(const std::string& path);
std::string FormatTeacherFile(const TeacherFile& file);
void WriteTeacherFile(const std::string& path, const TeacherFile& file);  // via temp + rename

}  // namespace ltt
