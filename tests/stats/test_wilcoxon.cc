// wilcoxonSignedRank: rank sums, exact and normal-approximation p-values, effect sizes.
#include "core/stats/wilcoxon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

TEST(Wilcoxon, FiveAllPositiveGivesExactTwoOver32) {
  // d = 1..5, all positive: W+ = 15, W- = 0, T = 0. Of the 2^5 = 32 equally likely sign
  // patterns only "all plus" reaches T = 0 from below: P(W+ <= 0) = 1/32, two-sided 2/32.
  const WilcoxonResult r = wilcoxonSignedRank({11, 22, 33, 44, 55}, {10, 20, 30, 40, 50});
  EXPECT_EQ(r.nNonZero, 5);
  EXPECT_EQ(r.wPlus, 15.0);
  EXPECT_EQ(r.wMinus, 0.0);
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_EQ(r.method, PValueMethod::kExact);
  EXPECT_DOUBLE_EQ(r.p, 0.0625);
  EXPECT_DOUBLE_EQ(r.rankBiserial, 1.0);
  // mean 5*6/4 = 7.5, variance 5*6*11/24 = 13.75, continuity-corrected offset 7.5 - 0.5 = 7
  EXPECT_NEAR(r.z, 7.0 / std::sqrt(13.75), 1e-12);
  EXPECT_NEAR(r.r, 7.0 / std::sqrt(13.75) / std::sqrt(5.0), 1e-12);
}

TEST(Wilcoxon, DepressionScoresMatchHollanderWolfe) {
  // Hollander & Wolfe (1973), p. 29, the example of R's wilcox.test: Hamilton depression scores
  // of 9 patients at the first (x) and second (y) visit. d = x - y:
  //   0.952, -0.147, 1.022, 0.430, 0.620, 0.590, 0.490, -0.080, 0.010
  // ranks of |d|: 0.010 -> 1 (+), 0.080 -> 2 (-), 0.147 -> 3 (-), then 4..9 all (+)
  //   W- = 5, W+ = 40 (R: V = 40, one-sided p = 0.01953)
  // subsets of {1..9} with sum <= 5: {}, 1, 2, 3, 12, 4, 13, 5, 14, 23 -> 10 of 512
  //   two-sided p = 20 / 512
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const WilcoxonResult r = wilcoxonSignedRank(x, y);
  EXPECT_EQ(r.wPlus, 40.0);
  EXPECT_EQ(r.wMinus, 5.0);
  EXPECT_EQ(r.statistic, 5.0);
  EXPECT_EQ(r.method, PValueMethod::kExact);
  EXPECT_DOUBLE_EQ(r.p, 20.0 / 512.0);
  EXPECT_DOUBLE_EQ(r.rankBiserial, 35.0 / 45.0);
}

TEST(Wilcoxon, ZeroDifferencesAreDropped) {
  // two zero pairs, then d = 1..5 as in the five-positive case
  const WilcoxonResult r =
      wilcoxonSignedRank({3, 4, 11, 22, 33, 44, 55}, {3, 4, 10, 20, 30, 40, 50});
  EXPECT_EQ(r.n, 7);
  EXPECT_EQ(r.nNonZero, 5);
  EXPECT_EQ(r.wPlus, 15.0);
  EXPECT_DOUBLE_EQ(r.p, 0.0625);
}

TEST(Wilcoxon, TiesUseNormalApproximationWithHandZ) {
  // the ten-pair example of Wikipedia's "Wilcoxon signed-rank test" article:
  //   d = 15, -7, 5, 20, 0, -9, 17, -12, 5, -10; the zero is dropped, N = 9
  //   |d| sorted: 5 5 7 9 10 12 15 17 20 -> ranks 1.5 1.5 3 4 5 6 7 8 9
  //   W+ = 1.5 + 1.5 + 7 + 8 + 9 = 27, W- = 3 + 4 + 5 + 6 = 18, T = 18
  //   mean = 9 * 10 / 4 = 22.5; variance = 9 * 10 * 19 / 24 - (2^3 - 2) / 48 = 71.125
  //   z = (27 - 22.5 - 0.5) / sqrt(71.125) = 0.474295; p = erfc(z / sqrt 2) = 0.6353
  const std::vector<double> x = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> y = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const WilcoxonResult r = wilcoxonSignedRank(x, y);
  EXPECT_EQ(r.nNonZero, 9);
  EXPECT_EQ(r.wPlus, 27.0);
  EXPECT_EQ(r.wMinus, 18.0);
  EXPECT_EQ(r.statistic, 18.0);
  EXPECT_EQ(r.method, PValueMethod::kNormalApproximation);
  const double z = 4.0 / std::sqrt(71.125);
  EXPECT_NEAR(r.z, z, 1e-12);
  EXPECT_NEAR(r.p, std::erfc(z / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(r.p, 0.6353, 5e-5);
  EXPECT_NEAR(r.r, z / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.rankBiserial, 9.0 / 45.0);
}

TEST(Wilcoxon, ExactUpToTwentyFivePairsThenNormal) {
  // d = 1..N all positive: exact two-sided p = 2 / 2^N while N <= 25
  std::vector<double> x;
  std::vector<double> y;
  for (int i = 1; i <= 25; ++i) {
    x.push_back(i);
    y.push_back(0);
  }
  const WilcoxonResult exact = wilcoxonSignedRank(x, y);
  EXPECT_EQ(exact.method, PValueMethod::kExact);
  EXPECT_DOUBLE_EQ(exact.p, std::ldexp(1.0, -24));
  x.push_back(26);
  y.push_back(0);
  // N = 26: mean 26 * 27 / 4 = 175.5, variance 26 * 27 * 53 / 24 = 1550.25, W+ = 351
  const WilcoxonResult normal = wilcoxonSignedRank(x, y);
  EXPECT_EQ(normal.method, PValueMethod::kNormalApproximation);
  const double z = (351.0 - 175.5 - 0.5) / std::sqrt(1550.25);
  EXPECT_NEAR(normal.z, z, 1e-12);
  EXPECT_NEAR(normal.p, std::erfc(z / std::sqrt(2.0)), 1e-20);
}

TEST(Wilcoxon, NegativeShiftGivesNegativeEffect) {
  const WilcoxonResult r = wilcoxonSignedRank({10, 20, 30, 40, 50}, {11, 22, 33, 44, 55});
  EXPECT_EQ(r.wMinus, 15.0);
  EXPECT_DOUBLE_EQ(r.p, 0.0625);
  EXPECT_LT(r.z, 0.0);
  EXPECT_DOUBLE_EQ(r.rankBiserial, -1.0);
}

TEST(Wilcoxon, AllZeroDifferencesGivePOne) {
  const WilcoxonResult r = wilcoxonSignedRank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(r.nNonZero, 0);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.rankBiserial, 0.0);
}

TEST(Wilcoxon, InvalidInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(wilcoxonSignedRank({1, 2, 3}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(wilcoxonSignedRank({1}, {2}), std::invalid_argument);
  EXPECT_THROW(wilcoxonSignedRank({1, nan}, {2, 3}), std::invalid_argument);
  EXPECT_THROW(wilcoxonSignedRank({1, 2}, {2, nan}), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
