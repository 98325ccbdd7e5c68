// The hint system's teacher goes through the same advising session as a training run's: a
// teacher registered at run time hints at every other state (from the first) under play's budget,
// and its after-decision hook hears the move the player's command made, which in hint mode is the
// player's key (a hint may be ignored) and in obey mode the hint.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "ltt/registry/registry.h"
#include "play/play_session.h"
#include "play_test_config.h"

namespace ltt::play {
namespace {

struct Decision {
  std::vector<int> legal;  // the environment's move ids, in the context's order
  int best = 0;
  bool hinted = false;
  int executed = -1;  // the move id the hook was told of
};
std::vector<Decision>* g_decisions = nullptr;  // what the registered teacher saw

class EveryOther final : public Teacher {
 public:
  std::string name() const override { return "every-other-test"; }
  bool ShouldAdvise(const AdviceContext& c, Rng& /*rng*/) override {
    Decision d;
    for (int i = 0; i < c.acting.num_actions(); ++i) d.legal.push_back(c.acting.action(i));
    d.best = c.acting.action(c.values.best);
    d.hinted = g_decisions->size() % 2 == 0;
    g_decisions->push_back(d);
    return d.hinted;
  }
  void AfterDecision(int executed, bool advised) override {
    Decision& d = g_decisions->back();
    EXPECT_EQ(advised, d.hinted);
    d.executed = d.legal[static_cast<std::size_t>(executed)];
  }
};

void RegisterOnce() {
  static const bool registered = [] {
    TeacherEntry e;
    e.name = "every-other-test";
    e.summary = "hints at every other state from the first (a test's)";
    e.make = [](const ParamValues&, const TeacherFile*) { return std::make_unique<EveryOther>(); };
    RegisterTeacher(std::move(e));
    return true;
  }();
  (void)registered;
}

std::vector<Decision> Play(HintMode mode, Move key) {
  RegisterOnce();
  std::vector<Decision> decisions;
  g_decisions = &decisions;
  PlaySession s(testing::TestConfig("every-other-test", 6, mode), 1, "p");
  s.SetKey(key);
  for (int i = 0; i < 40 && s.Step(); ++i) {
  }
  EXPECT_EQ(s.budget_left(), 0);
  g_decisions = nullptr;
  return decisions;
}

TEST(HintAdvisor, TheHookHearsTheMoveThePlayerMade) {
  int told = 0, ignored = 0;
  for (const Move key : kDirections) {  // a player holding one key, whatever the hints say
    const std::vector<Decision> decisions = Play(HintMode::kHint, key);
    ASSERT_EQ(decisions.size(), 11u);  // asked until the sixth hint, never after
    for (const Decision& d : decisions) {
      if (d.executed < 0) continue;  // Pac-Man stood still (a wall ahead): no move was made
      ++told;
      const bool key_legal = std::find(d.legal.begin(), d.legal.end(), Index(key)) != d.legal.end();
      if (key_legal) {
        EXPECT_EQ(d.executed, Index(key));
      }
      if (d.hinted && d.executed != d.best) ++ignored;
    }
  }
  EXPECT_GT(told, 0);
  EXPECT_GT(ignored, 0);  // a hint the player did not follow: the hook hears the player's move
}

TEST(HintAdvisor, InObeyModeTheHintIsWhatWasExecuted) {
  for (const Decision& d : Play(HintMode::kObey, Move::kLeft))
    if (d.hinted) {
      EXPECT_EQ(d.executed, d.best);
    }
}

}  // namespace
}  // namespace ltt::play
