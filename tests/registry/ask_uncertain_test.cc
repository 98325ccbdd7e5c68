// Student-initiated and jointly-initiated advising on scripted contexts, both sides of
// each rule.
#include "ltt/teach/ask_uncertain.h"

#include <gtest/gtest.h>

#include <array>

namespace ltt {
namespace {

struct Scene {
  Observation acting;
  ActingValues values;
  std::array<double, 3> student{};

  AdviceContext Context() const {
    return AdviceContext{acting, values, std::nullopt, 10, 10, 0, 0, student};
  }
};

Scene MakeScene(std::array<double, 3> student_q, double teacher_gap) {
  Scene s;
  s.acting.Reset(3, 1);
  s.values.gap = teacher_gap;
  s.student = student_q;
  return s;
}

TEST(AskUncertainTest, AsksOnlyWhenItsOwnGapIsBelowTheThreshold) {
  AskUncertain teacher(5.0);
  Rng rng(1);
  EXPECT_TRUE(teacher.ShouldAdvise(MakeScene({1, 2, 3}, 0).Context(), rng));     // gap 2
  EXPECT_FALSE(teacher.ShouldAdvise(MakeScene({1, 2, 6}, 1e6).Context(), rng));  // gap 5
  EXPECT_FALSE(teacher.ShouldAdvise(MakeScene({-9, 0, 0}, 1e6).Context(), rng));
}

TEST(AskUncertainTest, JointAdviceNeedsTheStudentsDoubtAndTheTeachersJudgement) {
  JointlyInitiated teacher(5.0, 100.0);
  Rng rng(1);
  EXPECT_TRUE(teacher.ShouldAdvise(MakeScene({1, 2, 3}, 150).Context(), rng));
  EXPECT_FALSE(teacher.ShouldAdvise(MakeScene({1, 2, 3}, 100).Context(), rng));  // strict
  EXPECT_FALSE(teacher.ShouldAdvise(MakeScene({0, 0, 50}, 150).Context(), rng));
}

TEST(AskUncertainTest, TheGapOfFewerThanTwoValuesIsZero) {
  EXPECT_DOUBLE_EQ(ValueGap({}), 0.0);
  const std::array<double, 1> one{7};
  EXPECT_DOUBLE_EQ(ValueGap(one), 0.0);
  const std::array<double, 4> four{3, -1, 8, 2};
  EXPECT_DOUBLE_EQ(ValueGap(four), 9.0);
}

}  // namespace
}  // namespace ltt
