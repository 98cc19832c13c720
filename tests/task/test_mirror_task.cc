#include "core/task/mirror_task.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/robot/kinematic_arm.h"

namespace acrl {
namespace {

struct Fixture {
  MirrorTaskConfig config;
  KinematicArm arm;
  MirrorTask task{config, arm};
  Fixture() { task.reset(); }
};

TEST(MirrorTask, StartsAtTheInitialAngleAndFirstTarget) {
  Fixture f;
  EXPECT_DOUBLE_EQ(f.task.learnerAngle(), 0.35);
  EXPECT_DOUBLE_EQ(f.task.targetAngle(), 0.35);
}

TEST(MirrorTask, AppliesTheDisplacementToTheCommand) {
  Fixture f;
  const TaskOutcome out = f.task.step(0, 0.04);
  EXPECT_NEAR(out.learnerRad, 0.39, 1e-15);
  EXPECT_NEAR(out.errorRad, 0.04, 1e-15);
  EXPECT_EQ(out.rewardMdp, 1.0);
}

TEST(MirrorTask, ClipsTheDisplacementToPointOneRad) {
  Fixture f;
  EXPECT_NEAR(f.task.step(0, 0.5).learnerRad, 0.45, 1e-15);
  EXPECT_NEAR(f.task.step(1, -3.0).learnerRad, 0.35, 1e-15);
  const TaskOutcome out = f.task.step(2, -0.25);
  EXPECT_NEAR(out.learnerRad, 0.25, 1e-15);
  EXPECT_NEAR(out.rewardMdp, -0.1, 1e-15);
}

TEST(MirrorTask, ClampsTheAngleToTheJointRange) {
  Fixture f;
  f.config.initialAngleRad = 1.5;
  MirrorTask high(f.config, f.arm);
  high.reset();
  EXPECT_DOUBLE_EQ(high.step(0, 0.1).learnerRad, 1.5446);
  EXPECT_DOUBLE_EQ(high.normalisedLearnerAngle(), 1.0);
  f.config.initialAngleRad = 0.05;
  MirrorTask low(f.config, f.arm);
  low.reset();
  EXPECT_DOUBLE_EQ(low.step(0, -0.1).learnerRad, 0.0349);
  EXPECT_DOUBLE_EQ(low.normalisedLearnerAngle(), 0.0);
}

TEST(MirrorTask, NormalisesTheAngleOverTheJointRange) {
  Fixture f;
  // (0.35 - 0.0349) / (1.5446 - 0.0349)
  EXPECT_NEAR(f.task.normalisedLearnerAngle(), 0.3151 / 1.5097, 1e-12);
}

TEST(MirrorTask, NonFiniteActionMovesNothing) {
  Fixture f;
  EXPECT_DOUBLE_EQ(f.task.step(0, std::nan("")).learnerRad, 0.35);
  EXPECT_DOUBLE_EQ(f.task.step(1, INFINITY).learnerRad, 0.35);
}

TEST(MirrorTask, TargetFollowsTheTrajectory) {
  Fixture f;
  EXPECT_DOUBLE_EQ(f.task.step(450, 0.0).targetRad, 1.22);
}

}  // namespace
}  // namespace acrl
