#include "ltt/domains/pacman/pacman_domain.h"

#include <algorithm>

#include "ltt/core/error.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/domains/pacman/pacman_environment.h"

namespace ltt {

PacmanDomain::PacmanDomain(const Rules& rules) : rules_(rules) {
  rules_.Validate();
  views_ = {{"depth", FeatureSetSize("depth"), false,
             "the paper's low-asymptote features: pills, power pills and ghosts by depth"},
            {"custom", FeatureSetSize("custom"), false,
             "the paper's high-asymptote features (Torrey & Taylor's seven)"}};
}

std::unique_ptr<Environment> PacmanDomain::MakeEnvironment(
    const std::vector<std::string>& views) const {
  for (const std::string& v : views)
    if (!FindView(v)) throw Error("pacman: no feature view '" + v + "' (expected depth or custom)");
  auto game = std::make_shared<const Game>(Maze::A(), rules_);
  return std::make_unique<PacmanEnvironment>(game, std::make_shared<StandardGhosts>(), views);
}

std::string PacmanDomain::PlainFileView(std::size_t weights) const {
  for (const ViewInfo& v : views_)
    if (static_cast<std::size_t>(v.features) == weights) return v.name;
  return "";
}

LearnerParams PacmanDomain::ActingParams(const std::string& /*algorithm*/) const {
  LearnerParams p;
  p.alpha = 0.001;
  p.epsilon = 0.05;
  p.gamma = 0.999;
  p.lambda = 0.0;
  p.beta = 0.0001;
  return p;
}

double PacmanDomain::ZimmerEpisodeReward(double score, const double* recent_mean) const {
  return recent_mean ? std::max(0.0, (score - *recent_mean) / 100.0) : 0.0;
}

}  // namespace ltt

namespace ltt {

DomainEntry PacmanDomainEntry() {
  DomainEntry e;
  e.name = "pacman";
  e.summary = "Ms. Pac-Man, maze A, the standard ghosts (the paper's domain)";
  e.score_unit = "game points";
  e.params = {ParamSpec::Text("rules", "paper", {"paper", "human-study"},
                              "the rule set: the paper's, or the human-study fork")};
  e.make = [](const ParamValues& p) {
    return std::make_unique<PacmanDomain>(Rules::Named(p.Text("rules")));
  };
  return e;
}

}  // namespace ltt
