// Scores of one algorithm as a runs x tasks matrix, rliable's layout: entry (run, task) is
// the score of independent run `run` on task `task`. Tasks are the bootstrap's strata.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace ltt {

class ScoreMatrix {
 public:
  // values in row-major order (all tasks of run 0, then run 1, ...). Needs runs >= 1,
  // tasks >= 1, runs * tasks finite values; throws ltt::Error otherwise.
  ScoreMatrix(std::size_t runs, std::size_t tasks, std::vector<double> values);

  // rows[run][task]; every row must have the same, non-zero length.
  static ScoreMatrix FromRows(const std::vector<std::vector<double>>& rows);
  // One task: the runs' scores as a single column.
  static ScoreMatrix SingleTask(std::span<const double> runs);

  std::size_t runs() const { return runs_; }
  std::size_t tasks() const { return tasks_; }
  double at(std::size_t run, std::size_t task) const { return values_[run * tasks_ + task]; }
  // All entries, row-major.
  std::span<const double> values() const { return values_; }
  // The runs' scores on one task.
  std::vector<double> Task(std::size_t task) const;

 private:
  std::size_t runs_;
  std::size_t tasks_;
  std::vector<double> values_;
};

}  // namespace ltt
