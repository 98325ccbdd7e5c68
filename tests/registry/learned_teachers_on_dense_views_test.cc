// A learned teacher whose teaching state holds the acting policy's features takes any dense
// view of any domain, however many features it has: Pac-Man's 16 depth features and the
// gridworld's 20 coordinates among them. The test enumerates the registry's domains, views
// and learned teachers; each is trained for two sessions, saved to its file format and read
// back, and runs a short trial with the acting policy's features in its state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ltt/core/error.h"
#include "ltt/learn/make_learner.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/run/trial.h"
#include "ltt/teach/teacher_file.h"
#include "train_acting.h"

namespace ltt {
namespace {

TEST(LearnedTeachersOnDenseViewsTest, EveryDenseViewFitsTheTeachingState) {
  int ran = 0, widest = 0;
  for (const DomainEntry& d : DomainEntries()) {
    const std::shared_ptr<const Domain> domain = MakeDomain(d.name);
    for (const ViewInfo& view : domain->views()) {
      if (view.sparse) continue;
      const Policy acting = examples::TrainActing(*domain, view.name, 4, 2);
      for (const TeacherEntry& t : TeacherEntries()) {
        if (!t.learned) continue;
        SCOPED_TRACE(d.name + " / " + view.name + " / " + t.name);
        TeacherTrainingConfig tc;
        tc.domain = domain;
        tc.student = StudentSpec::Parse("sarsa:" + domain->default_view(), domain.get());
        tc.kind = t.name;
        tc.acting = &acting;
        tc.setup.sessions = 2;
        tc.setup.horizon = 2;
        tc.setup.zimmer_span = 2;
        tc.setup.budget = 30;
        tc.setup.intention_known = t.needs_intention;
        const TeacherFile trained = TrainLearnedTeacher(tc, 3);
        ASSERT_TRUE(trained.config.acting_state);
        ASSERT_EQ(trained.config.acting_features, view.features);
        // the file format keeps the wide state
        const TeacherFile learned = ParseTeacherFile(FormatTeacherFile(trained), "teacher.txt");
        ASSERT_EQ(learned.weights, trained.weights);

        TrialConfig c;
        c.domain = domain;
        c.student = tc.student;
        c.teacher = t.name;
        c.acting = &acting;
        c.learned = &learned;
        c.setup.budget = 30;
        c.setup.intention_known = t.needs_intention;
        c.setup.protocol.episodes = 2;
        c.setup.protocol.eval_every = 2;
        c.setup.protocol.eval_games = 1;
        const TeachingTrialResult r = RunTrial(c, 3);
        EXPECT_LE(r.advice_used, 30);
        EXPECT_TRUE(std::isfinite(r.average_score));
        widest = std::max(widest, view.features);
        ++ran;
      }
    }
  }
  EXPECT_GE(widest, 20);  // the gridworld's coordinates: beyond the old limit of 11
  EXPECT_GE(ran, 9);      // three learned teachers on at least three dense views
}

TEST(LearnedTeachersOnDenseViewsTest, AnAbsurdActingSizeIsRefusedBeforeAnythingIsSized) {
  LearnedTeacherConfig config;
  config.acting_features = 1'000'000'000;
  try {
    const std::unique_ptr<LearnedTeacher> teacher = MakeLearnedTeacher(config);
    ADD_FAILURE() << "built";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "acting features 1000000000: expected 1..4096");
  }
}

}  // namespace
}  // namespace ltt
