#include "ltt/learn/linear_q.h"

#include <gtest/gtest.h>

#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/rng.h"

namespace ltt {
namespace {

TEST(LinearQTest, ValueTracesAndUpdate) {
  LinearQ q(2);
  q.SetWeights(1.0, {2.0, -1.0});
  const std::vector<double> f = {0.5, 0.25};
  EXPECT_DOUBLE_EQ(q.Value(f), 1.0 + 1.0 - 0.25);
  q.AddTraces(f);      // e = (0.5, 0.25), bias trace 1
  q.AddTraces(f);      // accumulating: (1.0, 0.5), 2
  q.DecayTraces(0.5);  // (0.5, 0.25), 1
  q.Update(2.0);       // w += 2 e
  EXPECT_DOUBLE_EQ(q.bias(), 3.0);
  EXPECT_DOUBLE_EQ(q.weights()[0], 3.0);
  EXPECT_DOUBLE_EQ(q.weights()[1], -0.5);
  q.ClearTraces();
  q.Update(100.0);
  EXPECT_DOUBLE_EQ(q.bias(), 3.0);
  EXPECT_EQ(q.AllWeights(), (std::vector<double>{3.0, 3.0, -0.5}));
  EXPECT_TRUE(q.AllFinite());
}

// A binary sparse row is the dense row with ones at its indices: the same values, traces and
// updates, also with the trace list that sparse rows switch on.
TEST(LinearQTest, SparseRowsComputeWhatDenseOnesDo) {
  LinearQ dense(6), sparse(6);
  const std::vector<double> w = {0.5, -1.0, 2.0, 0.25, 3.0, -0.75};
  dense.SetWeights(0.5, w);
  sparse.SetWeights(0.5, w);
  const std::vector<std::vector<int>> rows = {{0, 2}, {2, 5}, {1, 4}, {0, 2}};
  for (int episode = 0; episode < 2; ++episode) {
    dense.ClearTraces();
    sparse.ClearTraces();
    for (const auto& active : rows) {
      std::vector<double> f(6, 0.0);
      for (int i : active) f[static_cast<std::size_t>(i)] = 1.0;
      ASSERT_DOUBLE_EQ(sparse.Value(std::span<const int>(active)), dense.Value(f));
      dense.DecayTraces(0.9);
      sparse.DecayTraces(0.9);
      dense.AddTraces(f);
      sparse.AddTraces(std::span<const int>(active));
      dense.Update(0.1);
      sparse.Update(0.1);
    }
    EXPECT_EQ(sparse.AllWeights(), dense.AllWeights());
  }
}

// Long random episodes over few features: episodes in which every feature ends up traced
// (the trace slots all taken), weights read in the middle of an episode. The sparse learner
// must still compute exactly what the dense one does.
TEST(LinearQTest, RandomSparseRowsMatchDenseBitForBit) {
  constexpr int kFeatures = 11;
  LinearQ dense(kFeatures, ValueForm{false, -2.0}), sparse(kFeatures, ValueForm{false, -2.0});
  Rng rng(7);
  for (int episode = 0; episode < 5; ++episode) {
    dense.ClearTraces();
    sparse.ClearTraces();
    const int steps = 1 + static_cast<int>(rng.Below(40));
    for (int t = 0; t < steps; ++t) {
      // three distinct features in index order, the order in which the dense sum adds them
      std::vector<double> f(kFeatures, 0.0);
      for (int j = 0; j < 3;) {
        const auto i = static_cast<std::size_t>(rng.Below(kFeatures));
        if (f[i] == 0.0) f[i] = 1.0, ++j;
      }
      std::vector<int> active;
      for (int i = 0; i < kFeatures; ++i)
        if (f[static_cast<std::size_t>(i)] == 1.0) active.push_back(i);
      ASSERT_EQ(sparse.Value(std::span<const int>(active)), dense.Value(f));
      dense.AddTraces(f);
      sparse.AddTraces(std::span<const int>(active));
      const double u = rng.Uniform() - 0.5;
      dense.UpdateThenDecay(u, 0.9);
      sparse.UpdateThenDecay(u, 0.9);
      if (t % 7 == 3) {
        ASSERT_EQ(sparse.AllWeights(), dense.AllWeights()) << "episode " << episode;
      }
    }
    dense.Update(0.25);
    sparse.Update(0.25);
    EXPECT_EQ(sparse.AllWeights(), dense.AllWeights()) << "episode " << episode;
  }
}

TEST(LinearQTest, UpdateThenDecayIsUpdateFollowedByDecay) {
  for (const bool sparse : {false, true}) {
    LinearQ one(3), two(3);
    one.SetWeights(1.0, {0.5, -2.0, 4.0});
    two.SetWeights(1.0, {0.5, -2.0, 4.0});
    const std::vector<int> active = {0, 2};
    const std::vector<double> f = {0.3, 0.0, -1.5};
    for (LinearQ* q : {&one, &two}) {
      if (sparse)
        q->AddTraces(std::span<const int>(active));
      else
        q->AddTraces(f);
    }
    one.Update(0.7);
    one.DecayTraces(0.81);
    two.UpdateThenDecay(0.7, 0.81);
    one.Update(-0.2);  // the decayed traces agree too
    two.Update(-0.2);
    EXPECT_EQ(one.AllWeights(), two.AllWeights()) << (sparse ? "sparse" : "dense");
  }
}

TEST(ObservationTest, GrowsToAViewsSizeAndKeepsDenseAndSparseApart) {
  Observation o;
  o.Reset(4, 400);  // a one-hot 10 x 10 x 4 table: more than the old fixed 32 features
  o.mutable_features(3)[399] = 1.0;
  EXPECT_EQ(o.features(3)[399], 1.0);
  EXPECT_THROW(o.active(0), Error);
  o.ResetSparse(3, 6936, 8);
  o.mutable_active(2)[7] = 6935;
  EXPECT_EQ(o.row(2).active[7], 6935);
  EXPECT_TRUE(o.row(2).sparse);
  EXPECT_THROW(o.features(0), Error);  // a dense-only reader of a tile coding
  Observation copy;
  copy.CopyFrom(o);
  EXPECT_EQ(copy.active(2)[7], 6935);
  EXPECT_THROW(o.Reset(kMaxActions + 1, 1), Error);  // checked in every build
}

TEST(LinearQTest, AValueFormWithoutBiasStartsEveryWeightTheSame) {
  LinearQ q(4, ValueForm{.bias = false, .initial_weight = -2.5});
  const std::vector<int> active = {1, 3};
  EXPECT_DOUBLE_EQ(q.Value(std::span<const int>(active)), -5.0);
  q.AddTraces(std::span<const int>(active));
  q.Update(1.0);
  EXPECT_EQ(q.bias(), 0.0);  // the bias never learns
  EXPECT_EQ(std::vector<double>(q.weights().begin(), q.weights().end()),
            (std::vector<double>{-2.5, -1.5, -2.5, -1.5}));
}

}  // namespace
}  // namespace ltt
