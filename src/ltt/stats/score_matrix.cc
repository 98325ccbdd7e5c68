#include "ltt/stats/score_matrix.h"

#include <string>
#include <utility>

#include "ltt/core/error.h"
#include "ltt/stats/validate.h"

namespace ltt {

ScoreMatrix::ScoreMatrix(std::size_t runs, std::size_t tasks, std::vector<double> values)
    : runs_(runs), tasks_(tasks), values_(std::move(values)) {
  if (runs_ == 0 || tasks_ == 0) {
    throw Error("ScoreMatrix: " + std::to_string(runs_) + " runs x " + std::to_string(tasks_) +
                " tasks, expected at least 1 of each");
  }
  if (values_.size() != runs_ * tasks_) {
    throw Error("ScoreMatrix: " + std::to_string(values_.size()) + " values for " +
                std::to_string(runs_) + " runs x " + std::to_string(tasks_) + " tasks, expected " +
                std::to_string(runs_ * tasks_));
  }
  stats_detail::CheckSample("ScoreMatrix", "values", values_, 1);
}

ScoreMatrix ScoreMatrix::FromRows(const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) throw Error("ScoreMatrix::FromRows: no rows, expected at least 1 run");
  std::vector<double> values;
  for (std::size_t run = 0; run < rows.size(); ++run) {
    if (rows[run].size() != rows[0].size()) {
      throw Error("ScoreMatrix::FromRows: row " + std::to_string(run) + " has " +
                  std::to_string(rows[run].size()) + " tasks and row 0 has " +
                  std::to_string(rows[0].size()) + ", expected equal row lengths");
    }
    values.insert(values.end(), rows[run].begin(), rows[run].end());
  }
  return ScoreMatrix(rows.size(), rows[0].size(), std::move(values));
}

ScoreMatrix ScoreMatrix::SingleTask(std::span<const double> runs) {
  return ScoreMatrix(runs.size(), 1, std::vector<double>(runs.begin(), runs.end()));
}

std::vector<double> ScoreMatrix::Task(std::size_t task) const {
  if (task >= tasks_) {
    throw Error("ScoreMatrix::Task: task " + std::to_string(task) + ", expected below " +
                std::to_string(tasks_));
  }
  std::vector<double> column(runs_);
  for (std::size_t run = 0; run < runs_; ++run) column[run] = at(run, task);
  return column;
}

}  // namespace ltt
