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

namespace ltt {

class Domain;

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
  double alpha = 0.001, epsilon = 0.05, gamma = 0.999, lambda = 0.0, beta = 0.0001;
};

struct TeacherBlock {  // [[teacher]]: a learned teacher trained before the arms
  std::string name;
  std::string kind = "qteach-off";  // qteach-off | qteach-on | zimmer
  std::string intention = "unknown";
  std::string student = "sarsa:depth";
  std::string acting;  // an [[acting]] name (instance 0, or the selected one)
  int sessions = 500, horizon = 500, span = 1000, budget = 1000;
  // exploration: Q-Teaching's (and the linear forms') rate at the first session, decaying
  // linearly to 0; the tiled form's constant rate (default 0.0001)
  double epsilon = 0.5;
  // the teacher's own learner; every field below starts from the kind's training defaults
  // (DefaultTeachingConfig, applied when the block is read)
  double alpha = 0.002, gamma = 0.999, lambda = 0.9;
  double gap_feature = 0.0;    // > 0: the importance gap / this joins the teaching state; "auto"
  bool acting_state = true;    // the acting policy's features of a* in the teaching state
  bool budget_feature = true;  // the budget left in the teaching state (the paper's f2)
  std::string value_form = "separate";  // separate | shared (Q(advise) = V + A)
  int budget_tiles = 0;                 // > 0: f2 as that many + 1 hat functions over b / B
  bool intention_one_hot = false;       // f4 as the announced action one-hot (else the indicator)
  int tilings = 8, episode_bins = 30, advice_bins = 16;  // the tiled form's (Zimmer's) state
  bool keep_best = false;     // the best of greedy sessions after each learning one is kept
  int candidates = 5;         // teachers trained, the best by validation kept
  int validation_trials = 3;  // validation students per candidate (the protocol's episodes)
};

struct ArmBlock {  // [[arm]]: one condition, run for every trial index
  std::string name;
  std::string panel = "default";  // arms compared together in the statistics
  std::string student = "sarsa:depth";
  std::string teacher = "none";   // teacher spec; learned kinds need `learned`
  std::string learned;            // a [[teacher]] name
  std::string acting;             // an [[acting]] name (needed unless teacher = none)
  bool acting_per_trial = false;  // trial i uses acting instance i (mod count)
  int budget = 1000;
  std::string intention = "unknown";
  bool update_acting = false;  // learn the acting policy while teaching (off: frozen)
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
