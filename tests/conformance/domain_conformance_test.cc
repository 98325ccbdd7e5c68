// CheckDomain: what every registered domain promises the learners and teachers, checked by
// random play under every feature view at once. The tests enumerate the registry, so a new
// domain (or a new choice of a domain's parameter) is checked the moment it is registered:
//   - every state has 1..kMaxActions legal actions, the same ids in the same order under
//     every view, rows of the view's size with finite values (sparse: indices in range);
//   - rewards are finite and add up to the episode's return; an episode is cut off only at
//     the domain's episode limit, and always there;
//   - a saved state loads back exactly, at every step (where the domain saves states);
//   - the same seed and the same moves give the same trajectory, with one view or all;
//   - once warm, resetting, observing and stepping allocate nothing (this binary counts
//     every operator new).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "allocation_counter.h"
#include "ltt/core/error.h"
#include "ltt/core/rng.h"
#include "ltt/registry/registry.h"

namespace ltt {
namespace {

// Every domain with its defaults, and once with each other choice of each of its
// parameters that has choices (Pac-Man's rule sets).
std::vector<std::string> DomainSpecs() {
  std::vector<std::string> specs;
  for (const DomainEntry& d : DomainEntries()) {
    specs.push_back(d.name);
    for (const ParamSpec& p : d.params)
      for (const std::string& choice : p.choices)
        if (choice != p.text_fallback) specs.push_back(d.name + ":" + p.key + "=" + choice);
  }
  return specs;
}

std::vector<std::string> ViewNames(const Domain& domain) {
  std::vector<std::string> names;
  for (const ViewInfo& v : domain.views()) names.push_back(v.name);
  return names;
}

// What one random game showed, in order: under every view each state's action ids and
// rows, then each step's reward and flags. Equal logs are equal trajectories.
using Log = std::vector<double>;

void Record(Environment& env, int views, Observation& obs, Log& log) {
  for (int v = 0; v < views; ++v) {
    env.Observe(v, obs);
    log.push_back(obs.num_actions());
    for (int a = 0; a < obs.num_actions(); ++a) {
      log.push_back(obs.action(a));
      if (obs.sparse())
        for (const int i : obs.active(a)) log.push_back(i);
      else
        for (const double x : obs.features(a)) log.push_back(x);
    }
  }
}

// Plays `episodes` random games from the given seeds, logging everything of `log_views`
// (the first views of the environment).
Log Play(Environment& env, int log_views, std::uint64_t seed, int episodes) {
  Log log;
  Observation obs;
  Rng moves(seed);
  for (int e = 0; e < episodes; ++e) {
    env.Reset(DeriveSeed(seed, static_cast<std::uint64_t>(e)));
    while (!env.terminal()) {
      Record(env, log_views, obs, log);
      env.Observe(0, obs);
      const int action =
          obs.action(static_cast<int>(moves.Below(static_cast<std::uint32_t>(obs.num_actions()))));
      log.push_back(env.Step(action));
      log.push_back(env.truncated());
      log.push_back(env.episode_steps());
    }
    log.push_back(env.episode_return());
  }
  return log;
}

class DomainConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    domain_ = MakeDomain(GetParam());
    views_ = ViewNames(*domain_);
    ASSERT_FALSE(views_.empty());
    ASSERT_NE(domain_->FindView(domain_->default_view()), nullptr);
  }
  std::unique_ptr<Environment> AllViews() const { return domain_->MakeEnvironment(views_); }
  int NumViews() const { return static_cast<int>(views_.size()); }

  std::shared_ptr<const Domain> domain_;
  std::vector<std::string> views_;
};

