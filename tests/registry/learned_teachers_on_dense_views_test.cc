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
        TeacherTrainingSpec tc;
        tc.domain = domain;
        tc.student = StudentSpec::Parse("sarsa:" + domain->default_view(), *domain);
        tc.kind = t.name;
        tc.acting = &acting;
        tc.sessions = 2;
        tc.horizon = 2;
        tc.zimmer_span = 2;
        tc.budget = 30;
        tc.intention = IntentionOf(t.needs_intention);
        const TeacherFile trained = TrainLearnedTeacher(tc, 3);
        ASSERT_TRUE(trained.config.acting_state);
        ASSERT_EQ(trained.config.acting_features, view.features);
        // the file format keeps the wide state
        const TeacherFile learned = ParseTeacherFile(FormatTeacherFile(trained), "teacher.txt");
        ASSERT_EQ(learned.weights, trained.weights);

        TrialSpec c;
        c.domain = domain;
        c.student = tc.student;
        c.teacher = t.name;
        c.acting = &acting;
        c.learned = &learned;
        c.budget = 30;
        c.intention = IntentionOf(t.needs_intention);
        c.protocol.episodes = 2;
        c.protocol.eval_every = 2;
        c.protocol.eval_games = 1;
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
