// The typed trial and teacher-training specs: a trial names its domain (nothing below the
// command line picks Pac-Man), Validate gives one line per bad field, the budget has one
// default, and an experiment's [[arm]] and [[teacher]] blocks are read straight into them.
#include "ltt/run/trial_spec.h"

#include <gtest/gtest.h>

#include "ltt/registry/registry.h"
#include "ltt/run/experiment_config.h"
#include "ltt/run/teacher_training_spec.h"
#include "ltt/run/trial.h"
#include "run_test_util.h"

namespace ltt {
namespace {

using testing::ErrorOf;
using testing::LoadText;
using testing::ShippedPolicyPath;
using testing::TempDir;

const Policy& Acting() {
  static const Policy p = ReadPolicy(ShippedPolicyPath(), "custom");
  return p;
}

TrialSpec ShortTrial() {
  TrialSpec t;
  t.domain = MakeDomain("pacman");
  t.student = StudentSpec::Parse("sarsa:depth", *t.domain);
  t.protocol.episodes = 1;
  t.protocol.eval_every = 0;
  return t;
}

TEST(TrialSpecTest, ATrialWithoutADomainIsAnErrorNotPacman) {
  TrialSpec t = ShortTrial();
  EXPECT_NO_THROW(RunTrial(t, 1));
  t.domain = nullptr;
  EXPECT_EQ(ErrorOf([&] { RunTrial(t, 1); }),
            "trial: domain: none given: expected one, e.g. MakeDomain(\"pacman\")");
}

TEST(TrialSpecTest, ATeacherTrainingWithoutADomainIsAnErrorNotPacman) {
  TeacherTrainingSpec t;
  t.student = ShortTrial().student;
  t.acting = &Acting();
  EXPECT_EQ(ErrorOf([&] { TrainLearnedTeacher(t, 1); }),
            "teacher training: domain: none given: expected one, e.g. MakeDomain(\"pacman\")");
}

TEST(TrialSpecTest, ValidateGivesOneLinePerBadField) {
  TrialSpec t;
  EXPECT_EQ(t.Problems().size(), 1u) << "only the domain is missing from a default spec";
  t.budget = -1;
  t.protocol.episodes = 0;
  t.protocol.eval_every = -2;
  std::vector<double> gaps;
  t.gaps = &gaps;
  EXPECT_EQ(ErrorOf([&] { t.Validate(); }),
            "trial: domain: none given: expected one, e.g. MakeDomain(\"pacman\")\n"
            "budget -1: expected >= 0\n"
            "protocol episodes 0: expected >= 1\n"
            "protocol eval_every -2: expected >= 0 (0: no evaluation)\n"
            "recording the gaps needs an acting policy");
  EXPECT_TRUE(ShortTrial().Problems().empty());

  TeacherTrainingSpec training;
  training.domain = MakeDomain("pacman");
  training.acting = &Acting();
  EXPECT_TRUE(training.Problems().empty());
  training.sessions = 0;
  training.zimmer_span = 0;
  training.epsilon_start = 2;
  EXPECT_EQ(ErrorOf([&] { training.Validate(); }),
            "sessions 0: expected >= 1\n"
            "span 0: expected >= 1\n"
            "epsilon 2: expected a number in 0..1");
}

TEST(TrialSpecTest, IntentionIsAnEnumSpelledKnownOrUnknown) {
  EXPECT_EQ(ParseIntention("known"), Intention::kKnown);
  EXPECT_EQ(ParseIntention("unknown"), Intention::kUnknown);
  EXPECT_EQ(IntentionName(Intention::kKnown), "known");
  EXPECT_EQ(ErrorOf([] { ParseIntention("maybe"); }),
            "intention 'maybe': expected known or unknown");
  EXPECT_TRUE(ShortTrial().Setup().intention_known == false);
  TrialSpec known = ShortTrial();
  known.intention = Intention::kKnown;
  EXPECT_TRUE(known.Setup().intention_known);
}

TEST(TrialSpecTest, EverySpecHasTheOneDefaultBudget) {
  EXPECT_EQ(kDefaultBudget, 1000);  // the paper's B
  EXPECT_EQ(TrialSpec{}.budget, kDefaultBudget);
  EXPECT_EQ(TrialSpec{}.Setup().budget, kDefaultBudget);
  EXPECT_EQ(TeachingSetup{}.budget, kDefaultBudget);
  EXPECT_EQ(TeacherTrainingSpec{}.budget, kDefaultBudget);
  EXPECT_EQ(TeacherTrainingSpec{}.Setup().budget, kDefaultBudget);
  EXPECT_EQ(TeacherTrainingSetup{}.budget, kDefaultBudget);
  EXPECT_EQ(LearnedTeacherConfig{}.budget, kDefaultBudget);
  EXPECT_EQ(ArmBlock{}.trial.budget, kDefaultBudget);
  EXPECT_EQ(TeacherBlock{}.training.budget, kDefaultBudget);
}

TEST(TrialSpecTest, ArmAndTeacherBlocksAreReadStraightIntoTheSpecs) {
  TempDir dir;
  const ExperimentConfig c = LoadText(dir,
                                      "[experiment]\nname = \"x\"\ndomain = \"mountain-car\"\n"
                                      "[protocol]\nepisodes = 7\neval_every = 0\neval_games = 2\n"
                                      "[[acting]]\nname = \"p\"\nepisodes = 2\n"
                                      "[[teacher]]\nname = \"z\"\nkind = \"zimmer\"\n"
                                      "intention = \"known\"\nacting = \"p\"\nsessions = 3\n"
                                      "[[arm]]\nname = \"a\"\nteacher = \"early\"\n"
                                      "acting = \"p\"\nbudget = 12\nintention = \"known\"\n"
                                      "update_acting = true\n");
  const TrialSpec& trial = c.arms.at(0).trial;
  EXPECT_EQ(trial.student.text, "sarsa:tiles") << "the domain's default student";
  EXPECT_DOUBLE_EQ(trial.student.params.alpha, 0.01) << "parsed on the experiment's domain";
  EXPECT_EQ(trial.teacher, "early");
  EXPECT_EQ(trial.budget, 12);
  EXPECT_EQ(trial.intention, Intention::kKnown);
  EXPECT_TRUE(trial.update_acting);
  EXPECT_EQ(trial.protocol.episodes, 7);
  EXPECT_EQ(trial.protocol.eval_every, 0);
  EXPECT_EQ(trial.protocol.eval_games, 2);
  EXPECT_EQ(trial.domain, nullptr) << "each job makes its own domain";
  const TeacherTrainingSpec& training = c.teachers.at(0).training;
  EXPECT_EQ(training.kind, "zimmer");
  EXPECT_EQ(training.intention, Intention::kKnown);
  EXPECT_EQ(training.sessions, 3);
  EXPECT_EQ(training.budget, kDefaultBudget);
  EXPECT_EQ(training.student.text, "sarsa:tiles");
  EXPECT_EQ(c.teachers.at(0).selection.protocol.episodes, 7);
}

}  // namespace
}  // namespace ltt
