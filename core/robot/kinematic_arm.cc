#include "core/robot/kinematic_arm.h"

namespace acrl {

void KinematicArm::reset(double leftRad, double rightRad) {
  m_left = leftRad;
  m_right = rightRad;
}

void KinematicArm::step(double leftCommandRad, double rightTargetRad) {
  m_left = leftCommandRad;
  m_right = rightTargetRad;
}

}  // namespace acrl
