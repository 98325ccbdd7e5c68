// ltt train: train a learner on a domain (Ms. Pac-Man unless --domain says otherwise) and
// save its policy (optionally with the paper's learning curve: 30 greedy test games before
// training and every 10 episodes).
#include <fmt/core.h>

#include <array>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "domain_option.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/core/text_file.h"
#include "ltt/learn/learner_param_schema.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "progress.h"
#include "seed_option.h"

namespace ltt::cli {
namespace {

struct TrainOptions {
  std::string domain = "pacman", learner = "sarsa", features, out, curve;
  // --alpha, --epsilon, ...: one flag per learner parameter, in the schema's order
  std::array<std::optional<double>, kLearnerParamCount> params;
  int episodes = 1000;
  std::uint64_t seed = 1;
  bool json = false;
  std::string command_line;
};

void RunTrain(TrainOptions o) {
  const std::shared_ptr<const Domain> domain = MakeDomain(o.domain);
  if (o.features.empty()) o.features = domain->default_view();
  if (!domain->FindView(o.features))
    throw Error("--features " + Shorten(o.features) + ": " + domain->name() +
                " has no such view (ltt list shows its views)");
  // Pac-Man's defaults are the reference code's; other domains have their own
  LearnerParams params = domain->StudentParams(o.learner);
  for (std::size_t i = 0; i < o.params.size(); ++i)
    if (o.params[i]) params.*LearnerParamFields()[i].member = *o.params[i];
  params.Validate();
  CheckWritable(o.out, "policy file");
  if (!o.curve.empty()) {
    CheckWritable(o.curve, "curve file");
    // one file for both would lose the policy to the curve
    CheckNotSameFile(o.curve, "curve file", {{o.out, "policy file"}});
  }

  const std::unique_ptr<Environment> env_owner = domain->MakeEnvironment({o.features});
  Environment& env = *env_owner;
  auto learner = MakeRegisteredLearner(o.learner, env.ViewSize(0), params,
                                       domain->StudentValueForm(o.features));
  Student student(*learner, 0);
  const RunSeeds seeds{o.seed};
  Rng rng(seeds.Exploration());
  TrainingProtocol protocol;
  protocol.episodes = o.episodes;
  protocol.eval_every = o.curve.empty() ? 0 : 10;
  Progress progress("train", o.episodes);
  const auto start = std::chrono::steady_clock::now();
  const TrainingResult result =
      Train(env, student, protocol, seeds, rng, [&](int done) { progress.Update(done); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!learner->q().AllFinite())
    throw Error("training diverged: a weight is NaN or infinite (seed " + std::to_string(o.seed) +
                ")");

  Policy policy = Policy::FromLearner(*learner, o.features);
  policy.domain = domain->name();
  policy.episodes = o.episodes;
  policy.seed = o.seed;
  policy.command = o.command_line;
  WritePolicy(o.out, policy);
  if (!o.curve.empty()) WriteTextFileAtomically(o.curve, CurveCsv(result.curve), "curve file");

  std::vector<double> scores;
  long steps = 0;
  for (const EpisodeResult& e : result.training) {
    scores.push_back(e.score);
    steps += e.length;
  }
  const Summary s = Summarize(scores);
  const std::size_t tail = std::min<std::size_t>(100, scores.size());
  const Summary last = Summarize(std::span<const double>(scores).last(tail));
  if (o.json) {
    nlohmann::json j = {{"domain", domain->name()},
                        {"learner", o.learner},
                        {"features", o.features},
                        {"episodes", o.episodes},
                        {"seed", o.seed},
                        {"policy", o.out},
                        {"mean_training_score", s.mean},
                        {"mean_last_100", last.mean},
                        {"training_steps", steps},
                        {"seconds", seconds}};
    if (!result.curve.empty()) {
      nlohmann::json curve = nlohmann::json::array();
      for (const EvaluationPoint& p : result.curve)
        curve.push_back(
            {{"episodes", p.episodes}, {"mean_score", p.mean_score}, {"sd_score", p.sd_score}});
      j["curve"] = curve;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("trained {} on {} features for {} episodes (seed {}) in {:.1f} s\n", o.learner,
             o.features, o.episodes, o.seed, seconds);
  fmt::print("training score: mean {:.1f}, last {} episodes {:.1f}\n", s.mean, tail, last.mean);
  if (!result.curve.empty())
    fmt::print("curve: {} points, first {:.1f}, last {:.1f} -> {}\n", result.curve.size(),
               result.curve.front().mean_score, result.curve.back().mean_score, o.curve);
  fmt::print("policy written to {}\n", o.out);
}

}  // namespace

void AddTrain(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Train a learner on a domain (default Ms. Pac-Man), save its policy");
  AddDomainOption(cmd, o->domain);
  cmd->add_option("--learner", o->learner, "sarsa, q (Watkins Q(lambda)) or r (R-learning)")
      ->check(CLI::IsMember(LearnerNames()))
      ->capture_default_str();
  cmd->add_option("--features", o->features,
                  "Feature view (default: the domain's; Pac-Man: custom or depth)");
  for (std::size_t i = 0; i < o->params.size(); ++i) {
    const LearnerParamField& f = LearnerParamFields()[i];
    cmd->add_option("--" + std::string(f.key), o->params[i],
                    std::string(f.meaning) + " (default: the domain's for the learner)");
  }
  cmd->add_option("--episodes", o->episodes, "Training episodes")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--out", o->out, "Policy file to write")->required();
  cmd->add_option("--curve", o->curve,
                  "Write the learning curve (CSV) here, using the paper's protocol");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, &app] {
    // record how to regenerate the policy in the file itself
    o->command_line =
        "ltt train" + (o->domain != "pacman" ? " --domain " + o->domain : std::string()) +
        " --learner " + o->learner +
        (o->features.empty() ? std::string() : " --features " + o->features) + " --episodes " +
        std::to_string(o->episodes) + " --seed " + std::to_string(o->seed);
    for (std::size_t i = 0; i < o->params.size(); ++i)
      if (o->params[i])
        o->command_line += fmt::format(" --{} {}", LearnerParamFields()[i].key, *o->params[i]);
    (void)app;
    RunTrain(*o);
  });
}

}  // namespace ltt::cli
