#include "core/learning/tile_coder.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

namespace acrl {
namespace {

// 25·(6² + 9² + 13² + 21²) + 1 = 25·727 + 1
constexpr int kDefaultFeatures = 18176;
constexpr int kDefaultActive = 101;  // 4 resolutions × 25 tilings + bias

int shared(const std::vector<int>& a, const std::vector<int>& b) {
  std::set<int> sa(a.begin(), a.end());
  int n = 0;
  for (int i : b) n += static_cast<int>(sa.count(i));
  return n;
}

TEST(TileCoder, DefaultSizesMatchTheDesign) {
  TileCoder tiles;
  EXPECT_EQ(tiles.numFeatures(), kDefaultFeatures);
  EXPECT_EQ(tiles.numActive(), kDefaultActive);
}

TEST(TileCoder, ActiveIndicesAreDistinctAndInRange) {
  TileCoder tiles;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<int> x = tiles.activeFeatures(u(gen), u(gen));
    ASSERT_EQ(static_cast<int>(x.size()), kDefaultActive);
    EXPECT_EQ(std::set<int>(x.begin(), x.end()).size(), x.size());
    for (int i : x) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, kDefaultFeatures);
    }
    EXPECT_EQ(x.back(), kDefaultFeatures - 1);  // the bias
  }
}

TEST(TileCoder, EachTilingIndexesItsOwnBlock) {
  // resolution block j, tiling t owns [offset_j + t·side², offset_j + (t + 1)·side²)
  TileCoder tiles;
  const std::vector<int> x = tiles.activeFeatures(0.63, 0.21);
  int offset = 0, k = 0;
  for (int r : {5, 8, 12, 20}) {
    const int side2 = (r + 1) * (r + 1);
    for (int t = 0; t < 25; ++t, ++k) {
      EXPECT_GE(x[k], offset + t * side2);
      EXPECT_LT(x[k], offset + (t + 1) * side2);
    }
    offset += 25 * side2;
  }
}

TEST(TileCoder, MatchesTheTilingFormulaAwayFromTileEdges) {
  // index of tiling t at resolution r: floor(x·r + t/25) along each dimension
  TileCoder tiles;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double s0 = u(gen), s1 = u(gen);
    const std::vector<int> x = tiles.activeFeatures(s0, s1);
    int offset = 0, k = 0;
    for (int r : {5, 8, 12, 20}) {
      const int side = r + 1;
      for (int t = 0; t < 25; ++t, ++k) {
        const double f0 = s0 * r + t / 25.0, f1 = s1 * r + t / 25.0;
        if (std::abs(f0 - std::round(f0)) < 1e-9 || std::abs(f1 - std::round(f1)) < 1e-9) continue;
        const int expected = offset + t * side * side + static_cast<int>(std::floor(f0)) * side +
                             static_cast<int>(std::floor(f1));
        EXPECT_EQ(x[k], expected) << "r=" << r << " t=" << t;
      }
      offset += 25 * side * side;
    }
  }
}

TEST(TileCoder, HandComputedIndex) {
  // s = (0.3, 0.7), r = 5, tiling 10: 0.3·5 + 0.4 = 1.9 -> 1; 0.7·5 + 0.4 = 3.9 -> 3
  // index = 10·36 + 1·6 + 3 = 369
  TileCoder tiles;
  EXPECT_EQ(tiles.activeFeatures(0.3, 0.7)[10], 369);
  // the corner (1, 1) is tile (5, 5) of every r = 5 tiling: 5·6 + 5 = 35 in tiling 0
  EXPECT_EQ(tiles.activeFeatures(1.0, 1.0)[0], 35);
  EXPECT_EQ(tiles.activeFeatures(0.0, 0.0)[0], 0);
}

TEST(TileCoder, NeighbouringStatesShareMostFeatures) {
  // A shift of 0.001 is under 1/25 of a tile at every resolution (1/500 at r = 20), so at most
  // one tiling per resolution changes tile: at least 101 - 4 features stay shared. 0.8 sits on a
  // tile edge at every resolution, the worst case.
  TileCoder tiles;
  EXPECT_GE(shared(tiles.activeFeatures(0.5, 0.5), tiles.activeFeatures(0.501, 0.5)), 97);
  EXPECT_EQ(shared(tiles.activeFeatures(0.2, 0.8), tiles.activeFeatures(0.2, 0.799)), 97);
  EXPECT_GE(shared(tiles.activeFeatures(0.37, 0.61), tiles.activeFeatures(0.3705, 0.6095)), 93);
}

TEST(TileCoder, DistantStatesShareOnlyTheBias) {
  TileCoder tiles;
  EXPECT_EQ(shared(tiles.activeFeatures(0.0, 0.0), tiles.activeFeatures(1.0, 1.0)), 1);
  EXPECT_EQ(shared(tiles.activeFeatures(0.0, 1.0), tiles.activeFeatures(1.0, 0.0)), 1);
}

TEST(TileCoder, OutOfRangeAndNanInputsAreClamped) {
  TileCoder tiles;
  EXPECT_EQ(tiles.activeFeatures(-3.0, 2.0), tiles.activeFeatures(0.0, 1.0));
  EXPECT_EQ(tiles.activeFeatures(std::nan(""), 0.5), tiles.activeFeatures(0.0, 0.5));
}

TEST(TileCoder, RejectsBadConfig) {
  EXPECT_THROW(TileCoder(TileCoderConfig{0, {5}, true}), std::invalid_argument);
  EXPECT_THROW(TileCoder(TileCoderConfig{25, {}, true}), std::invalid_argument);
  EXPECT_THROW(TileCoder(TileCoderConfig{25, {5, 0}, true}), std::invalid_argument);
}

TEST(TileCoder, SizesFollowTheConfig) {
  TileCoder tiles(TileCoderConfig{4, {2, 3}, false});
  EXPECT_EQ(tiles.numFeatures(), 4 * 9 + 4 * 16);
  EXPECT_EQ(tiles.numActive(), 8);
}

}  // namespace
}  // namespace acrl
