#pragma once

#include "core/robot/arm.h"

namespace acrl {

/// Ideal servo: each elbow reaches its commanded angle exactly within the step. The fast arm
/// for batch sweeps; the reference figures of docs/design.md section 4 were made with it.
class KinematicArm final : public Arm {
 public:
  void reset(double leftRad, double rightRad) override;
  void step(double leftCommandRad, double rightTargetRad) override;
  double leftAngle() const override { return m_left; }
  double rightAngle() const override { return m_right; }
  std::string name() const override { return "kinematic"; }

 private:
  double m_left = 0.0;
  double m_right = 0.0;
};

}  // namespace acrl
