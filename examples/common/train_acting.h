// A short acting policy for the examples: Q-learning on one view of a domain for a few
// episodes. Its advice is poor, which does not matter here: the examples check that a
// teacher, learner or domain plugs in, not how well the advice helps.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/learn/agent.h"
#include "ltt/learn/domain.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"

namespace ltt::examples {

inline Policy TrainActing(const Domain& domain, const std::string& view, std::uint64_t seed,
                          int episodes = 3) {
  auto env = domain.MakeEnvironment({view});
  auto learner = MakeRegisteredLearner("q", env->ViewSize(0), domain.StudentParams("q"),
                                       domain.StudentValueForm(view));
  Student student(*learner, 0);
  const RunSeeds seeds{seed};
  Rng rng(seeds.Exploration());
  TrainingProtocol protocol;
  protocol.episodes = episodes;
  protocol.eval_every = 0;
  Train(*env, student, protocol, seeds, rng);
  Policy policy = Policy::FromLearner(*learner, view);
  policy.domain = domain.name();  // RunTrial checks the policy belongs to the domain
  return policy;
}

}  // namespace ltt::examples
