#include "core/task/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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

// Printed with %.17g by the trajectory of the release before `multi` and `fluid` existed
// (git show d08eeb0:core/task/trajectory.cc, built alone with g++ -O2): the default task must
// give these values bit for bit, so that every default run gives the same numbers.
TEST(Trajectory, SetPointsGiveTheValuesOfTheReleaseBeforeTheVariants) {
  EXPECT_EQ(targetAngle(kDefault, 413), 0.48722200892102041);
  EXPECT_EQ(targetAngle(kDefault, 437), 1.0827779910789794);
  EXPECT_EQ(targetAngle(kDefault, 449), 1.219141626866298);
  EXPECT_EQ(targetAngle(kDefault, 811), 1.1201732606074684);
  EXPECT_EQ(targetAngle(kDefault, 833), 0.57543715176575372);
  EXPECT_EQ(targetAngle(kDefault, 849), 0.35085837313370183);
  EXPECT_EQ(targetAngle(kDefault, 5226), 0.81231387599525129);
  EXPECT_EQ(targetAngle(kDefault, 10011), 0.44982673939253165);
  EXPECT_EQ(idealEmg(kDefault, 449), 1.0);
  EXPECT_EQ(idealEmg(kDefault, 849), 0.0);
}

TEST(Trajectory, SetPointsMoveInTheirRampsOnly) {
  EXPECT_FALSE(targetMoving(kDefault, -1));
  EXPECT_FALSE(targetMoving(kDefault, 0));  // the first window starts still
  EXPECT_FALSE(targetMoving(kDefault, 49));
  EXPECT_FALSE(targetMoving(kDefault, 399));
  EXPECT_TRUE(targetMoving(kDefault, 400));
  EXPECT_TRUE(targetMoving(kDefault, 449));
  EXPECT_FALSE(targetMoving(kDefault, 450));
  EXPECT_TRUE(targetMoving(kDefault, 800));
  EXPECT_TRUE(targetMoving(kDefault, 849));
  EXPECT_FALSE(targetMoving(kDefault, 850));
  EXPECT_TRUE(targetMoving(kDefault, 10000));  // k = 400 of the last window
  int moving = 0;
  for (int t = 0; t < 1600; ++t) {
    moving += targetMoving(kDefault, t);
    // moving exactly where the next step's target differs
    EXPECT_EQ(targetMoving(kDefault, t), targetAngle(kDefault, t + 1) != targetAngle(kDefault, t))
        << t;
  }
  EXPECT_EQ(moving, 3 * 50);  // up at 400, down at 800, up at 1200
}

TEST(Trajectory, SetPointsChangeAtEachHalfWindowButTheFirst) {
  EXPECT_FALSE(setPointChange(kDefault, 0));
  EXPECT_TRUE(setPointChange(kDefault, 400));
  EXPECT_FALSE(setPointChange(kDefault, 401));
  EXPECT_TRUE(setPointChange(kDefault, 800));
  EXPECT_TRUE(setPointChange(kDefault, 1200));
  // the ideal EMG changes exactly there
  for (int t = 1; t < 2400; ++t)
    EXPECT_EQ(setPointChange(kDefault, t), idealEmg(kDefault, t) != idealEmg(kDefault, t - 1)) << t;
  EXPECT_EQ(trajectoryPeriod(kDefault), 800);
}

TrajectoryConfig multi(std::vector<double> points = {0.35, 0.8, 1.22}) {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kMulti;
  c.setPoints = std::move(points);
  return c;
}

