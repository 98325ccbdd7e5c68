// The lazily traced Sarsa(lambda) against the textbook one, which updates every trace every
// step: the same weights, through the rescaling of the global decay.
#include "ltt/teach/sparse_sarsa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ltt/core/rng.h"

namespace ltt {
namespace {

// Sutton & Barto's Sarsa(lambda) with replacing traces, every weight and trace each step.
class DenseSarsa {
 public:
  DenseSarsa(int n, double alpha, double gamma, double lambda)
      : w_(static_cast<std::size_t>(n), 0.0),
        e_(w_.size(), 0.0),
        alpha_(alpha),
        gamma_(gamma),
        lambda_(lambda) {}
  double Value(const std::vector<ActiveFeature>& f) const {
    double q = 0;
    for (const auto& a : f) q += w_[static_cast<std::size_t>(a.index)] * a.value;
    return q;
  }
  void Start(const std::vector<ActiveFeature>& f) {
    std::fill(e_.begin(), e_.end(), 0.0);
    prev_ = f;
    for (const auto& a : f) e_[static_cast<std::size_t>(a.index)] = a.value;
  }
  void Step(double r, const std::vector<ActiveFeature>* next) {
    const double delta = r + (next ? gamma_ * Value(*next) : 0.0) - Value(prev_);
    for (std::size_t i = 0; i < w_.size(); ++i) w_[i] += alpha_ * delta * e_[i];
    for (double& e : e_) e *= gamma_ * lambda_;
    if (next) {
      prev_ = *next;
      for (const auto& a : *next) e_[static_cast<std::size_t>(a.index)] = a.value;
    }
  }
  const std::vector<double>& weights() const { return w_; }

 private:
  std::vector<double> w_, e_;
  std::vector<ActiveFeature> prev_;
  double alpha_, gamma_, lambda_;
};

std::vector<ActiveFeature> RandomFeatures(Rng& rng, int n) {
  std::vector<ActiveFeature> f;
  for (int k = 0; k < 3; ++k)
    f.push_back({static_cast<int>(rng.Below(static_cast<std::uint32_t>(n))),
                 k == 2 ? rng.Uniform() : 1.0});  // two tiles and a dense value
  return f;
}

void ExpectSameWeights(double gamma, double lambda, int episodes, int steps) {
  const int n = 40;
  SparseSarsa lazy(n, 0.05, gamma, lambda);
  DenseSarsa dense(n, 0.05, gamma, lambda);
  Rng rng(7);
  for (int e = 0; e < episodes; ++e) {
    const auto first = RandomFeatures(rng, n);
    lazy.Start(first);
    dense.Start(first);
    for (int t = 0; t < steps; ++t) {
      const double r = rng.Uniform() - 0.7;
      const auto next = RandomFeatures(rng, n);
      ASSERT_NEAR(lazy.Value(next), dense.Value(next), 1e-9 * (1 + std::fabs(dense.Value(next))));
      lazy.Step(r, next, lazy.Value(next));
      dense.Step(r, &next);
    }
    lazy.End(1.0);
    dense.Step(1.0, nullptr);
  }
  const auto w = lazy.weights();
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(w[static_cast<std::size_t>(i)], dense.weights()[static_cast<std::size_t>(i)],
                1e-9 * (1 + std::fabs(dense.weights()[static_cast<std::size_t>(i)])))
        << "weight " << i;
}

TEST(SparseSarsaTest, MatchesTheTextbookUpdateWithLongTraces) {
  // gamma lambda 0.998: the global decay is rescaled every ~3,450 steps
  ExpectSameWeights(0.999, 0.999, 3, 8000);
}

TEST(SparseSarsaTest, MatchesTheTextbookUpdateWhenTracesFadeFast) {
  // gamma lambda 0.45: rescaled every few steps
  ExpectSameWeights(0.9, 0.5, 20, 300);
}

TEST(SparseSarsaTest, ReplacingTracesDoNotAccumulate) {
  // the same feature twice in a row: its trace is 1, not 1 + gamma lambda
  SparseSarsa s(2, 1.0, 1.0, 1.0);
  const std::vector<ActiveFeature> f{{0, 1.0}};
  s.Start(f);
  s.Step(0.0, f, s.Value(f));  // delta 0
  s.End(1.0);                  // delta 1, trace of feature 0 is exactly 1
  EXPECT_DOUBLE_EQ(s.weights()[0], 1.0);
  EXPECT_DOUBLE_EQ(s.weights()[1], 0.0);
}

TEST(SparseSarsaTest, SetWeightsIsWhatIsRead) {
  SparseSarsa s(3, 0.1, 0.9, 0.9);
  const std::vector<double> w{1.5, -2.0, 0.25};
  s.SetWeights(w);
  EXPECT_EQ(std::vector<double>(s.weights().begin(), s.weights().end()), w);
  const std::vector<ActiveFeature> f{{0, 1.0}, {2, 2.0}};
  EXPECT_DOUBLE_EQ(s.Value(f), 2.0);
  EXPECT_TRUE(s.AllFinite());
}

}  // namespace
}  // namespace ltt
