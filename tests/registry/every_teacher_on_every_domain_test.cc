// Every registered teacher runs on every registered domain: the test enumerates the
// registry, so a new teacher or domain is covered the moment its registry line is added.
// Each pair gets a short trained acting policy, a learned teacher trained for two sessions
// where the teacher is learned, and one short trial; the budget must be respected and the
// results finite. Predictive Advising, which learns from the acting policy's rows, runs on
// the sparse views too (Mountain Car's tiles, the gridworld's table). A teacher whose entry
// says it reads dense feature values must refuse a sparse view with an error that says so.
#include <gtest/gtest.h>

#include <cmath>

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "train_acting.h"

namespace ltt {
namespace {

Policy TrainActing(const Domain& domain, std::uint64_t seed) {
  return examples::TrainActing(domain, domain.default_view(), seed, 3);
}

TEST(EveryTeacherOnEveryDomainTest, RunsOrRefusesClearly) {
  int ran = 0, refused = 0, predictive_ran = 0;
  for (const DomainEntry& d : DomainEntries()) {
    const std::shared_ptr<const Domain> domain = MakeDomain(d.name);
    const Policy acting = TrainActing(*domain, 5);
    const bool sparse = domain->FindView(acting.features)->sparse;
    for (const TeacherEntry& t : TeacherEntries()) {
      SCOPED_TRACE(d.name + " / " + t.name);
      TrialSpec c;
      c.domain = domain;
      c.student = StudentSpec::Parse("sarsa:" + domain->default_view(), *domain);
      c.teacher = t.name;
      c.acting = &acting;
      c.budget = 40;
      c.intention = IntentionOf(t.needs_intention);
      c.protocol.episodes = 3;
      c.protocol.eval_every = 3;
      c.protocol.eval_games = 1;
      TeacherFile learned;
      if (t.learned) {
        TeacherTrainingSpec tc;
        tc.domain = domain;
        tc.student = c.student;
        tc.kind = t.name;
        tc.acting = &acting;
        tc.sessions = 2;
        tc.horizon = 2;
        tc.zimmer_span = 2;
        tc.budget = 40;
        tc.intention = IntentionOf(t.needs_intention);
        learned = TrainLearnedTeacher(tc, 9);
        EXPECT_EQ(learned.domain, domain->name());
        c.learned = &learned;
      }
      if (t.dense_acting && sparse) {
        try {
          RunTrial(c, 3);
          ADD_FAILURE() << "a dense-only teacher ran on a sparse view";
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("sparse"), std::string::npos) << e.what();
        }
        ++refused;
        continue;
      }
      const TeachingTrialResult r = RunTrial(c, 3);
      EXPECT_LE(r.advice_used, 40);
      EXPECT_GE(r.advice_used, 0);
      if (t.name == "none") {
        EXPECT_EQ(r.advice_used, 0);
      }
      if (t.name == "early") {
        EXPECT_EQ(r.advice_used, 40);
      }
      EXPECT_EQ(r.episodes.size(), 3u);
      EXPECT_TRUE(std::isfinite(r.average_score));
      if (t.name == "predictive") ++predictive_ran;
      ++ran;
    }
  }
  EXPECT_EQ(ran + refused, static_cast<int>(DomainEntries().size() * TeacherEntries().size()));
  EXPECT_GE(ran, static_cast<int>(TeacherEntries().size()));  // all of them on Pac-Man at least
  EXPECT_EQ(predictive_ran, static_cast<int>(DomainEntries().size()));
}

TEST(EveryTeacherOnEveryDomainTest, AnIntentionTeacherWithoutTheIntentionIsRefused) {
  for (const TeacherEntry& t : TeacherEntries()) {
    if (!t.needs_intention || t.learned) continue;
    SCOPED_TRACE(t.name);
    const std::shared_ptr<const Domain> domain = MakeDomain("pacman");
    const Policy acting = TrainActing(*domain, 2);
    TrialSpec c;
    c.domain = domain;
    c.student = StudentSpec::Parse("sarsa:custom", *domain);
    c.teacher = t.name;
    c.acting = &acting;
    c.protocol.episodes = 1;
    try {
      RunTrial(c, 1);
      ADD_FAILURE() << "ran without the intention";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("intended action"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ltt
