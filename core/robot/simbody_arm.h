#pragma once

#include <memory>
#include <string>

#include "core/robot/arm.h"
#include "core/robot/arm_kinematics.h"
#include "core/robot/arm_model.h"

namespace acrl {

/// Settings of the physics arm that are not properties of the robot.
struct SimbodyArmConfig {
  double stepSeconds = 0.03;  ///< one control step
  /// Left elbow servo, a cascade: the speed set-point is (stiffness / damping)·(command - q),
  /// limited to the model's speed limit; the torque is damping·(set-point - qdot), limited to
  /// the model's torque limit. Unsaturated it is the PD law stiffness·e - damping·qdot.
  double servoStiffness = 430.0;  ///< N·m/rad
  double servoDamping = 1.73;     ///< N·m·s/rad (about inertia / 1 ms)
  double stopStiffness = 2000.0;  ///< joint stops, N·m/rad (Force::MobilityLinearStop)
  double stopDissipation = 1.0;   ///< s/rad
  double accuracy = 1e-2;         ///< Runge-Kutta-Merson accuracy, fixed at initialisation
  double gravity = 9.81;          ///< m/s², along -Z of the torso
};

/// The Nao's two elbows as a Simbody MultibodySystem: the torso welded to the ground; on each
/// side the shoulder and elbow yaw are held in the model's posture (folded into the elbow's
/// joint frame), the elbow roll is a pin joint carrying the forearm with the hand welded on
/// (one rigid body with both links' mass properties). Gravity is on, and MobilityLinearStop forces hold the elbow limits.
///
/// The right elbow is prescribed (Motion::Custom, position level): over each step a cubic
/// Hermite segment takes it from the previous target to the new one, with position and speed
/// continuous across steps. The left elbow is driven by a torque- and
/// speed-limited position servo tracking the commanded angle; the angles reported are the
/// simulated ones, so lag and gravity sag are real. Not thread-safe.
class SimbodyArm final : public Arm {
 public:
  /// Builds the system. Throws std::invalid_argument for non-positive settings.
  SimbodyArm(const ArmModel& model, const SimbodyArmConfig& config = {});
  ~SimbodyArm() override;
  SimbodyArm(const SimbodyArm&) = delete;
  SimbodyArm& operator=(const SimbodyArm&) = delete;

  void reset(double leftRad, double rightRad) override;
  /// Integrates one control step. The left command is clamped to the joint range first, as
  /// the robot's own controller does.
  void step(double leftCommandRad, double rightTargetRad) override;
  double leftAngle() const override;
  double rightAngle() const override;
  std::string name() const override { return "simbody"; }

  /// Left elbow flexion speed, rad/s.
  double leftSpeed() const;
  /// Link frames of each arm from the simulated body transforms (for the arm view).
  ArmFrames leftFrames() const;
  ArmFrames rightFrames() const;
  /// Integrator steps taken over the last control step (for benchmarks).
  int lastSubsteps() const;
  const SimbodyArmConfig& config() const { return m_config; }

 private:
  struct Impl;
  void advanceTo(double t1);
  SimbodyArmConfig m_config;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace acrl
