#include "ltt/learn/linear_q.h"

#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace ltt
