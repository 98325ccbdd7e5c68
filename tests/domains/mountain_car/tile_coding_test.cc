#include "ltt/domains/mountain_car/tile_coding.h"

#include <gtest/gtest.h>

#include <array>

namespace ltt {
namespace {

const TileCoder::Box kUnit{0.0, 1.0, 0.0, 1.0};

int Shared(const std::array<int, 8>& a, const std::array<int, 8>& b) {
  int n = 0;
  for (std::size_t t = 0; t < a.size(); ++t) n += a[t] == b[t] ? 1 : 0;
  return n;
}

std::array<int, 8> Cells(const TileCoder& c, double x, double y) {
  std::array<int, 8> out{};
  c.Encode(x, y, out);
  return out;
}

TEST(TileCodingTest, OneCellPerTilingInsideItsOwnRange) {
  const TileCoder c(kUnit, 8, 16, 3);
  EXPECT_EQ(c.cells_per_tiling(), 17 * 17);
  EXPECT_EQ(c.size(), 8 * 17 * 17);
  for (double x : {0.0, 0.3, 0.99999, 1.0})
    for (double y : {0.0, 0.5, 1.0}) {
      const auto cells = Cells(c, x, y);
      for (int t = 0; t < 8; ++t) {
        EXPECT_GE(cells[static_cast<std::size_t>(t)], t * c.cells_per_tiling());
        EXPECT_LT(cells[static_cast<std::size_t>(t)], (t + 1) * c.cells_per_tiling());
      }
    }
}

TEST(TileCodingTest, NearPointsShareTilesAndFarPointsNone) {
  const TileCoder c(kUnit, 8, 16, 3);
  const auto here = Cells(c, 0.5, 0.5);
  EXPECT_EQ(Shared(here, Cells(c, 0.5, 0.5)), 8);
  const int near = Shared(here, Cells(c, 0.5 + 0.01, 0.5));  // a sixth of a cell away
  EXPECT_GE(near, 4);
  EXPECT_LT(Shared(here, Cells(c, 0.5 + 1.0 / 16, 0.5)), near);  // one cell away
  EXPECT_EQ(Shared(here, Cells(c, 0.9, 0.1)), 0);
}

TEST(TileCodingTest, OffsetsComeFromTheSeed) {
  const TileCoder a(kUnit, 8, 16, 3), b(kUnit, 8, 16, 3), other(kUnit, 8, 16, 4);
  int differing = 0;
  for (double x = 0.0; x <= 1.0; x += 0.037) {
    EXPECT_EQ(Cells(a, x, 0.4), Cells(b, x, 0.4));
    differing += Cells(a, x, 0.4) != Cells(other, x, 0.4) ? 1 : 0;
  }
  EXPECT_GT(differing, 0);
}

TEST(TileCodingTest, PointsOutsideTheBoxCountAsOnItsEdge) {
  const TileCoder c(kUnit, 8, 16, 3);
  EXPECT_EQ(Cells(c, -5.0, 2.0), Cells(c, 0.0, 1.0));
}

}  // namespace
}  // namespace ltt
