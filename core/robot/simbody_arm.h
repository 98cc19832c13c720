#pragma once

#include <memory>
#include <string>

#include "core/robot/arm.h"
#include "core/robot/arm_kinematics.h"
#include "core/robot/arm_model.h"

namespace acrl {

/// How the arm's equations of motion are advanced between servo ticks.
enum class SimbodyStepper {
  /// One Simbody realisation to Acceleration per servo tick. The servo holds its torque over
  /// the tick, so the left elbow's acceleration changes within it only through gravity (a
  /// slope of about 100 /s² per rad) and the joint stops: the step q += h·u + h²·a/2,
  /// u += h·a is exact for constant a, and treats the stops implicitly through their
  /// slope (Newmark, beta = 1/2, gamma = 1), which keeps their 2000 N·m/rad stable. The
  /// default, and the fast one.
  kServoTick,
  /// Simbody's error-controlled Runge-Kutta-Merson at `accuracy`, restarted at every tick:
  /// the reference that the tests hold kServoTick to.
  kRungeKuttaMerson,
};

/// Settings of the physics arm that are not properties of the robot.
struct SimbodyArmConfig {
  double stepSeconds = 0.03;  ///< one control step
  /// Left elbow servo: a digital cascade that runs servoTicks times per control step and holds
  /// its torque between ticks (zero-order hold), as a motor board does. The speed set-point is
  /// (command - q) / servoTimeConstant, limited to the model's speed limit; the torque is
  /// kd·(set-point - qdot), limited to the model's torque limit, with kd = servoSpeedGain·I/h
  /// (I the forearm's inertia about the elbow, h the tick): at gain 1 the speed loop would
  /// reach its set-point in one tick. Unsaturated it is a PD law of stiffness
  /// kd / servoTimeConstant (SimbodyArm::servoStiffness()).
  int servoTicks = 10;               ///< servo ticks per control step (3 ms at 30 ms)
  double servoTimeConstant = 0.007;  ///< s, of the position loop
  double servoSpeedGain = 1.0;       ///< fraction of the one-tick (dead-beat) speed-loop gain
  double stopStiffness = 2000.0;     ///< joint stops, N·m/rad (Force::MobilityLinearStop)
  double stopDissipation = 1.0;      ///< s/rad
  SimbodyStepper stepper = SimbodyStepper::kServoTick;
  double accuracy = 1e-2;  ///< Runge-Kutta-Merson accuracy, fixed at initialisation
  double gravity = 9.81;   ///< m/s², along -Z of the torso
};

/// The Nao's two elbows as a Simbody MultibodySystem: the torso welded to the ground; on each
/// side the shoulder and elbow yaw are held in the model's posture (folded into the elbow's
/// joint frame), the elbow roll is a pin joint carrying the forearm with the hand welded on
/// (one rigid body with both links' mass properties). Gravity is on, and MobilityLinearStop forces
/// hold the elbow limits.
///
/// The right elbow is prescribed (Motion::Custom, position level): over each step a cubic
/// Hermite segment takes it from the previous target to the new one, with position and speed
/// continuous across steps. The left elbow is driven by a torque- and
/// speed-limited position servo tracking the commanded angle; the angles reported are the
/// simulated ones, so lag and gravity sag are real. Simbody computes the accelerations, from
/// gravity, the stops, the servo's torque and the mass properties; the stepper
/// (SimbodyStepper) advances the left elbow's q and u from one servo tick to the next.
/// Not thread-safe.
class SimbodyArm final : public Arm {
 public:
  /// Builds the system. Throws std::invalid_argument for non-positive settings, and
  /// std::runtime_error "simbody arm: ..." where Simbody itself refuses (no SimTK exception
  /// leaves the arm, here or in step()).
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
  /// Simbody realisations over the last control step (for benchmarks).
  int lastRealizations() const;
  /// The servo's stiffness when unsaturated, kd / servoTimeConstant, N·m/rad.
  double servoStiffness() const;
  const SimbodyArmConfig& config() const { return m_config; }

 private:
  struct Impl;
  void advanceTo(double t1);
  void tickFast(double h);
  void tickMerson(double t1);
  SimbodyArmConfig m_config;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace acrl
