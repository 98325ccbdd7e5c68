#include "ltt/core/bits.h"

#include <gtest/gtest.h>

#include <bit>

#include "ltt/core/rng.h"

namespace ltt {
namespace {

// The inline counts must be std::popcount's, whatever the bits.
TEST(BitsTest, PopCountsEqualTheStandardOnes) {
  static_assert(PopCount64(0) == 0 && PopCount64(~std::uint64_t{0}) == 64);
  static_assert(PopCount8(0) == 0 && PopCount8(0xff) == 8);
  for (int x = 0; x < 256; ++x)
    EXPECT_EQ(PopCount8(static_cast<std::uint8_t>(x)), std::popcount(static_cast<unsigned>(x)));
  Rng rng(26);
  for (int i = 0; i < 10000; ++i) {
    // sparse and dense words alike: and or or two draws
    const std::uint64_t a = rng.Next(), b = rng.Next();
    for (const std::uint64_t x : {a, a & b, a | b, a >> (i % 64)})
      EXPECT_EQ(PopCount64(x), std::popcount(x)) << x;
  }
}

}  // namespace
}  // namespace ltt
