// Predictive Advising and its ranker: the ranker learns which row of a group is the chosen
// one; the teacher advises in important states where it predicts the student will not take
// the acting policy's move, and only after it has learned from a finished episode.
#include "ltt/teach/predictive_advising.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ltt/registry/teacher_spec.h"

namespace ltt {
namespace {

TEST(RankingGroupsTest, StoresGroupsFlatAndClears) {
  RankingGroups groups;
  EXPECT_TRUE(groups.empty());
  const std::vector<double> a{1, 2, 3, 4, 5, 6};
  const std::vector<int> ta{2, 1, 1};
  const std::vector<double> b{7, 8, 9, 10};
  const std::vector<int> tb{1, 2};
  groups.Add(a, ta, 2);
  groups.Add(b, tb, 2);
  ASSERT_EQ(groups.size(), 2);
  EXPECT_EQ(groups.width(), 2);
  EXPECT_EQ(groups.rows(0), 3);
  EXPECT_EQ(groups.rows(1), 2);
  EXPECT_EQ(groups.row(0, 2)[0], 5);
  EXPECT_EQ(groups.row(1, 1)[1], 10);
  EXPECT_EQ(groups.target(0, 0), 2);
  EXPECT_EQ(groups.target(1, 1), 2);
  groups.Clear();
  EXPECT_TRUE(groups.empty());
  EXPECT_EQ(groups.size(), 0);
}

TEST(PairwiseRankerTest, LearnsWhichFeatureMarksTheChosenRow) {
  // the chosen row always has feature 0 = 1; feature 1 is noise the ranker must not follow
  RankingGroups groups;
  Rng rng(3);
  for (int g = 0; g < 50; ++g) {
    const int chosen = static_cast<int>(rng.Below(3));
    std::vector<double> x;
    std::vector<int> target;
    for (int i = 0; i < 3; ++i) {
      x.push_back(i == chosen ? 1.0 : 0.0);
      x.push_back(rng.Uniform());
      target.push_back(i == chosen ? 2 : 1);
    }
    groups.Add(x, target, 2);
  }
  PairwiseRanker ranker;
  ranker.Fit(groups, 1000.0);
  ASSERT_EQ(ranker.weights().size(), 2u);
  EXPECT_GT(ranker.weights()[0], 0.0);
  EXPECT_GT(ranker.weights()[0], 5 * std::abs(ranker.weights()[1]));
  const std::vector<double> chosen{1.0, 0.1}, other{0.0, 0.9};
  EXPECT_GT(ranker.Score(chosen), ranker.Score(other));
}

// Two moves with one-hot features; the acting policy prefers move 0 by `gap`.
struct TwoMoves {
  Observation acting;
  ActingValues values;
  explicit TwoMoves(double gap) {
    acting.Reset(2, 2);
    acting.set_action(0, 0);
    acting.set_action(1, 2);
    acting.mutable_features(0)[0] = 1.0;
    acting.mutable_features(0)[1] = 0.0;
    acting.mutable_features(1)[0] = 0.0;
    acting.mutable_features(1)[1] = 1.0;
    values.num_actions = 2;
    values.q = {gap, 0.0, 0.0, 0.0};
    values.best = 0;
    values.worst = 1;
    values.gap = gap;
  }
  AdviceContext Context(int intended) const {
    return AdviceContext{acting, values, intended, 100, 100, 0, 0};
  }
};

Rng rng(1);

TEST(PredictiveAdvisingTest, AdvisesWhereItPredictsAMistakeOnceTrained) {
  PredictiveAdvising teacher(/*threshold=*/50, /*c=*/1000);
  EXPECT_TRUE(teacher.needs_intention());
  const TwoMoves important(100), unimportant(50);
  teacher.BeginStudentEpisode(0);
  // first episode: nothing learned yet, so no advice; the student keeps taking move 1
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(teacher.ShouldAdvise(important.Context(1), rng));
  EXPECT_FALSE(teacher.trained());
  teacher.BeginStudentEpisode(1);  // learns from episode 1
  ASSERT_TRUE(teacher.trained());
  EXPECT_GT(teacher.ranker().Score(important.acting.features(1)),
            teacher.ranker().Score(important.acting.features(0)));
  EXPECT_TRUE(teacher.ShouldAdvise(important.Context(1), rng));
  EXPECT_EQ(teacher.right(), 1);
  // the gap must exceed the threshold strictly
  EXPECT_FALSE(teacher.ShouldAdvise(unimportant.Context(1), rng));
}

TEST(PredictiveAdvisingTest, ANearlyRightStudentIsLeftAlone) {
  PredictiveAdvising teacher(50, 1000);
  const TwoMoves important(100);
  teacher.BeginStudentEpisode(0);
  for (int i = 0; i < 20; ++i) teacher.ShouldAdvise(important.Context(0), rng);
  teacher.BeginStudentEpisode(1);
  ASSERT_TRUE(teacher.trained());
  // it predicts the acting move: no advice, even when this time the student errs
  EXPECT_FALSE(teacher.ShouldAdvise(important.Context(1), rng));
  EXPECT_EQ(teacher.wrong(), 1);
}

TEST(PredictiveAdvisingTest, MadeByItsSpec) {
  const auto teacher = MakeTeacher(ParseTeacherSpec("predictive:t=10,c=5"));
  EXPECT_EQ(teacher->name(), "predictive");
  EXPECT_TRUE(teacher->needs_intention());
}

}  // namespace
}  // namespace ltt
