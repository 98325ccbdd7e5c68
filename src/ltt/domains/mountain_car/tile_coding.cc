#include "ltt/domains/mountain_car/tile_coding.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/check.h"
#include "ltt/core/rng.h"
#include "ltt/core/vector_clones.h"

namespace ltt {

TileCoder::TileCoder(Box box, int tilings, int tiles, std::uint64_t seed)
    : box_(box),
      tilings_(tilings),
      tiles_(tiles),
      cell_x_((box.x_max - box.x_min) / tiles),
      cell_y_((box.y_max - box.y_min) / tiles) {
  LTT_CHECK(tilings >= 1 && tiles >= 1 && box.x_max > box.x_min && box.y_max > box.y_min);
  Rng rng(seed);
  for (int t = 0; t < tilings; ++t) {
    offset_x_.push_back(rng.Uniform() * cell_x_);
    offset_y_.push_back(rng.Uniform() * cell_y_);
  }
}

void TileCoder::Encode(double x, double y, std::span<int> out) const {
  LTT_DCHECK(static_cast<int>(out.size()) == tilings_);
  x = std::clamp(x, box_.x_min, box_.x_max);
  y = std::clamp(y, box_.y_min, box_.y_max);
  EncodeTilings(x - box_.x_min, y - box_.y_min, out.data());
}

// the tilings are independent, so this loop runs a vector's width of them at once
LTT_VECTOR_CLONES
void TileCoder::EncodeTilings(double dx, double dy, int* __restrict out) const {
  // members read once into locals: `out` could otherwise alias them, which stops the
  // compiler from vectorising
  const int tilings = tilings_, tiles = tiles_, side = tiles_ + 1;
  const double cell_x = cell_x_, cell_y = cell_y_;
  const double* __restrict offset_x = offset_x_.data();
  const double* __restrict offset_y = offset_y_.data();
  for (int t = 0; t < tilings; ++t) {
    const auto k = static_cast<std::size_t>(t);
    // the grid is shifted left/down by its offset, so cell 0 starts before the box does
    const int ix = std::min(static_cast<int>((dx + offset_x[k]) / cell_x), tiles);
    const int iy = std::min(static_cast<int>((dy + offset_y[k]) / cell_y), tiles);
    out[k] = t * side * side + ix * side + iy;
  }
}

}  // namespace ltt
