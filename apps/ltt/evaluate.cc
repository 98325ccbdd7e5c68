// ltt evaluate: greedy, non-learning games with a saved policy; the model-selection
// statistics of the paper (mean, SD, CV, mean |TD-error %|).
#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "domain_option.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "seed_option.h"

namespace ltt::cli {
namespace {

struct EvaluateOptions {
  std::string policy, domain;
  int episodes = 500;
  std::uint64_t seed = 1;
  bool json = false;
};

void RunEvaluate(const EvaluateOptions& o) {
  const Policy policy = ReadPolicy(o.policy, {}, FileDomains());
  // the policy says its domain; --domain may add the domain's parameters (a tiling seed)
  const std::shared_ptr<const Domain> domain =
      MakeDomain(o.domain.empty() ? policy.domain : o.domain);
  if (domain->name() != policy.domain)
    throw Error(o.policy + ": a policy for " + policy.domain + ", not for --domain " +
                domain->name());
  const std::unique_ptr<Environment> env_owner = domain->MakeEnvironment({policy.features});
  Environment& env = *env_owner;
  // a plain reference file does not say its algorithm: its TD error is that of Q-learning
  const std::string algorithm = policy.algorithm == "unknown" ? "q" : policy.algorithm;
  auto learner = LearnerFromPolicy(*domain, policy);
  const EvaluationStats s = Evaluate(env, *learner, 0, o.episodes, o.seed);
  if (o.json) {
    nlohmann::json j = {{"policy", o.policy},
                        {"domain", domain->name()},
                        {"features", policy.features},
                        {"episodes", o.episodes},
                        {"seed", o.seed},
                        {"mean", s.mean},
                        {"sd", s.sd},
                        {"median", s.median},
                        {"cv", s.cv},
                        {"mean_abs_td_error_pct", s.mean_abs_td_error_pct},
                        {"mean_length", s.mean_length}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("policy {} ({} features, {}), {} greedy games, seed {}\n", o.policy, policy.features,
             algorithm, o.episodes, o.seed);
  fmt::print("score   mean {:.2f}  sd {:.2f}  median {:.1f}  cv {:.3f}\n", s.mean, s.sd, s.median,
             s.cv);
  fmt::print("TD error  mean |delta/Q| {:.3f} %\n", s.mean_abs_td_error_pct);
  fmt::print("length  mean {:.1f} steps\n", s.mean_length);
}

}  // namespace

void AddEvaluate(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Evaluate a saved policy greedily");
  cmd->add_option("--policy", o->policy, "Policy file (ltt or plain reference format)")
      ->required()
      ->check(CLI::ExistingFile);
  AddDomainOption(cmd, o->domain)
      ->description("Domain NAME[:key=value,...] (default: the policy's; ltt list shows them)");
  // every game's score is kept for the median and SD: 8 bytes a game, 80 MB at most
  cmd->add_option("--episodes", o->episodes, "Games")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunEvaluate(*o); });
}

}  // namespace ltt::cli
