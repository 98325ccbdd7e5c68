// Where does a teacher spend a small budget in the gridworld? T seeded teaching trials of a
// fresh tabular Sarsa student each, advised with the exact optimal policy by a teacher made
// from a spec ("early", "importance:t=20", ...), counting the advised cells, the cells of the
// student's training decisions and the episodes that ended in the damaging cell; the counts
// are summed over the trials and the learning curves averaged. Trial t uses the same seeds
// for every teacher, so teachers are compared on the same episodes' random numbers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ltt/domains/gridworld/advice_map_teacher.h"
#include "ltt/learn/training.h"

namespace ltt {

struct AdviceMapSetup {
  int trials = 10;
  TrainingProtocol protocol{.episodes = 200, .eval_every = 10, .eval_games = 10};
  int budget = 50;
  double slip = GridworldLayout::kDefaultSlip;
  std::uint64_t seed = 1;
};

struct AdviceMapResult {
  std::string teacher;  // the spec as given
  int trials = 0;
  AdviceCounts counts{};  // summed over the trials
  long advice_used = 0;   // summed over the trials; equals the sum of the counts
  // mean over the trials of each evaluation point's mean greedy score; sd_score is the
  // standard deviation of those trial means
  std::vector<EvaluationPoint> mean_curve;
  // each trial's average score: the mean of its evaluation points after training began
  std::vector<double> trial_scores;
  std::vector<double> trial_training_scores;  // each trial's mean training-episode score
  std::vector<int> trial_advice;              // each trial's advice used
  // each trial's 1-based training episode in which the budget ran out, 0 if it lasted
  std::vector<int> trial_budget_finish;
  // each trial's training episodes that ended in the damaging cell: the robot's damage
  // while it learned
  std::vector<int> trial_damaged;
  // by training episode, summed over the trials: how many ended in the damaging cell
  std::vector<int> damaged_by_episode;
  // the cells of the student's training decisions (evaluation games not counted), summed
  // over the trials: where it went, advised or not
  AdviceCounts visits{};
};

// Whether an episode with this return ended in the damaging cell. Exact for this layout: a
// truncated episode returns -100, one that reaches the goal at least +1, and the damaging
// cell is 10 moves from the start, so damage returns -109 or less.
inline bool EndedInDamage(double episode_return) { return episode_return < -100.0; }

// Throws ltt::Error for a bad spec or setup (as ParseTeacherSpec and MakeTeacher do).
AdviceMapResult RunAdviceMap(const std::string& teacher_spec, const AdviceMapSetup& setup);

}  // namespace ltt
