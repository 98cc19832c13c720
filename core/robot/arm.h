#pragma once

#include <string>

namespace acrl {

/// The two elbows behind the task, in positive flexion angles (rad).
///
/// One control step: the left elbow's servo tracks a commanded angle and the right elbow
/// follows its prescribed trajectory to a target angle. Implementations: KinematicArm (an
/// ideal servo, for batch sweeps) and a physics model. Not thread-safe.
class Arm {
 public:
  virtual ~Arm() = default;

  /// Places both elbows at rest at the given angles.
  virtual void reset(double leftRad, double rightRad) = 0;
  /// Advances one control step. `leftCommandRad` is within the joint range.
  virtual void step(double leftCommandRad, double rightTargetRad) = 0;
  /// Measured left (learner) elbow flexion.
  virtual double leftAngle() const = 0;
  /// Measured right (preprogrammed) elbow flexion.
  virtual double rightAngle() const = 0;
  /// Short name recorded with a run ("kinematic", ...).
  virtual std::string name() const = 0;
};

}  // namespace acrl
