// A short-trained acting policy for the registry's enumerating tests: Q(lambda) on one view
// of a domain, with the domain's own student parameters and value form.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/learn/domain.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"

namespace ltt::testing {

inline Policy TrainActingPolicy(const Domain& domain, const std::string& view, std::uint64_t seed,
                                int episodes) {
  auto env = domain.MakeEnvironment({view});
  auto learner =
      MakeLearner("q", env->ViewSize(0), domain.StudentParams("q"), domain.StudentValueForm(view));
  Student student(*learner, 0);
  const RunSeeds seeds{seed};
  Rng rng(seeds.Exploration());
  TrainingProtocol protocol;
  protocol.episodes = episodes;
  protocol.eval_every = 0;
  Train(*env, student, protocol, seeds, rng);
  Policy p = Policy::FromLearner(*learner, view);
  p.domain = domain.name();
  return p;
}

}  // namespace ltt::testing
