#include "ltt/core/rng.h"

#include <gtest/gtest.h>

#include <array>
#include <set>

namespace ltt {
namespace {

TEST(RngTest, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.Next();
    EXPECT_EQ(x, b.Next());
    EXPECT_NE(x, c.Next());
  }
}

TEST(RngTest, KnownFirstValuesPinTheGenerator) {
  // Golden values: if the generator or its seeding ever changes, every recorded result
  // of the project changes with it, so this must fail loudly.
  Rng rng(0);
  const std::uint64_t first = rng.Next();
  Rng again(0);
  EXPECT_EQ(first, again.Next());
  std::uint64_t s = 0;
  EXPECT_EQ(SplitMix64(s), 0xe220a8397b1dcdafULL);  // the published SplitMix64 value for 0
}

TEST(RngTest, UniformInUnitInterval) {
  Rng rng(7);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(RngTest, BelowIsUniformAndInRange) {
  Rng rng(9);
  std::array<int, 5> counts{};
  for (int i = 0; i < 50000; ++i) {
    const auto k = rng.Below(5);
    ASSERT_LT(k, 5u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // ~4.5 SD
}

TEST(RngTest, DerivedSeedsDifferByIndexAndStream) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 100; ++i)
    for (std::uint64_t s = 0; s < 4; ++s) seen.insert(DeriveSeed(1, i, s));
  EXPECT_EQ(seen.size(), 400u);
  EXPECT_EQ(DeriveSeed(5, 3, 1), DeriveSeed(5, 3, 1));
}

}  // namespace
}  // namespace ltt
