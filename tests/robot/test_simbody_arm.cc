#include "core/robot/simbody_arm.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

namespace acrl {
namespace {

constexpr double kMin = 0.0349, kMax = 1.5446;

// Holds `angle` for `steps` steps from rest there.
void settle(SimbodyArm& arm, double angle, int steps = 10) {
  arm.reset(angle, 0.35);
  for (int i = 0; i < steps; ++i) arm.step(angle, 0.35);
}

TEST(SimbodyArm, StartsWhereItIsReset) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.8, 1.0);
  EXPECT_DOUBLE_EQ(arm.leftAngle(), 0.8);
  EXPECT_NEAR(arm.rightAngle(), 1.0, 1e-12);
  EXPECT_EQ(arm.name(), "simbody");
}

TEST(SimbodyArm, ReachesACommandedTenthOfARadianWithinOneStep) {
  SimbodyArm arm(ArmModel::nao());
  for (double start : {0.3, 0.8, 1.3}) {
    for (double d : {0.1, -0.1}) {
      settle(arm, start);
      arm.step(start + d, 0.35);
      EXPECT_NEAR(arm.leftAngle(), start + d, 0.005) << "from " << start << " by " << d;
    }
  }
}

TEST(SimbodyArm, HoldsTheJointLimitsUnderCommandsFarOutside) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.8, 0.35);
  double lowest = 10, highest = -10;
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (double command : {5.0, -5.0, 100.0, -100.0}) {
      for (int i = 0; i < 15; ++i) {
        arm.step(command, 0.35);
        lowest = std::min(lowest, arm.leftAngle());
        highest = std::max(highest, arm.leftAngle());
      }
    }
  }
  EXPECT_GE(lowest, kMin - 0.005);
  EXPECT_LE(highest, kMax + 0.005);
  // and it got there: the limits were reached, not avoided
  EXPECT_LT(lowest, kMin + 0.01);
  EXPECT_GT(highest, kMax - 0.01);
}

TEST(SimbodyArm, SpeedStaysWithinTheServoLimit) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.1, 0.35);
  double fastest = 0.0;
  for (int i = 0; i < 4; ++i) {
    arm.step(1.5, 0.35);
    fastest = std::max(fastest, std::abs(arm.leftSpeed()));
  }
  EXPECT_LE(fastest, 7.19 * 1.02);
  // 1.4 rad at 7.19 rad/s takes 0.19 s: after 4 steps (0.12 s) it is still on its way
  EXPECT_LT(arm.leftAngle(), 1.5 - 0.4);
  EXPECT_GT(arm.leftAngle(), 0.1 + 0.12 * 7.19 * 0.7);
}

TEST(SimbodyArm, GravitySagStaysWithinTheServoBound) {
  // Held still, the servo's torque balances gravity: stiffness · sag = m g d sin(phi), so the
  // sag is at most m g d / stiffness, with m and d the forearm + hand mass and its centre's
  // distance from the elbow axis.
  const ArmSideModel& a = ArmModel::nao().left;
  const double mf = a.forearm.massKg, mh = a.hand.massKg, m = mf + mh;
  const double xc = (mf * a.forearm.comM[0] + mh * (a.lowerArmLengthM + a.hand.comM[0])) / m;
  const double yc = (mf * a.forearm.comM[1] + mh * a.hand.comM[1]) / m;
  const SimbodyArmConfig config;
  SimbodyArm arm(ArmModel::nao(), config);
  const double bound = m * config.gravity * std::hypot(xc, yc) / arm.servoStiffness();
  double largest = 0.0;
  for (double angle : {0.2, 0.6, 1.0, 1.4}) {
    settle(arm, angle, 20);
    const double sag = std::abs(arm.leftAngle() - angle);
    EXPECT_LE(sag, bound * 1.05) << angle;
    largest = std::max(largest, sag);
  }
  EXPECT_GT(largest, bound * 0.1);  // gravity is really on
}

TEST(SimbodyArm, TheServoIsTunedToTheForearmsInertia) {
  // kd = I / tick, stiffness = kd / time constant, with I = 1.73e-3 kg·m² (docs/design.md
  // section 5, The arm) and the default 10 ticks of 3 ms and 7 ms: 1.73e-3 / 0.003 / 0.007 =
  // 82 N·m/rad
  SimbodyArm arm(ArmModel::nao());
  EXPECT_NEAR(arm.servoStiffness(), 1.73e-3 / 0.003 / 0.007, 0.02 * 82.0);
}

