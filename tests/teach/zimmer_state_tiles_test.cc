// Zimmer's tile-coded teaching state: one bin per tiling and group, in the teacher action's
// own block, with offsets of at most a bin width.
#include "ltt/teach/zimmer_state_tiles.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace ltt {
namespace {

ZimmerTilesShape Shape() {
  ZimmerTilesShape s;
  s.state_features = 100;
  s.state_sparse = true;
  s.tilings = 8;
  s.actions = 4;
  s.episode_bins = 30;
  s.episodes = 100;
  s.advice_bins = 16;
  s.budget = 50;
  s.seed = 3;
  return s;
}

TEST(ZimmerStateTilesTest, OneBinPerTilingAndGroupInTheTeacherActionsBlock) {
  const ZimmerStateTiles tiles(Shape());
  EXPECT_EQ(tiles.block_size(), 100 + 8 * (4 + 32 + 18));
  EXPECT_EQ(tiles.num_weights(), 2 * tiles.block_size());
  const std::vector<int> active{3, 40, 77};
  FeatureRow state;
  state.sparse = true;
  state.active = active;
  std::vector<ActiveFeature> out(static_cast<std::size_t>(tiles.max_active()));
  for (int a = 0; a < 2; ++a) {
    const int n = tiles.Active(state, 2, 50, 10, a, out);
    ASSERT_EQ(n, 3 + 3 * 8);
    std::set<int> distinct;
    for (int i = 0; i < n; ++i) {
      const ActiveFeature& f = out[static_cast<std::size_t>(i)];
      EXPECT_GE(f.index, a * tiles.block_size());
      EXPECT_LT(f.index, (a + 1) * tiles.block_size());
      EXPECT_EQ(f.value, 1.0);
      distinct.insert(f.index);
    }
    EXPECT_EQ(static_cast<int>(distinct.size()), n);  // every tiling has its own bins
  }
}

TEST(ZimmerStateTilesTest, EpisodesABinApartShareNoBinInSomeTiling) {
  // episode 50 and 50 + 2 widths fall in different bins of every tiling; nearby episodes
  // share most tilings' bins (generalisation) but not all, since the offsets differ
  const ZimmerStateTiles tiles(Shape());
  FeatureRow state;
  state.sparse = true;
  std::vector<ActiveFeature> a(static_cast<std::size_t>(tiles.max_active())), b = a, c = a;
  const int n = tiles.Active(state, 0, 50, 0, 0, a);
  tiles.Active(state, 0, 57, 0, 0, b);  // 2.1 bin widths later
  tiles.Active(state, 0, 51, 0, 0, c);  // 0.3 of a width later
  int same_far = 0, same_near = 0;
  for (int i = 0; i < n; ++i) {
    same_far += a[static_cast<std::size_t>(i)].index == b[static_cast<std::size_t>(i)].index;
    same_near += a[static_cast<std::size_t>(i)].index == c[static_cast<std::size_t>(i)].index;
  }
  // the intended action's 8 and the advice's 8 bins are the same in all three
  EXPECT_EQ(same_far, 16);
  EXPECT_GT(same_near, 16);
  EXPECT_LT(same_near, n);
}

TEST(ZimmerStateTilesTest, OutOfRangeValuesFallInTheEndBins) {
  const ZimmerStateTiles tiles(Shape());
  FeatureRow state;
  state.sparse = true;
  std::vector<ActiveFeature> lo(static_cast<std::size_t>(tiles.max_active())), hi = lo;
  const int n = tiles.Active(state, 0, 0, 0, 0, lo);
  tiles.Active(state, 0, 1'000'000, 1'000'000, 0, hi);
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(lo[static_cast<std::size_t>(i)].index, 0);
    EXPECT_LT(hi[static_cast<std::size_t>(i)].index, tiles.block_size());
  }
}

TEST(ZimmerStateTilesTest, DenseStatesEnterWithTheirValues) {
  ZimmerTilesShape s = Shape();
  s.state_features = 3;
  s.state_sparse = false;
  const ZimmerStateTiles tiles(s);
  const std::vector<double> phi{0.5, -1.0, 2.0};
  FeatureRow state;
  state.dense = phi;
  std::vector<ActiveFeature> out(static_cast<std::size_t>(tiles.max_active()));
  const int n = tiles.Active(state, 1, 0, 0, 1, out);
  ASSERT_EQ(n, 3 + 24);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out[static_cast<std::size_t>(i)].index, tiles.block_size() + i);
    EXPECT_EQ(out[static_cast<std::size_t>(i)].value, phi[static_cast<std::size_t>(i)]);
  }
}

// Active reads the episode's and the advice's bins from tables for the counts a session
// reaches and bins the others directly: both ways must give the same features, at every
// count up to past the tables (here the episode range is longer than the tables, the advice
// range shorter), and negative ones.
TEST(ZimmerStateTilesTest, TabledBinsAreTheDirectBins) {
  ZimmerTilesShape s = Shape();
  s.episodes = ZimmerStateTiles::kTabled + 500;
  const ZimmerStateTiles tiles(s);
  FeatureRow state;
  state.sparse = true;
  std::vector<ActiveFeature> out(static_cast<std::size_t>(tiles.max_active()));
  for (int count = -3; count < ZimmerStateTiles::kTabled + 100; ++count) {
    const int n = tiles.Active(state, 1, count, count, 0, out);
    ASSERT_EQ(n, 3 * 8);
    for (int t = 0; t < 8; ++t) {
      const auto at = static_cast<std::size_t>(3 * t);
      ASSERT_EQ(out[at + 1].index, tiles.EpisodeFeature(count, t)) << count << " " << t;
      ASSERT_EQ(out[at + 2].index, tiles.AdviceFeature(count, t)) << count << " " << t;
    }
  }
}

// Zimmer's teacher takes the advise action's features as no-advise's one block on, without
// binning them again: that is Active's layout.
TEST(ZimmerStateTilesTest, AdvisingIsNoAdviceOneBlockOn) {
  ZimmerTilesShape s = Shape();
  s.state_features = 3;
  s.state_sparse = false;
  const ZimmerStateTiles tiles(s);
  const std::vector<double> phi{0.5, -1.0, 2.0};
  FeatureRow state;
  state.dense = phi;
  std::vector<ActiveFeature> wait(static_cast<std::size_t>(tiles.max_active())), advise = wait;
  for (int episode : {0, 7, 99, 150}) {
    const int n = tiles.Active(state, 3, episode, episode / 3, 0, wait);
    ASSERT_EQ(tiles.Active(state, 3, episode, episode / 3, 1, advise), n);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      EXPECT_EQ(advise[i].index, wait[i].index + tiles.block_size());
      EXPECT_EQ(advise[i].value, wait[i].value);
    }
  }
}

}  // namespace
}  // namespace ltt