TEST_P(DomainConformanceTest, ObservationsAreLegalAndTheSameActionsUnderEveryView) {
  const auto env = AllViews();
  for (int v = 0; v < NumViews(); ++v) {
    EXPECT_EQ(env->ViewIndex(views_[static_cast<std::size_t>(v)]), v);
    EXPECT_EQ(env->ViewSize(v), domain_->views()[static_cast<std::size_t>(v)].features);
  }
  EXPECT_EQ(env->ViewIndex("no-such-view"), -1);
  Observation first, obs;
  Rng moves(3);
  long states = 0;
  for (int e = 0; e < 5; ++e) {
    env->Reset(DeriveSeed(17, static_cast<std::uint64_t>(e)));
    while (!env->terminal()) {
      ++states;
      env->Observe(0, first);
      ASSERT_GE(first.num_actions(), 1);
      ASSERT_LE(first.num_actions(), kMaxActions);
      for (int v = 0; v < NumViews(); ++v) {
        const ViewInfo& info = domain_->views()[static_cast<std::size_t>(v)];
        SCOPED_TRACE("view " + info.name + ", episode " + std::to_string(e) + ", step " +
                     std::to_string(env->episode_steps()));
        env->Observe(v, obs);
        ASSERT_EQ(obs.num_actions(), first.num_actions());
        ASSERT_EQ(obs.sparse(), info.sparse);
        ASSERT_EQ(obs.num_features(), info.features);
        for (int a = 0; a < obs.num_actions(); ++a) {
          ASSERT_EQ(obs.action(a), first.action(a)) << "action " << a;
          // an action id appears once
          for (int b = 0; b < a; ++b) ASSERT_NE(obs.action(a), obs.action(b));
          if (obs.sparse()) {
            for (const int i : obs.active(a)) {
              ASSERT_GE(i, 0);
              ASSERT_LT(i, info.features);
            }
          } else {
            for (const double x : obs.features(a)) ASSERT_TRUE(std::isfinite(x));
          }
        }
      }
      env->Step(first.action(
          static_cast<int>(moves.Below(static_cast<std::uint32_t>(first.num_actions())))));
    }
  }
  EXPECT_GT(states, 0);
}

TEST_P(DomainConformanceTest, RewardsAreFiniteAndEpisodesAreCutOnlyAtTheLimit) {
  const auto env = AllViews();
  const int limit = domain_->episode_limit();
  ASSERT_GT(limit, 0);
  Observation obs;
  Rng moves(5);
  for (int e = 0; e < 5; ++e) {
    SCOPED_TRACE("episode " + std::to_string(e));
    env->Reset(DeriveSeed(23, static_cast<std::uint64_t>(e)));
    EXPECT_EQ(env->episode_steps(), 0);
    EXPECT_EQ(env->episode_return(), 0.0);
    EXPECT_FALSE(env->truncated());
    double total = 0;
    int steps = 0;
    while (!env->terminal()) {
      ASSERT_LT(env->episode_steps(), limit) << "an episode went on past its limit";
      env->Observe(0, obs);
      const double r = env->Step(
          obs.action(static_cast<int>(moves.Below(static_cast<std::uint32_t>(obs.num_actions())))));
      ASSERT_TRUE(std::isfinite(r)) << "step " << steps;
      total += r;
      ++steps;
      ASSERT_EQ(env->episode_steps(), steps);
      if (env->truncated()) {
        EXPECT_TRUE(env->terminal());
        EXPECT_EQ(env->episode_steps(), limit) << "truncated before the episode limit";
      }
      if (env->episode_steps() == limit) {
        EXPECT_TRUE(env->terminal()) << "not cut at the limit";
      }
    }
    EXPECT_NEAR(env->episode_return(), total, 1e-9 * std::max(1.0, std::abs(total)));
    ASSERT_TRUE(std::isfinite(env->episode_return()));
  }
}