// The fast stepper against Simbody's error-controlled Runge-Kutta-Merson at 1e-8, on the same
// servo, under commands like a learning agent's (random moves of up to 0.1 rad a step, and
// runs into both limits).
TEST(SimbodyArm, ServoTicksAgreeWithSimbodysErrorControlledIntegrator) {
  SimbodyArmConfig reference;
  reference.stepper = SimbodyStepper::kRungeKuttaMerson;
  reference.accuracy = 1e-8;
  SimbodyArm fast(ArmModel::nao()), exact(ArmModel::nao(), reference);
  fast.reset(0.35, 0.35);
  exact.reset(0.35, 0.35);
  double command = 0.35, largest = 0.0, sum = 0.0;
  std::uint64_t lcg = 12345;
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const double uniform = double(lcg >> 11) / double(1ULL << 53);
    command = k % 200 < 20 ? (k % 400 < 200 ? 2.0 : -1.0)
                           : std::clamp(command + 0.2 * uniform - 0.1, 0.0, 1.6);
    fast.step(command, 0.35 + 0.001 * k);
    exact.step(command, 0.35 + 0.001 * k);
    const double gap = std::abs(fast.leftAngle() - exact.leftAngle());
    largest = std::max(largest, gap);
    sum += gap;
  }
  EXPECT_LT(largest, 2e-3);
  EXPECT_LT(sum / steps, 1e-4);
  EXPECT_EQ(fast.lastRealizations(), 11);  // one per tick, and one to place the right arm
  EXPECT_GT(exact.lastRealizations(), 2 * fast.lastRealizations());
}

TEST(SimbodyArm, RightElbowFollowsItsTargets) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.35, 0.35);
  for (int k = 0; k < 60; ++k) {
    const double target = 0.35 + 0.87 * (1 - std::cos(M_PI * k / 59.0)) / 2;
    arm.step(0.35, target);
    EXPECT_NEAR(arm.rightAngle(), target, 1e-9);
  }
}

TEST(SimbodyArm, TheSameCommandsGiveTheSameMotion) {
  SimbodyArm a(ArmModel::nao()), b(ArmModel::nao());
  a.reset(0.35, 0.35);
  b.reset(0.35, 0.35);
  for (int k = 0; k < 100; ++k) {
    const double command = 0.35 + 0.1 * ((k * 37) % 11) - 0.3 * (k % 3);
    a.step(command, 0.35 + 0.005 * k);
    b.step(command, 0.35 + 0.005 * k);
    const double la = a.leftAngle(), lb = b.leftAngle();
    ASSERT_EQ(std::memcmp(&la, &lb, sizeof la), 0) << k;
  }
}

TEST(SimbodyArm, BodyFramesAgreeWithTheKinematics) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.35, 0.35);
  for (int k = 0; k < 10; ++k) arm.step(0.35 + 0.1 * k, 0.35 + 0.08 * k);
  const ArmFrames simLeft = arm.leftFrames(), simRight = arm.rightFrames();
  const ArmFrames kinLeft = armFrames(ArmModel::nao().left, arm.leftAngle());
  const ArmFrames kinRight = armFrames(ArmModel::nao().right, arm.rightAngle());
  EXPECT_LT((simLeft.handPoint - kinLeft.handPoint).norm(), 1e-9);
  EXPECT_LT((simRight.handPoint - kinRight.handPoint).norm(), 1e-9);
  EXPECT_LT((simLeft.forearm.matrix() - kinLeft.forearm.matrix()).norm(), 1e-9);
}

TEST(SimbodyArm, AViolentRightTargetDoesNotStopTheSimulation) {
  SimbodyArm arm(ArmModel::nao());
  arm.reset(0.35, 0.35);
  arm.step(0.35, 1.5);  // 1.15 rad in one step
  arm.step(0.35, 0.1);
  arm.step(0.35, 1.5);
  EXPECT_NEAR(arm.rightAngle(), 1.5, 1e-9);
  EXPECT_NEAR(arm.leftAngle(), 0.35, 0.005);
}

// No SimTK exception leaves the arm: a model built in code past ArmModel's checks is refused
// with a plain message (a mass of 1e300 surfaced as Simbody's own exception)
TEST(SimbodyArm, SimbodysOwnRefusalBecomesAPlainMessage) {
  ArmModel model = ArmModel::nao();
  model.left.forearm.massKg = 1e300;
  model.left.hand.massKg = 1e300;
  model.right.hand.massKg = 1e300;
  try {
    SimbodyArm arm(model);
    arm.step(0.5, 0.5);
    ADD_FAILURE() << "Simbody took a mass of 1e300";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simbody arm: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    FAIL() << "a raw exception left the arm: " << e.what();
  }
}

}  // namespace
}  // namespace acrl