TEST(TrajectoryMulti, VisitsTheSetPointsInTurnOnePerHalfWindow) {
  const TrajectoryConfig c = multi();
  EXPECT_EQ(targetAngle(c, 0), 0.35);  // the first half window, no ramp
  EXPECT_EQ(targetAngle(c, 399), 0.35);
  EXPECT_EQ(targetAngle(c, 400), 0.35);                       // ramp to 0.8, u = 0
  EXPECT_NEAR(targetAngle(c, 425), (0.35 + 0.8) / 2, 1e-12);  // u = 1/2
  EXPECT_EQ(targetAngle(c, 450), 0.8);
  EXPECT_EQ(targetAngle(c, 799), 0.8);
  EXPECT_EQ(targetAngle(c, 800), 0.8);  // ramp to 1.22
  EXPECT_NEAR(targetAngle(c, 825), (0.8 + 1.22) / 2, 1e-12);
  EXPECT_EQ(targetAngle(c, 850), 1.22);
  EXPECT_EQ(targetAngle(c, 1200), 1.22);  // back to the first: ramp 1.22 -> 0.35
  EXPECT_NEAR(targetAngle(c, 1225), (1.22 + 0.35) / 2, 1e-12);
  // u = 0.2 of that ramp: hi + (lo - hi)(1 - cos(0.2 pi))/2, cos(0.2 pi) = (1 + sqrt 5)/4
  EXPECT_NEAR(targetAngle(c, 1210), 1.22 + (0.35 - 1.22) * (1 - (1 + std::sqrt(5.0)) / 4) / 2,
              1e-12);
  EXPECT_EQ(targetAngle(c, 1250), 0.35);
  EXPECT_NEAR(targetAngle(c, 1625), (0.35 + 0.8) / 2, 1e-12);  // the second cycle
  EXPECT_EQ(targetAngle(c, -3), 0.35);
  EXPECT_EQ(trajectoryPeriod(c), 1200);
  // periodic after the first cycle (which starts still, without the ramp from the last point)
  for (int t = 0; t < 1200; ++t) EXPECT_EQ(targetAngle(c, t + 2400), targetAngle(c, t + 1200)) << t;
}

TEST(TrajectoryMulti, IdealEmgIsTheSetPointsPlaceInTheirRangeFromTheRampsStart) {
  const TrajectoryConfig c = multi();
  const double middle = (0.8 - 0.35) / (1.22 - 0.35);  // 0.5172...
  EXPECT_EQ(idealEmg(c, 0), 0.0);
  EXPECT_EQ(idealEmg(c, 399), 0.0);
  EXPECT_DOUBLE_EQ(idealEmg(c, 400), middle);  // switches where the ramp starts
  EXPECT_DOUBLE_EQ(idealEmg(c, 799), middle);
  EXPECT_EQ(idealEmg(c, 800), 1.0);
  EXPECT_EQ(idealEmg(c, 1199), 1.0);
  EXPECT_EQ(idealEmg(c, 1200), 0.0);
  EXPECT_DOUBLE_EQ(idealEmg(c, 1600), middle);
  EXPECT_EQ(idealEmg(c, -5), 0.0);  // before the run: step 0's
  // a first set point at the top: the participant starts flexed
  EXPECT_EQ(idealEmg(multi({1.22, 0.35}), -5), 1.0);
  EXPECT_EQ(idealEmg(multi({1.22, 0.35}), 400), 0.0);
  // all set points equal: a still target, nothing to signal
  EXPECT_EQ(idealEmg(multi({0.8, 0.8}), 600), 0.0);
  EXPECT_EQ(targetAngle(multi({0.8, 0.8}), 425), 0.8);
}

TEST(TrajectoryMulti, TwoSetPointsAreThePapersTaskValueForValue) {
  const TrajectoryConfig c = multi({kDefault.lowRad, kDefault.highRad});
  for (int t = 0; t < 2400; ++t) {
    ASSERT_EQ(targetAngle(c, t), targetAngle(kDefault, t)) << t;
    ASSERT_EQ(idealEmg(c, t), idealEmg(kDefault, t)) << t;
    ASSERT_EQ(targetMoving(c, t), targetMoving(kDefault, t)) << t;
    ASSERT_EQ(setPointChange(c, t), setPointChange(kDefault, t)) << t;
  }
}

TEST(TrajectoryMulti, MovesOnlyInTheRampsAfterEachChange) {
  const TrajectoryConfig c = multi();
  EXPECT_FALSE(targetMoving(c, 0));
  EXPECT_FALSE(targetMoving(c, 399));
  EXPECT_TRUE(targetMoving(c, 400));
  EXPECT_TRUE(targetMoving(c, 449));
  EXPECT_FALSE(targetMoving(c, 450));
  EXPECT_TRUE(targetMoving(c, 1200));
  EXPECT_TRUE(targetMoving(c, 1249));
  EXPECT_FALSE(targetMoving(c, 1250));
  EXPECT_TRUE(setPointChange(c, 400));
  EXPECT_TRUE(setPointChange(c, 1200));
  EXPECT_FALSE(setPointChange(c, 0));
  EXPECT_FALSE(setPointChange(c, 1201));
  // moving exactly where the next step's target differs (the set points all differ)
  for (int t = 0; t < 2400; ++t)
    EXPECT_EQ(targetMoving(c, t), targetAngle(c, t + 1) != targetAngle(c, t)) << t;
}

