// The afterstate value of teaching: its tiling over the budget, its update, and a learned
// teacher built on it reaching the optimum of the teaching-only task.
#include "ltt/teach/afterstate_value.h"

#include <gtest/gtest.h>

#include <vector>

#include "ltt/teach/gap_stream_task.h"
#include "ltt/teach/learned_teacher.h"
#include "ltt/teach/optimal_teaching.h"

namespace ltt {
namespace {

// 4 tiles over a budget of 8: knots at b = 2, 4, 6, 8 (and the weightless knot at 0).
TEST(AfterstateValueTest, InterpolatesBetweenKnotsAndIsZeroWithoutBudget) {
  AfterstateValue w(8, 4, 1, 0.1, 1.0, 0.0);
  // each knot's block: [own value, weight on x]
  w.SetWeights(std::vector<double>{10, 0, 20, 1, 30, 0, 40, 0});
  const std::vector<double> x = {5.0};
  EXPECT_DOUBLE_EQ(w.Value(0, x), 0.0);
  EXPECT_DOUBLE_EQ(w.Value(-3, x), 0.0);
  EXPECT_DOUBLE_EQ(w.Value(1, x), 5.0);                  // half way from 0 to knot 1 (10)
  EXPECT_DOUBLE_EQ(w.Value(2, x), 10.0);                 // knot 1
  EXPECT_DOUBLE_EQ(w.Value(3, x), 0.5 * 10 + 0.5 * 25);  // knot 2 is 20 + 1 * 5
  EXPECT_DOUBLE_EQ(w.Value(8, x), 40.0);
  EXPECT_EQ(w.num_weights(), 8);
}

// TD(0) with alpha 0.5: the previous afterstate's value moves half way to the target; the
// tile's own value with alpha, its weight on x with alpha / (1 + |x|).
TEST(AfterstateValueTest, LearnMovesThePreviousAfterstateTowardTheTarget) {
  AfterstateValue w(4, 1, 1, 0.5, 1.0, 0.0);
  const std::vector<double> x = {2.0};
  w.Begin();
  w.Learn(123.0, 4, x, false);  // no previous afterstate: nothing learned
  EXPECT_DOUBLE_EQ(w.weights()[0], 0.0);
  w.Learn(10.0, 3, x, false);  // afterstate (4, x) toward 10: delta 10
  EXPECT_DOUBLE_EQ(w.weights()[0], 0.5 * 10);
  EXPECT_DOUBLE_EQ(w.weights()[1], 0.5 / 2 * 10 * 2.0);
  w.LearnTerminal();  // afterstate (3, x), hat 3/4, toward 0
  EXPECT_LT(w.Value(3, x), 0.75 * 15.0);
}

// With lambda = 1 and gamma = 1 the trace carries a later error back to every afterstate of
// the session, unless an exploratory choice cut it.
TEST(AfterstateValueTest, AnExploratoryChoiceCutsTheTrace) {
  for (const bool explored : {false, true}) {
    AfterstateValue w(10, 2, 0, 1.0, 1.0, 1.0);
    w.Begin();
    w.Learn(0.0, 10, {}, false);    // afterstate at knot 2
    w.Learn(0.0, 5, {}, explored);  // delta 0; afterstate at knot 1
    w.Learn(8.0, 5, {}, false);     // delta 8, for knot 1 and (through the trace) knot 2
    EXPECT_DOUBLE_EQ(w.weights()[0], 8.0);
    EXPECT_DOUBLE_EQ(w.weights()[1], explored ? 0.0 : 8.0) << explored;
  }
}

std::vector<double> SmallGaps() {
  // a skewed distribution like the acting policy's: many small gaps, a few large
  std::vector<double> gaps;
  for (int i = 0; i < 100; ++i) gaps.push_back(i < 70 ? 0.5 * i : 20.0 + 3.0 * (i - 70));
  return gaps;
}

// The pinned small case of the teaching-only task: off-student Q-Teaching with the
// afterstate value reaches >= 90 % of the optimal return and spends its budget within
// +-30 % of the optimum's expected finish, for two teacher discounts; the paper's form
// (separate action values, linear in b) does not.
TEST(TeachingOnlyTaskTest, AfterstateTeacherReachesTheOptimum) {
  const std::vector<double> gaps = SmallGaps();
  GapTaskSetup setup;
  setup.budget = 50;
  setup.decisions_per_episode = 100;
  setup.horizon = 100;
  setup.sessions = 300;
  for (const double gamma : {0.99, 0.999}) {
    const OptimalTeaching best = SolveOptimalTeaching(gaps, setup.budget, gamma);
    for (const auto form : {TeachingValueForm::kAfterstate, TeachingValueForm::kSeparate}) {
      LearnedTeacherConfig c;
      c.budget = setup.budget;
      c.horizon = setup.horizon;
      c.acting_state = false;
      c.gap_scale = 30.0;
      c.budget_tiles = 8;
      c.value_form = form;
      c.params.gamma = gamma;
      c.params.alpha = form == TeachingValueForm::kAfterstate ? 0.02 : 0.002;
      const std::unique_ptr<LearnedTeacher> teacher_owner = MakeLearnedTeacher(c);
      LearnedTeacher& teacher = *teacher_owner;
      const GapTaskResult r = TrainOnGapTask(teacher, gaps, setup, 5);
      const double share = r.mean_return / best.optimal_return;
      const double finish = r.mean_finish_decisions / best.finish_decisions;
      if (form == TeachingValueForm::kAfterstate) {
        EXPECT_GE(share, 0.9) << "gamma " << gamma;
        EXPECT_NEAR(finish, 1.0, 0.3) << "gamma " << gamma;
      } else {
        EXPECT_FALSE(share >= 0.9 && std::abs(finish - 1.0) <= 0.3) << "gamma " << gamma;
      }
    }
  }
}

}  // namespace
}  // namespace ltt
