// Every-N-Steps (the paper's Every-4-Steps): advise when the number of decisions already
// taken in the current episode is a multiple of N, so the first decision of every episode
// is advised (the phase rule of the reference's human-study snapshot).
#pragma once

#include "ltt/core/check.h"
#include "ltt/teach/teacher.h"

namespace ltt {

class EveryNSteps final : public Teacher {
 public:
  explicit EveryNSteps(int n = 4) : n_(n) { LTT_CHECK_GE(n, 1); }
  std::string name() const override { return "every"; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    return c.episode_step % n_ == 0;
  }

 private:
  int n_;
};

}  // namespace ltt
