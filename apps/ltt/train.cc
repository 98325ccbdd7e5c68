// ltt train: train a learner on a domain (Ms. Pac-Man unless --domain says otherwise) and
// save its policy (optionally with the paper's learning curve: 30 greedy test games before
// training and every 10 episodes).
#include <fmt/core.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "domain_option.h"
#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/core/text_file.h"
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
  std::optional<double> alpha, epsilon, gamma, lambda, beta;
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
  if (o.alpha) params.alpha = *o.alpha;
  if (o.epsilon) params.epsilon = *o.epsilon;
  if (o.gamma) params.gamma = *o.gamma;
  if (o.lambda) params.lambda = *o.lambda;
  if (o.beta) params.beta = *o.beta;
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
  cmd->add_option("--alpha", o->alpha, "Step size (default on Pac-Man 0.001)");
  cmd->add_option("--epsilon", o->epsilon, "Exploration probability (default on Pac-Man 0.05)");
  cmd->add_option("--gamma", o->gamma, "Discount (default on Pac-Man 0.999)");
  cmd->add_option("--lambda", o->lambda, "Trace decay (default on Pac-Man: sarsa 0.9, q 0.7, r 0)");
  cmd->add_option("--beta", o->beta,
                  "Average-reward step size for R-learning (default on Pac-Man 0.0001)");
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
    auto add = [&](const char* name, const std::optional<double>& v) {
      if (v) o->command_line += fmt::format(" --{} {}", name, *v);
    };
    add("alpha", o->alpha);
    add("epsilon", o->epsilon);
    add("gamma", o->gamma);
    add("lambda", o->lambda);
    add("beta", o->beta);
    (void)app;
    RunTrain(*o);
  });
}

}  // namespace ltt::cli
