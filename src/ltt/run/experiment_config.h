// Experiment files (TOML): what to train and compare, how often, at what scale.
// Every key, its default and its meaning are documented in docs/experiments.md; this
// header mirrors it. Loading applies a named scale ([scale.NAME] tables of dotted-key
// overrides), then command-line key=value overrides, then validates everything once:
// unknown keys, wrong types and out-of-range values are errors "file:line: key: what".
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ltt/run/teacher_training_spec.h"
#include "ltt/run/trial_spec.h"

namespace ltt {

struct ActingBlock {  // [[acting]]: an acting policy, trained or given
  std::string name;
  std::string file;       // a given policy file (then nothing is trained)
  std::string file_text;  // its contents, read at load time
  std::string learner = "q";
  std::string features = "custom";
  int episodes = 1000;   // training episodes
  int count = 1;         // independent instances (different seeds)
  int eval_games = 500;  // greedy games for mean / SD / CV / TD-error %
  // "each": every instance is a policy of its own; "best": the instance with the highest
  // evaluation mean (ties: the lowest index) is the one every user gets (the reference
  // harness's "find best teacher"; docs/experiments.md, "Selecting the best instance")
  std::string select = "each";
  // alpha, epsilon, gamma, lambda, beta (learn/learner_param_schema.h): the domain's acting
  // settings for the learner unless the block gives them
  LearnerParams params;
};

struct TeacherBlock {  // [[teacher]]: a learned teacher trained before the arms
  std::string name;
  std::string acting;  // an [[acting]] name (instance 0, or the selected one)
  // The block's keys, read straight into the training: kind, intention, student (on the
  // experiment's domain), sessions, horizon, span, budget, epsilon (epsilon_start: Q-Teaching's
  // and the linear forms' rate at the first session, decaying to 0; the tiled form's
  // constant rate, default 0.0001) and the teacher's own settings (options, starting from
  // the kind's training defaults, DefaultTeachingConfig). Its domain and acting policy are
  // each job's.
  TeacherTrainingSpec training;
  // candidates and validation_trials; the validation students train for [protocol]'s episodes
  TeacherSelection selection;
};

struct ArmBlock {  // [[arm]]: one condition, run for every trial index
  std::string name;
  std::string panel = "default";  // arms compared together in the statistics
  std::string learned;            // a [[teacher]] name (for a learned teacher)
  std::string acting;             // an [[acting]] name (needed unless teacher = none)
  bool acting_per_trial = false;  // trial i uses acting instance i (mod count)
  // The block's keys, read straight into the trial: student (on the experiment's domain),
  // teacher, budget, intention, update_acting, and [protocol]. Its domain, acting policy and
  // learned teacher's file are each job's.
  TrialSpec trial;
};

struct ExperimentConfig {
  std::string name;
  std::string scale;  // the scale applied, "" for none
  std::uint64_t seed = 1;
  int trials = 30;
  std::string rules = "paper";    // Pac-Man's rule set
  std::string domain = "pacman";  // a domain spec, NAME[:key=value,...] (the registry's)
  int episodes = 1000, eval_every = 10, eval_games = 30;  // [protocol]
  std::vector<ActingBlock> acting;
  std::vector<TeacherBlock> teachers;
  std::vector<ArmBlock> arms;

  std::string resolved_text;  // the fully resolved config, as TOML (stored with results)
  std::string hash;           // hex digest of resolved_text

  // The domain, with Pac-Man's rules from `rules`.
  std::shared_ptr<const Domain> MakeDomain() const;
  const ActingBlock* FindActing(const std::string& n) const;
  const TeacherBlock* FindTeacher(const std::string& n) const;
};

// The most jobs an experiment may plan (trials x arms, plus its acting-policy and teacher
// jobs): each is a record in the store; far above any real experiment (the paper's largest
// has a few thousand).
inline constexpr std::int64_t kMaxJobs = 1000000;

// Loads and validates (ltt::Error naming the file for more than kMaxJobs jobs). `scale` may be
// empty; overrides are "dotted.key=value" strings whose values are TOML values (numbers,
// true/false, "strings"; a bare word is taken as a string).
ExperimentConfig LoadExperiment(const std::string& path, const std::string& scale = "",
                                const std::vector<std::string>& overrides = {});

std::string HexDigest(const std::string& text);  // 64-bit FNV-1a, 16 hex digits

}  // namespace ltt
