// Wilson's score interval against values worked by hand from its formula (z = 1.96) and
// against its textbook properties.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/stats/wilson.h"

namespace acrl {
namespace {

// 5 of 10: p = 0.5, z² = 3.8416, 1 + z²/n = 1.38416, centre 0.5,
// half = 1.96 √(0.025 + 0.009604) / 1.38416 = 0.263411
TEST(Wilson, HalfOfTenByHand) {
  const WilsonInterval w = wilsonInterval(5, 10, 1.96);
  EXPECT_NEAR(w.low, 0.236589, 1e-6);
  EXPECT_NEAR(w.high, 0.763411, 1e-6);
}

// 0 of 10: low is 0, high = 2 (z²/2n) / (1 + z²/n) = 0.38416 / 1.38416 = 0.277540
TEST(Wilson, NoneOfTenByHand) {
  const WilsonInterval w = wilsonInterval(0, 10, 1.96);
  EXPECT_DOUBLE_EQ(w.low, 0.0);
  EXPECT_NEAR(w.high, 0.277540, 1e-6);
  const WilsonInterval all = wilsonInterval(10, 10, 1.96);
  EXPECT_NEAR(all.low, 1.0 - 0.277540, 1e-6);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
}

// 8 of 20: centre (0.4 + 0.09604) / 1.19208 = 0.416113,
// half = 1.96 √(0.012 + 0.002401) / 1.19208 = 0.197309
TEST(Wilson, EightOfTwentyByHand) {
  const WilsonInterval w = wilsonInterval(8, 20, 1.96);
  EXPECT_NEAR(w.low, 0.218804, 1e-6);
  EXPECT_NEAR(w.high, 0.613422, 1e-6);
}

// the default z is the normal 0.975 quantile, a hair under 1.96: a slightly narrower interval
TEST(Wilson, DefaultIsTheNinetyFivePercentInterval) {
  const WilsonInterval exact = wilsonInterval(8, 20);
  const WilsonInterval rounded = wilsonInterval(8, 20, 1.96);
  EXPECT_GT(exact.low, rounded.low);
  EXPECT_LT(exact.high, rounded.high);
  EXPECT_NEAR(exact.low, rounded.low, 1e-5);
}

// the interval holds p̂, and a larger sample narrows it
TEST(Wilson, HoldsTheProportionAndNarrowsWithTrials) {
  const WilsonInterval small = wilsonInterval(8, 20);
  const WilsonInterval large = wilsonInterval(80, 200);
  EXPECT_LT(small.low, 0.4);
  EXPECT_GT(small.high, 0.4);
  EXPECT_LT(large.high - large.low, small.high - small.low);
}

TEST(Wilson, RefusesImpossibleCounts) {
  EXPECT_THROW(wilsonInterval(1, 0), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(-1, 10), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(1, 10, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
