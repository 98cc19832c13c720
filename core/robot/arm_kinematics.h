#pragma once

#include <Eigen/Geometry>

#include "core/robot/arm_model.h"

namespace acrl {

/// Where one arm's links are, in the torso frame, for a given elbow flexion.
struct ArmFrames {
  Eigen::Isometry3d upperArm;  ///< at the shoulder joints, after the held pitch and roll
  Eigen::Isometry3d forearm;   ///< at the elbow, after the held yaw and the elbow roll
  Eigen::Isometry3d hand;      ///< at the wrist
  Eigen::Vector3d elbow() const { return forearm.translation(); }
  Eigen::Vector3d wrist() const { return hand.translation(); }
  Eigen::Vector3d handPoint;  ///< the hand offset point (fingertip end of the drawn hand)
};

/// Forward kinematics of the Nao arm chain (URDF convention): shoulder pitch about Y, shoulder
/// roll about Z, elbow yaw about X, elbow roll about Z; `flexionRad` is the positive flexion
/// angle, mapped to the side's elbow-roll sign.
ArmFrames armFrames(const ArmSideModel& side, double flexionRad);

/// The held part of the chain: torso -> upper-arm frame, and upper arm -> elbow-roll joint
/// frame (before the roll). The physics model welds and pins at exactly these frames.
Eigen::Isometry3d shoulderFrame(const ArmSideModel& side);
Eigen::Isometry3d elbowJointFrame(const ArmSideModel& side);

}  // namespace acrl