TEST(TrajectoryMulti, WithoutSetPointsIsRefused) {
  EXPECT_THROW(targetAngle(multi({}), 10), std::invalid_argument);
  EXPECT_THROW(idealEmg(multi({}), 10), std::invalid_argument);
}

TrajectoryConfig fluid() {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kFluid;
  return c;
}

TEST(TrajectoryFluid, IsARaisedCosineBetweenTheTwoAnglesWithThePeriodOfAWindow) {
  const TrajectoryConfig c = fluid();
  EXPECT_EQ(targetAngle(c, 0), kLow);
  EXPECT_NEAR(targetAngle(c, 200), kMid, 1e-12);  // a quarter period: (1 - cos(pi/2))/2
  EXPECT_NEAR(targetAngle(c, 400), kHigh, 1e-12);
  EXPECT_NEAR(targetAngle(c, 600), kMid, 1e-12);
  EXPECT_EQ(targetAngle(c, 800), kLow);
  // an eighth: (1 - cos(pi/4))/2 = (1 - sqrt(2)/2)/2
  EXPECT_NEAR(targetAngle(c, 100), kLow + (kHigh - kLow) * (1 - std::sqrt(2.0) / 2) / 2, 1e-12);
  EXPECT_NEAR(targetAngle(c, 8100), targetAngle(c, 100), 1e-12);
  EXPECT_EQ(targetAngle(c, -7), kLow);
  EXPECT_EQ(trajectoryPeriod(c), 800);
}

TEST(TrajectoryFluid, IsSmoothAndStartsAtRest) {
  const TrajectoryConfig c = fluid();
  // the speed of a raised cosine is at most (high - low)·pi/period per step, at the quarters
  const double bound = (kHigh - kLow) * 3.14159265358979 / 800;
  double largest = 0.0;
  for (int t = 0; t < 1600; ++t) {
    const double change = std::abs(targetAngle(c, t + 1) - targetAngle(c, t));
    EXPECT_LE(change, bound + 1e-12) << t;
    largest = std::max(largest, change);
  }
  EXPECT_GT(largest, 0.999 * bound);
  // zero velocity at step 0: the first step moves (high - low)(1 - cos(2 pi/800))/2 = 1.3e-5
  EXPECT_NEAR(targetAngle(c, 1) - targetAngle(c, 0), 1.3417e-5, 1e-8);
  // the velocity changes smoothly too: second differences at most (high - low)(2 pi/800)^2/2
  for (int t = 1; t < 1600; ++t)
    EXPECT_LE(std::abs(targetAngle(c, t + 1) - 2 * targetAngle(c, t) + targetAngle(c, t - 1)),
              (kHigh - kLow) * 6.17e-5 / 2 + 1e-12)
        << t;
}

TEST(TrajectoryFluid, IdealEmgFollowsTheTargetWithoutLagAndItNeverRests) {
  const TrajectoryConfig c = fluid();
  EXPECT_EQ(idealEmg(c, 0), 0.0);
  EXPECT_NEAR(idealEmg(c, 200), 0.5, 1e-12);
  EXPECT_NEAR(idealEmg(c, 400), 1.0, 1e-12);
  EXPECT_NEAR(idealEmg(c, 100), (1 - std::sqrt(2.0) / 2) / 2, 1e-12);
  EXPECT_EQ(idealEmg(c, -3), 0.0);
  for (int t = 0; t < 800; t += 7)
    EXPECT_NEAR(idealEmg(c, t), (targetAngle(c, t) - kLow) / (kHigh - kLow), 1e-12) << t;
  EXPECT_TRUE(targetMoving(c, 0));
  EXPECT_TRUE(targetMoving(c, 400));
  EXPECT_FALSE(targetMoving(c, -1));
  for (int t = 0; t < 1600; ++t) EXPECT_FALSE(setPointChange(c, t)) << t;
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
