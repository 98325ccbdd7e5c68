#include "teach_cohort.h"

#include <fmt/core.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ltt/core/error.h"
#include "ltt/run/cohort_trial.h"

namespace ltt::cli {

void RunTeachCohort(const TrialSpec& c, int students, std::uint64_t seed, const CohortOutput& out) {
  const BudgetSharing sharing =
      out.sharing == "shared" ? BudgetSharing::kShared : BudgetSharing::kEach;
  const auto start = std::chrono::steady_clock::now();
  const CohortResult r = RunCohortTrial(c, students, sharing, seed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t i = 0; i < r.students.size(); ++i)
    if (r.students[i].diverged)
      throw Error(
          fmt::format("student {}: training diverged (NaN or infinite weight) in episode "
                      "{} (seed {})",
                      i, r.students[i].diverged_episode, seed));
  double mean = 0.0;
  for (const TeachingTrialResult& s : r.students) mean += s.average_score;
  mean /= static_cast<double>(r.students.size());
  if (out.json) {
    nlohmann::json each = nlohmann::json::array();
    for (const TeachingTrialResult& s : r.students) {
      nlohmann::json j = {{"average_score", s.average_score},
                          {"mean_training_score", s.mean_training_score},
                          {"advice_used", s.advice_used}};
      j["budget_finish_episode"] = s.budget_finish_episode
                                       ? nlohmann::json(*s.budget_finish_episode)
                                       : nlohmann::json(nullptr);
      each.push_back(j);
    }
    nlohmann::json j = {{"student", out.student},
                        {"teacher", out.teacher},
                        {"intention", out.intention},
                        {"budget", c.budget},
                        {"budget_sharing", out.sharing},
                        {"students", students},
                        {"episodes", c.protocol.episodes},
                        {"seed", seed},
                        {"mean_average_score", mean},
                        {"advice_used", r.advice_used},
                        {"per_student", each},
                        {"seconds", seconds}};
    j["shared_finish_episode"] = r.shared_finish_episode ? nlohmann::json(*r.shared_finish_episode)
                                                         : nlohmann::json(nullptr);
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{} students {} taught by {} (intention {}), budget {} {}, {} episodes, seed {}\n",
             students, out.student, out.teacher, out.intention, c.budget,
             sharing == BudgetSharing::kShared ? "shared by the cohort" : "per student",
             c.protocol.episodes, seed);
  for (std::size_t i = 0; i < r.students.size(); ++i) {
    const TeachingTrialResult& s = r.students[i];
    fmt::print("student {:<4}  average score {:10.2f}  advice {:6}", i, s.average_score,
               s.advice_used);
    if (s.budget_finish_episode)
      fmt::print("  budget spent in episode {}", *s.budget_finish_episode);
    fmt::print("\n");
  }
  fmt::print("cohort        average score {:10.2f}  advice {:6}\n", mean, r.advice_used);
  fmt::print("time          {:.1f} s\n", seconds);
}

}  // namespace ltt::cli
