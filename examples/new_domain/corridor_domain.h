// The corridor (corridor_environment.h) as a domain the registry can hold: its two views,
// the default one students use, the episode limit, how students start, and what Zimmer's
// learned teacher is rewarded with. Parameters: length and slip.
#pragma once

#include "ltt/learn/domain.h"

namespace ltt::examples {

class CorridorDomain final : public Domain {
 public:
  CorridorDomain(int length, double slip);
  std::string name() const override { return "corridor"; }
  const std::vector<ViewInfo>& views() const override { return views_; }
  std::string default_view() const override { return "table"; }
  int episode_limit() const override { return 4 * length_; }
  std::unique_ptr<Environment> MakeEnvironment(
      const std::vector<std::string>& views) const override;
  LearnerParams StudentParams(const std::string& algorithm) const override;
  ValueForm StudentValueForm(const std::string& view) const override;
  // Zimmer's teacher: the student's own rewards are its progress (as on the gridworld); an
  // episode's end adds nothing more.
  double ZimmerStepReward(double student_reward) const override { return student_reward; }
  double ZimmerEpisodeReward(double /*score*/, const double* /*recent_mean*/) const override {
    return 0.0;
  }

 private:
  int length_;
  double slip_;
  std::vector<ViewInfo> views_;
};

// The registry's entry: domain name "corridor", parameters length and slip.
DomainEntry CorridorDomainEntry();

}  // namespace ltt::examples
