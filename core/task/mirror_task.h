#pragma once

#include <cstdint>

#include "core/robot/arm.h"
#include "core/task/joint_range.h"
#include "core/task/reward.h"
#include "core/task/trajectory.h"

namespace acrl {

/// Everything that defines the mirrored-elbow task.
struct MirrorTaskConfig {
  TrajectoryConfig trajectory;
  JointRange joint;
  RewardConfig reward;
  double maxDisplacementRad = 0.1;  ///< the action is clipped to [-max, max] per step
  double initialAngleRad = 0.35;    ///< learner's starting flexion (the first target)
};

/// What one step of the task produced.
struct TaskOutcome {
  double targetRad = 0.0;   ///< right elbow's angle after the step
  double learnerRad = 0.0;  ///< left elbow's measured angle after the step
  double errorRad = 0.0;    ///< learner - target
  double rewardMdp = 0.0;
};

/// The mirrored-elbow task: the agent's action is an angular displacement of the left elbow's
/// commanded angle; the right elbow follows the trajectory. The arm behind it may be the
/// kinematic ideal servo or a physics model. Not thread-safe.
class MirrorTask {
 public:
  /// `arm` must outlive the task.
  MirrorTask(const MirrorTaskConfig& config, Arm& arm);

  /// Places the arms at the start pose: learner at initialAngleRad, right at the target of step 0.
  void reset();

  /// Applies displacement `actionRad` (clipped) at `step`: the command is the current learner
  /// angle plus the clipped displacement, clamped to the joint range. A non-finite action is
  /// read as 0.
  TaskOutcome step(std::int64_t step, double actionRad);

  /// Learner angle normalised to [0, 1] over the joint range (clamped).
  double normalisedLearnerAngle() const;
  double learnerAngle() const { return m_arm.leftAngle(); }
  double targetAngle() const { return m_arm.rightAngle(); }
  const MirrorTaskConfig& config() const { return m_config; }

 private:
  MirrorTaskConfig m_config;
  Arm& m_arm;
};

}  // namespace acrl
