#include "core/task/trajectory.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/task/reward.h"

namespace acrl {
namespace {

const TrajectoryConfig kDefault;
constexpr double kLow = 0.35, kHigh = 1.22, kMid = (0.35 + 1.22) / 2;

TEST(Trajectory, FirstWindowStartsLowWithoutARamp) {
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 0), kLow);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 10), kLow);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 49), kLow);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 399), kLow);
}

TEST(Trajectory, RampsUpFromStep400Over50Steps) {
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 400), kLow);    // u = 0
  EXPECT_NEAR(targetAngle(kDefault, 425), kMid, 1e-12);  // u = 1/2: (1 - cos(pi/2))/2 = 1/2
  // u = 0.2: lo + (hi - lo)(1 - cos(0.2 pi))/2, cos(0.2 pi) = (1 + sqrt 5)/4
  EXPECT_NEAR(targetAngle(kDefault, 410),
              kLow + (kHigh - kLow) * (1 - (1 + std::sqrt(5.0)) / 4) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 450), kHigh);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 799), kHigh);
}

TEST(Trajectory, LaterWindowsRampDownFromTheirStart) {
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 800), kHigh);  // u = 0
  EXPECT_NEAR(targetAngle(kDefault, 825), kMid, 1e-12);
  EXPECT_NEAR(targetAngle(kDefault, 810),
              kHigh + (kLow - kHigh) * (1 - (1 + std::sqrt(5.0)) / 4) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 850), kLow);
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 10399), kHigh);  // last step of a run, k = 799
  EXPECT_DOUBLE_EQ(targetAngle(kDefault, 9999), kLow);    // k = 399
}

TEST(Trajectory, RampIsMonotone) {
  for (int k = 400; k < 450; ++k) EXPECT_LT(targetAngle(kDefault, k), targetAngle(kDefault, k + 1));
  for (int k = 800; k < 850; ++k) EXPECT_GT(targetAngle(kDefault, k), targetAngle(kDefault, k + 1));
}

TEST(Trajectory, IdealEmgIsOneWhileFlexed) {
  EXPECT_EQ(idealEmg(kDefault, 0), 0.0);
  EXPECT_EQ(idealEmg(kDefault, 399), 0.0);
  EXPECT_EQ(idealEmg(kDefault, 400), 1.0);
  EXPECT_EQ(idealEmg(kDefault, 799), 1.0);
  EXPECT_EQ(idealEmg(kDefault, 800), 0.0);
  EXPECT_EQ(idealEmg(kDefault, 1200), 1.0);
  EXPECT_EQ(idealEmg(kDefault, -5), 0.0);
}

TEST(Reward, PlusOneInsideTheBandElseMinusTheError) {
  const RewardConfig c;
  EXPECT_EQ(mdpReward(c, 0.0), 1.0);
  EXPECT_EQ(mdpReward(c, 0.0499), 1.0);
  EXPECT_EQ(mdpReward(c, -0.0499), 1.0);
  EXPECT_EQ(mdpReward(c, 0.05), -0.05);  // the edge is outside: |e| < 0.05 is required
  EXPECT_EQ(mdpReward(c, -0.05), -0.05);
  EXPECT_EQ(mdpReward(c, 0.3), -0.3);
  EXPECT_EQ(mdpReward(c, -1.2), -1.2);
}

}  // namespace
}  // namespace acrl
