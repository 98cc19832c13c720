#include "core/robot/arm_kinematics.h"

namespace acrl {
namespace {

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

Eigen::Isometry3d shoulderFrame(const ArmSideModel& side) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(vec(side.shoulderOffsetM));
  t.rotate(Eigen::AngleAxisd(side.shoulderPitchRad, Eigen::Vector3d::UnitY()));
  t.rotate(Eigen::AngleAxisd(side.shoulderRollRad, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Isometry3d elbowJointFrame(const ArmSideModel& side) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(side.upperArmLengthM, side.elbowOffsetYM, 0.0));
  t.rotate(Eigen::AngleAxisd(side.elbowYawRad, Eigen::Vector3d::UnitX()));
  return t;
}

ArmFrames armFrames(const ArmSideModel& side, double flexionRad) {
  ArmFrames f;
  f.upperArm = shoulderFrame(side);
  f.forearm = f.upperArm * elbowJointFrame(side) *
              Eigen::AngleAxisd(side.rollFromFlexion(flexionRad), Eigen::Vector3d::UnitZ());
  f.hand = f.forearm * Eigen::Translation3d(side.lowerArmLengthM, 0.0, 0.0);
  f.handPoint = f.hand * Eigen::Vector3d(side.handOffsetXM, 0.0, side.handOffsetZM);
  return f;
}

}  // namespace acrl
