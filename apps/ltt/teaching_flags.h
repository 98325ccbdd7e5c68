// The teaching flags ltt train-teacher and ltt teaching-task share: each given flag is
// applied over the teacher kind's training defaults (DefaultTeachingConfig), the others
// keep them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "ltt/teach/learned_teacher.h"

namespace ltt::cli {

// --teacher-alpha, --teacher-gamma, --teacher-lambda and --budget-tiles from `flags`, and
// --value-form from `value_form`, where `command` saw them. A form other than the
// afterstate keeps the paper's one linear f2 unless --budget-tiles is given (the afterstate
// form needs tiles: asking for it with --budget-tiles 0 is refused by the configuration
// check).
inline void ApplyGivenTeachingFlags(const CLI::App& command, const LearnedTeacherConfig& flags,
                                    const std::string& value_form, LearnedTeacherConfig& c) {
  const auto given = [&](const char* flag) { return command.count(flag) > 0; };
  if (given("--teacher-alpha")) c.params.alpha = flags.params.alpha;
  if (given("--teacher-gamma")) c.params.gamma = flags.params.gamma;
  if (given("--teacher-lambda")) c.params.lambda = flags.params.lambda;
  if (given("--budget-tiles")) c.budget_tiles = flags.budget_tiles;
  if (given("--value-form")) c.value_form = ParseTeachingValueForm(value_form);
  if (!given("--budget-tiles") && !c.afterstate()) c.budget_tiles = 0;
}

}  // namespace ltt::cli
