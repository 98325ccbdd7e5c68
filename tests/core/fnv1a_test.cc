// The one FNV-1a: the published test vectors, and the legacy basis stored hashes depend on.
#include "ltt/core/fnv1a.h"

#include <gtest/gtest.h>

namespace ltt {
namespace {

TEST(Fnv1aTest, PublishedVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1aTest, TheLegacyBasisIsTheTruncatedOne) {
  // experiment hashes and teacher-job seeds were made with it: changing it would re-key
  // every stored result
  EXPECT_EQ(Fnv1a64LegacyBasis(""), 1469598103934665603ULL);
  EXPECT_NE(Fnv1a64LegacyBasis("teacher"), Fnv1a64("teacher"));
  static_assert(Fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
}

}  // namespace
}  // namespace ltt
