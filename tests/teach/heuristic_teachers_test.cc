// Each heuristic's rule on scripted contexts on both sides of its threshold.
#include <gtest/gtest.h>

#include "ltt/core/error.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/teach/early_advising.h"
#include "ltt/teach/every_n_steps.h"
#include "ltt/teach/importance_advising.h"

// its own namespace: a unity build compiles this file with the other tests of its folder
namespace ltt::heuristic_teachers_test {
namespace {

struct Scripted {
  Observation acting;
  ActingValues values;
  Scripted(double gap) {
    acting.Reset(2, 1);
    acting.set_action(0, 1);
    acting.set_action(1, 3);
    values.num_actions = 2;
    values.q = {gap, 0.0, 0.0, 0.0};
    values.best = 0;
    values.worst = 1;
    values.gap = gap;
  }
  AdviceContext Context(std::optional<int> intended = std::nullopt, int step = 0) const {
    return AdviceContext{acting, values, intended, 10, 10, 0, step};
  }
};

Rng rng(1);

TEST(HeuristicTeachersTest, EarlyAlwaysNoneNever) {
  EarlyAdvising early;
  NoAdvice none;
  const Scripted s(0.0);
  EXPECT_TRUE(early.ShouldAdvise(s.Context(), rng));
  EXPECT_FALSE(none.ShouldAdvise(s.Context(), rng));
  EXPECT_FALSE(early.needs_intention());
}

TEST(HeuristicTeachersTest, EveryNStepsAdvisesFirstDecisionAndMultiples) {
  EveryNSteps every(4);
  const Scripted s(0.0);
  for (int step = 0; step < 12; ++step)
    EXPECT_EQ(every.ShouldAdvise(s.Context(std::nullopt, step), rng), step % 4 == 0) << step;
}

TEST(HeuristicTeachersTest, ImportanceIsStrict) {
  ThresholdOptions o;
  o.threshold = 200;
  ImportanceAdvising teacher(o);
  EXPECT_FALSE(teacher.ShouldAdvise(Scripted(200.0).Context(), rng));  // equal: no
  EXPECT_TRUE(teacher.ShouldAdvise(Scripted(200.5).Context(), rng));
  EXPECT_FALSE(teacher.ShouldAdvise(Scripted(10.0).Context(), rng));
}

TEST(HeuristicTeachersTest, MistakeCorrectingNeedsImportanceAndAMistake) {
  ThresholdOptions o;
  o.threshold = 100;
  MistakeCorrecting teacher(o);
  EXPECT_TRUE(teacher.needs_intention());
  EXPECT_TRUE(teacher.ShouldAdvise(Scripted(150).Context(1), rng));   // intends the worse move
  EXPECT_FALSE(teacher.ShouldAdvise(Scripted(150).Context(0), rng));  // already right
  EXPECT_FALSE(teacher.ShouldAdvise(Scripted(100).Context(1), rng));  // not important (strict)
}

TEST(HeuristicTeachersTest, SpacingWaitsBetweenAdvice) {
  ThresholdOptions o;
  o.threshold = 0;
  o.spacing = 3;
  ImportanceAdvising teacher(o);
  const Scripted s(1.0);
  // the counter starts at 0: three calls pass before the first advice
  std::vector<bool> got;
  for (int i = 0; i < 8; ++i) got.push_back(teacher.ShouldAdvise(s.Context(), rng));
  EXPECT_EQ(got, (std::vector<bool>{false, false, false, true, false, false, false, true}));
}

TEST(HeuristicTeachersTest, DecayingThreshold) {
  ThresholdOptions o;
  o.threshold = 10;
  o.decay_factor = 100;
  o.decay_gamma = 0.5;
  ThresholdSchedule schedule(o);
  EXPECT_DOUBLE_EQ(schedule.threshold(), 500);  // max(10, floor(0.5 * 100 * 10))
  schedule.Decide(false);
  EXPECT_DOUBLE_EQ(schedule.threshold(), 250);
  for (int i = 0; i < 10; ++i) schedule.Decide(false);
  EXPECT_DOUBLE_EQ(schedule.threshold(), 10);  // never below t
  schedule.Decide(true);
  EXPECT_DOUBLE_EQ(schedule.threshold(), 500);  // reset after advice
}

TEST(HeuristicTeachersTest, SpecsParseAndRejectBadInput) {
  EXPECT_EQ(MakeTeacher(ParseTeacherSpec("importance:t=150"))->name(), "importance");
  EXPECT_EQ(MakeTeacher(ParseTeacherSpec("every:n=2"))->name(), "every");
  auto error = [](const std::string& spec) {
    try {
      MakeTeacher(ParseTeacherSpec(spec));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("socratic"),
            "teacher 'socratic': unknown teacher 'socratic' (expected one of none, early, every, "
            "importance, mistake, predictive, ask-uncertain, joint, qteach-off, qteach-on or "
            "zimmer)");
  EXPECT_EQ(error("importanse"),
            "teacher 'importanse': unknown teacher 'importanse' (expected one of none, early, "
            "every, importance, mistake, predictive, ask-uncertain, joint, qteach-off, qteach-on "
            "or zimmer); did you mean 'importance'?");
  EXPECT_EQ(
      error("importance:x=1"),
      "teacher 'importance:x=1': unknown parameter 'x' (expected t, spacing, decay, decay_gamma); "
      "did you mean 't'?");
  EXPECT_EQ(error("importance:t=abc"),
            "teacher 'importance:t=abc': t=abc: expected a number in 0..1e+12, written as a "
            "decimal number (such as 5, -0.25 or 1e-4)");
  EXPECT_EQ(error("every:n=0"), "teacher 'every:n=0': n=0: expected a whole number in 1..1e+09");
  EXPECT_EQ(error("every:n=2.5"),
            "teacher 'every:n=2.5': n=2.5: expected a whole number in 1..1e+09");
  EXPECT_EQ(error("importance:t"), "teacher 'importance:t': 't': expected key=value");
  EXPECT_NE(error("qteach-off").find("needs policy=FILE"), std::string::npos);
}

}  // namespace
}  // namespace ltt::heuristic_teachers_test
