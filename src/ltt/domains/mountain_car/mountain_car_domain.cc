#include "ltt/domains/mountain_car/mountain_car_domain.h"

#include <algorithm>

#include "ltt/core/error.h"
#include "ltt/domains/mountain_car/mountain_car.h"
#include "ltt/domains/mountain_car/mountain_car_student.h"

namespace ltt {

MountainCarDomain::MountainCarDomain(MountainCarTiling tiling) : tiling_(tiling) {
  const MountainCarEnvironment probe(tiling_);
  views_ = {{"tiles", probe.ViewSize(0), true,
             "8 seeded tilings of 16 x 16 tiles over (position, velocity), crossed with the "
             "action"}};
}

int MountainCarDomain::episode_limit() const { return MountainCarLimits::kMaxSteps; }

std::unique_ptr<Environment> MountainCarDomain::MakeEnvironment(
    const std::vector<std::string>& views) const {
  if (views.size() != 1 || views[0] != "tiles")
    throw Error("mountain-car: its one feature view is 'tiles'");
  return std::make_unique<MountainCarEnvironment>(tiling_);
}

LearnerParams MountainCarDomain::StudentParams(const std::string& algorithm) const {
  LearnerParams p = MountainCarStudentParams(tiling_);
  if (algorithm == "r") p.beta = LearnerParams::Defaults("r").beta;
  return p;
}

ValueForm MountainCarDomain::StudentValueForm(const std::string& /*view*/) const {
  return MountainCarValueForm(tiling_);
}

double MountainCarDomain::ZimmerEpisodeReward(double score, const double* /*recent_mean*/) const {
  // the score is minus the steps taken; fewer than the limit means the goal was reached
  const double steps = -score;
  if (steps >= MountainCarLimits::kMaxSteps) return 0.0;
  return std::clamp(500.0 - 0.9 * steps, 50.0, 500.0);
}

}  // namespace ltt

namespace ltt {

DomainEntry MountainCarDomainEntry() {
  DomainEntry e;
  e.name = "mountain-car";
  e.summary = "Mountain Car as Zimmer, Viappiani & Weng (2014) ran it, tile-coded";
  e.score_unit = "return: -1 a step";
  e.params = {ParamSpec::Whole("tiling_seed", 1, 0, 1e15,
                               "the seed of the tilings' random offsets (a policy is only valid "
                               "with its own)"),
              ParamSpec::Text("timeout", "terminal", {"terminal", "bootstrap"},
                              "the 500-step time-out: terminal for the student's update, or "
                              "bootstrapped through (Zimmer's students)")};
  e.make = [](const ParamValues& p) {
    MountainCarTiling t;
    t.seed = static_cast<std::uint64_t>(p.Number("tiling_seed"));
    t.bootstrap_timeout = p.Text("timeout") == "bootstrap";
    return std::make_unique<MountainCarDomain>(t);
  };
  return e;
}

}  // namespace ltt
