// Episodes, evaluation and the paper's training protocol, for any Agent and Environment.
// Protocol (the paper's, as its reference harness runs it): evaluate before training, then
// after every `eval_every`
// training episodes, each evaluation being `eval_games` greedy, non-learning episodes.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "ltt/learn/agent.h"

namespace ltt {

struct EpisodeResult {
  double score = 0.0;
  int length = 0;
};

// Seeds of one run: training episode e and evaluation game i of point p get their own
// streams, so adding evaluations never changes the training games.
struct RunSeeds {
  std::uint64_t root = 0;
  std::uint64_t TrainingEpisode(int e) const {
    return DeriveSeed(root, static_cast<std::uint64_t>(e), 11);
  }
  std::uint64_t EvaluationGame(int point, int game) const {
    return DeriveSeed(DeriveSeed(root, static_cast<std::uint64_t>(point), 12),
                      static_cast<std::uint64_t>(game));
  }
  std::uint64_t Exploration() const { return DeriveSeed(root, 0, 13); }
};

EpisodeResult RunEpisode(Environment& env, Agent& agent, bool test, std::uint64_t episode_seed,
                         Rng& rng);

struct EvaluationPoint {
  int episodes = 0;  // training episodes done before this evaluation
  double mean_score = 0.0;
  double sd_score = 0.0;
};

// The curve as CSV (episodes,mean_score,sd_score; numbers exact), as train and teach write it.
std::string CurveCsv(const std::vector<EvaluationPoint>& curve);

struct TrainingProtocol {
  int episodes = 1000;
  int eval_every = 10;  // 0: no curve
  int eval_games = 30;
};

struct TrainingResult {
  std::vector<EvaluationPoint> curve;
  std::vector<EpisodeResult> training;  // one per training episode
};

// Called after every training episode with the number done so far.
using ProgressFn = std::function<void(int done)>;

TrainingResult Train(Environment& env, Agent& agent, const TrainingProtocol& protocol,
                     const RunSeeds& seeds, Rng& rng, const ProgressFn& progress = {});

// Greedy evaluation of a learner: the paper's model-selection statistics (mean, SD, CV,
// TD-error %; docs/decisions.md, "Learners").
struct EvaluationStats {
  int episodes = 0;
  double mean = 0, sd = 0, median = 0, cv = 0;
  double mean_abs_td_error_pct = 0;  // mean |delta_t / Q(s_t, a_t)| * 100 over steps with Q != 0
  double mean_length = 0;
  std::vector<double> scores;
};

// With `gaps`, the importance gap max_a Q(s,a) - min_a Q(s,a) over the legal moves of every
// state the games visit is appended to it.
EvaluationStats Evaluate(Environment& env, Learner& learner, int view, int episodes,
                         std::uint64_t seed, std::vector<double>* gaps = nullptr);

}  // namespace ltt
