// Predictive Advising and its ranker: the ranker learns which row of a group is the chosen
// one; the teacher advises in important states where it predicts the student will not take
// the acting policy's move, and only after it has learned from a finished episode.
#include "ltt/teach/predictive_advising.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/registry/teacher_spec.h"

// its own namespace: a unity build compiles this file with the other tests of its folder
namespace ltt::predictive_advising_test {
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

TEST(RankingGroupsTest, StoresSparseGroupsAsActiveIndices) {
  RankingGroups groups;
  const std::vector<int> a{0, 5, 1, 6, 2, 7};  // three rows of two active features
  const std::vector<int> ta{1, 2, 1};
  groups.AddSparse(a, ta, 2, 9);
  ASSERT_EQ(groups.size(), 1);
  EXPECT_TRUE(groups.sparse());
  EXPECT_EQ(groups.width(), 9);
  EXPECT_EQ(groups.rows(0), 3);
  EXPECT_EQ(groups.active(0, 1)[0], 1);
  EXPECT_EQ(groups.active(0, 2)[1], 7);
  EXPECT_EQ(groups.target(0, 1), 2);
  // an index outside the view, or a dense group among sparse ones, is refused
  const std::vector<int> bad{0, 9};
  const std::vector<int> one{2};
  EXPECT_THROW(groups.AddSparse(bad, one, 2, 9), Error);
  const std::vector<double> dense(9, 0.0);
  EXPECT_THROW(groups.Add(dense, one, 9), Error);
  groups.Clear();
  EXPECT_TRUE(groups.empty());
}

// Groups of three rows over 12 binary features: a row is (its move's marker among features
// 0..2, a noise feature among 3..11); the chosen row is the one whose move is `favourite`.
struct OneHotGroups {
  RankingGroups dense, sparse;
  OneHotGroups(int groups, int favourite, std::uint64_t seed) {
    Rng rng(seed);
    for (int g = 0; g < groups; ++g) {
      std::vector<double> x;
      std::vector<int> active, target;
      for (int i = 0; i < 3; ++i) {
        const int noise = 3 + static_cast<int>(rng.Below(9));
        for (int k = 0; k < 12; ++k) x.push_back(k == i || k == noise ? 1.0 : 0.0);
        active.push_back(i);
        active.push_back(noise);
        target.push_back(i == favourite ? 2 : 1);
      }
      dense.Add(x, target, 12);
      sparse.AddSparse(active, target, 2, 12);
    }
  }
};

TEST(PairwiseRankerTest, LearnsTheChosenRowFromSparseRows) {
  const OneHotGroups data(60, 1, 4);
  PairwiseRanker ranker;
  ranker.Fit(data.sparse, 1000.0);
  ASSERT_EQ(ranker.weights().size(), 12u);
  EXPECT_GT(ranker.weights()[1], ranker.weights()[0]);
  EXPECT_GT(ranker.weights()[1], ranker.weights()[2]);
  // whatever the noise feature, the favourite move's row ranks first
  for (int noise = 3; noise < 12; ++noise) {
    const std::vector<int> favourite{1, noise}, other{0, 3 + (noise + 1) % 9};
    EXPECT_GT(ranker.Score(favourite), ranker.Score(other));
  }
}

TEST(PairwiseRankerTest, SparseAndDenseEncodingsTrainTheSameWeights) {
  // shared noise features make some pair differences 0 in a feature both rows have
  const OneHotGroups data(40, 2, 7);
  PairwiseRanker dense, sparse;
  dense.Fit(data.dense, 1000.0);
  sparse.Fit(data.sparse, 1000.0);
  ASSERT_EQ(dense.weights().size(), sparse.weights().size());
  for (std::size_t k = 0; k < dense.weights().size(); ++k)
    EXPECT_EQ(dense.weights()[k], sparse.weights()[k]) << "weight " << k;  // bit for bit
  for (int g = 0; g < data.sparse.size(); ++g)
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(dense.Score(data.dense.row(g, i)), sparse.Score(data.sparse.active(g, i)));
  // a small C regularises hard: still the same numbers
  dense.Fit(data.dense, 0.5);
  sparse.Fit(data.sparse, 0.5);
  for (std::size_t k = 0; k < dense.weights().size(); ++k)
    EXPECT_EQ(dense.weights()[k], sparse.weights()[k]) << "weight " << k;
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

// The same two moves as a binary sparse view: each move has one active feature of two.
struct TwoSparseMoves {
  Observation acting;
  ActingValues values;
  explicit TwoSparseMoves(double gap) {
    acting.ResetSparse(2, 2, 1);
    acting.set_action(0, 0);
    acting.set_action(1, 2);
    acting.mutable_active(0)[0] = 0;
    acting.mutable_active(1)[0] = 1;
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

TEST(PredictiveAdvisingTest, LearnsOnASparseViewAsOnItsDenseEncoding) {
  PredictiveAdvising sparse(50, 1000), dense(50, 1000);
  const TwoSparseMoves sparse_state(100);
  const TwoMoves dense_state(100);
  sparse.BeginStudentEpisode(0);
  dense.BeginStudentEpisode(0);
  for (int i = 0; i < 20; ++i) {
    EXPECT_FALSE(sparse.ShouldAdvise(sparse_state.Context(1), rng));
    EXPECT_FALSE(dense.ShouldAdvise(dense_state.Context(1), rng));
  }
  sparse.BeginStudentEpisode(1);
  dense.BeginStudentEpisode(1);
  ASSERT_TRUE(sparse.trained());
  EXPECT_EQ(sparse.ranker().weights(), dense.ranker().weights());
  // it predicts the student's move 1, not the acting move 0: advice
  EXPECT_TRUE(sparse.ShouldAdvise(sparse_state.Context(1), rng));
  EXPECT_EQ(sparse.right(), 1);
}

TEST(PredictiveAdvisingTest, MadeByItsSpec) {
  const auto teacher = MakeTeacher(ParseTeacherSpec("predictive:t=10,c=5"));
  EXPECT_EQ(teacher->name(), "predictive");
  EXPECT_TRUE(teacher->needs_intention());
}

}  // namespace
}  // namespace ltt::predictive_advising_test