TEST_P(DomainConformanceTest, ASavedStateLoadsBackExactlyAtEveryStep) {
  const auto env = AllViews();
  const auto copy = AllViews();
  env->Reset(1);
  try {
    (void)env->SaveState();
  } catch (const Error& e) {
    GTEST_SKIP() << domain_->name() << " does not save states: " << e.what();
  }
  Log original, loaded;
  Observation obs;
  Rng moves(9);
  long checked = 0;
  for (int e = 0; e < 3; ++e) {
    env->Reset(DeriveSeed(29, static_cast<std::uint64_t>(e)));
    while (true) {
      const std::string text = env->SaveState();
      copy->LoadState(text, DeriveSeed(31, static_cast<std::uint64_t>(checked)));
      ++checked;
      ASSERT_EQ(copy->SaveState(), text) << "episode " << e << ", step " << env->episode_steps();
      ASSERT_EQ(copy->terminal(), env->terminal()) << text;
      ASSERT_EQ(copy->truncated(), env->truncated()) << text;
      ASSERT_EQ(copy->episode_steps(), env->episode_steps()) << text;
      ASSERT_EQ(copy->episode_return(), env->episode_return()) << text;
      if (env->terminal()) break;
      original.clear();
      loaded.clear();
      Record(*env, NumViews(), obs, original);
      Record(*copy, NumViews(), obs, loaded);
      ASSERT_EQ(loaded, original) << "the loaded state observes differently: " << text;
      env->Observe(0, obs);
      env->Step(
          obs.action(static_cast<int>(moves.Below(static_cast<std::uint32_t>(obs.num_actions())))));
    }
  }
  EXPECT_GT(checked, 3);
}

TEST_P(DomainConformanceTest, TheSameSeedGivesTheSameTrajectoryWithOneViewOrAll) {
  const auto a = AllViews();
  const auto b = AllViews();
  const Log first = Play(*a, NumViews(), 41, 4);
  EXPECT_EQ(Play(*b, NumViews(), 41, 4), first);
  // the same environment again: a reset leaves nothing of the games before
  EXPECT_EQ(Play(*a, NumViews(), 41, 4), first);
  // a seed is a different game
  EXPECT_NE(Play(*b, NumViews(), 43, 4), first);
  // each view alone, and all of them in reverse order, see what that view saw with all
  for (int v = 0; v < NumViews(); ++v) {
    const std::string& view = views_[static_cast<std::size_t>(v)];
    SCOPED_TRACE("view " + view);
    std::vector<std::string> order = {view};
    for (int w = NumViews() - 1; w >= 0; --w)
      if (w != v) order.push_back(views_[static_cast<std::size_t>(w)]);
    const auto with_view_first = domain_->MakeEnvironment(order);
    const auto alone = domain_->MakeEnvironment({view});
    const Log reordered = Play(*with_view_first, 1, 41, 4);
    EXPECT_EQ(Play(*alone, 1, 41, 4), reordered);
    if (v == 0) {
      EXPECT_EQ(reordered, Play(*a, 1, 41, 4));
    }
  }
}

// No gtest macros inside the counted loop: they may allocate themselves.
TEST_P(DomainConformanceTest, NothingIsAllocatedOnceWarm) {
  {  // the counting operator new is the one linked in
    const long before = testing::AllocationCount();
    const auto probe = std::make_unique<int>(1);
    ASSERT_GT(testing::AllocationCount(), before);
  }
  const auto env = AllViews();
  Observation obs;
  Rng moves(13);
  long steps = 0, allocations = 0;
  for (int e = 0; e < 8; ++e) {
    if (e == 3) allocations = -testing::AllocationCount();  // after three warm-up games
    env->Reset(DeriveSeed(37, static_cast<std::uint64_t>(e)));
    double sink = 0;
    while (!env->terminal()) {
      for (int v = 0; v < NumViews(); ++v) env->Observe(v, obs);
      sink += env->Step(
          obs.action(static_cast<int>(moves.Below(static_cast<std::uint32_t>(obs.num_actions())))));
      sink += env->truncated() ? 1 : 0;
      if (e >= 3) ++steps;
    }
    sink += env->episode_return();
    if (!std::isfinite(sink)) break;
  }
  allocations += testing::AllocationCount();
  EXPECT_EQ(allocations, 0) << allocations << " allocations in " << steps << " warm steps";
  EXPECT_GT(steps, 0);
}

// gtest names allow letters, digits and '_' only
std::string DomainTestName(const ::testing::TestParamInfo<std::string>& param) {
  std::string name;
  for (const char c : param.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Registry, DomainConformanceTest, ::testing::ValuesIn(DomainSpecs()),
                         DomainTestName);

}  // namespace
}  // namespace ltt
