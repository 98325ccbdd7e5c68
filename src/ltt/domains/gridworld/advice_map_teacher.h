// Where a teacher spends its interventions: a decorator that forwards every call to any
// teacher and, each time that teacher advises, counts the cell the robot is in. The advised
// student spends one piece of budget on every "yes" (it asks only while budget is left), so
// the counts sum to the advice used.
#pragma once

#include <array>
#include <string>

#include "ltt/domains/gridworld/gridworld_environment.h"
#include "ltt/teach/teacher.h"

namespace ltt {

using AdviceCounts = std::array<long, GridworldLayout::kCells>;  // by CellIndex

class AdviceMapTeacher final : public Teacher {
 public:
  // Both must outlive this teacher; `env` is the environment the student is trained in.
  AdviceMapTeacher(Teacher& inner, const GridworldEnvironment& env) : inner_(inner), env_(env) {}

  std::string name() const override { return inner_.name(); }
  bool needs_intention() const override { return inner_.needs_intention(); }
  bool observes_whole_run() const override { return inner_.observes_whole_run(); }
  void BeginStudentEpisode(int episode) override { inner_.BeginStudentEpisode(episode); }
  bool ShouldAdvise(const AdviceContext& context, Rng& rng) override;
  void AfterDecision(int executed, bool advised) override {
    inner_.AfterDecision(executed, advised);
  }
  void AfterStudentStep(double reward, bool episode_end) override {
    inner_.AfterStudentStep(reward, episode_end);
  }
  void EndStudentEpisode(double score) override { inner_.EndStudentEpisode(score); }
  void EndSession() override { inner_.EndSession(); }

  const AdviceCounts& counts() const { return counts_; }
  long total() const;

 private:
  Teacher& inner_;
  const GridworldEnvironment& env_;
  AdviceCounts counts_{};
};

}  // namespace ltt
