// holmAdjust: step-down adjusted p-values in the input order.
#include "core/stats/holm.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

void expectNear(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-15) << i;
}

TEST(Holm, ThreeComparisonsMatchHandValues) {
  // sorted 0.01, 0.03, 0.04 scaled by 3, 2, 1: 0.03, 0.06, 0.04 -> running max 0.03, 0.06, 0.06
  expectNear(holmAdjust({0.01, 0.04, 0.03}), {0.03, 0.06, 0.06});
}

TEST(Holm, CapsAtOneAndStaysMonotone) {
  // sorted 0.01, 0.02, 0.7, 0.8 scaled by 4..1: 0.04, 0.06, 1.4 -> 1, 0.8 -> max 1
  expectNear(holmAdjust({0.7, 0.8, 0.01, 0.02}), {1.0, 1.0, 0.04, 0.06});
}

TEST(Holm, EqualPValuesGetEqualAdjustments) {
  // sorted 0.02, 0.02, 0.5: 0.06, 0.04 -> 0.06, 0.5
  expectNear(holmAdjust({0.02, 0.5, 0.02}), {0.06, 0.5, 0.06});
}

TEST(Holm, SingleAndEmptyAreUnchanged) {
  expectNear(holmAdjust({0.2}), {0.2});
  EXPECT_TRUE(holmAdjust({}).empty());
}

TEST(Holm, InvalidPValuesThrow) {
  EXPECT_THROW(holmAdjust({0.1, 1.5}), std::invalid_argument);
  EXPECT_THROW(holmAdjust({-0.1}), std::invalid_argument);
  EXPECT_THROW(holmAdjust({std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
