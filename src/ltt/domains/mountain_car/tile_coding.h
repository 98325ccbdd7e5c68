// Tile coding of a two-dimensional box (Sutton & Barto 1998, §8.3.2): `tilings` grids of
// `tiles` x `tiles` cells, each shifted by its own random offset (drawn from a seed) of up
// to one cell in each dimension, so that together they resolve finer than one grid. A point
// lies in exactly one cell of every tiling; its features are those cells' indices. A shifted
// grid needs tiles + 1 cells per dimension to cover the box.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace ltt {

class TileCoder {
 public:
  struct Box {
    double x_min, x_max, y_min, y_max;
  };
  TileCoder(Box box, int tilings, int tiles, std::uint64_t seed);

  int tilings() const { return tilings_; }
  int cells_per_tiling() const { return (tiles_ + 1) * (tiles_ + 1); }
  int size() const { return tilings_ * cells_per_tiling(); }  // features of one action

  // The index of the point's cell in every tiling, tiling t's cell among
  // [t * cells_per_tiling(), (t + 1) * cells_per_tiling()). Points outside the box count as
  // on its edge.
  void Encode(double x, double y, std::span<int> out) const;

 private:
  // Encode's loop over the tilings, from the point's distance to the box's lower corner
  void EncodeTilings(double dx, double dy, int* __restrict out) const;

  Box box_;
  int tilings_, tiles_;
  double cell_x_, cell_y_;
  std::vector<double> offset_x_, offset_y_;  // per tiling, in [0, one cell)
};

}  // namespace ltt
