#include "core/task/mirror_task.h"

#include <algorithm>
#include <cmath>

namespace acrl {

MirrorTask::MirrorTask(const MirrorTaskConfig& config, Arm& arm) : m_config(config), m_arm(arm) {}

void MirrorTask::reset() {
  m_arm.reset(m_config.joint.clamp(m_config.initialAngleRad),
              acrl::targetAngle(m_config.trajectory, 0));
}

TaskOutcome MirrorTask::step(std::int64_t step, double actionRad) {
  // a non-finite action (a diverged agent) moves nothing
  const double a = std::isfinite(actionRad) ? actionRad : 0.0;
  const double d = std::clamp(a, -m_config.maxDisplacementRad, m_config.maxDisplacementRad);
  const double command = m_config.joint.clamp(m_arm.leftAngle() + d);
  m_arm.step(command, acrl::targetAngle(m_config.trajectory, step));

  TaskOutcome out;
  out.targetRad = m_arm.rightAngle();
  out.learnerRad = m_arm.leftAngle();
  out.errorRad = out.learnerRad - out.targetRad;
  out.rewardMdp = mdpReward(m_config.reward, out.errorRad);
  return out;
}

double MirrorTask::normalisedLearnerAngle() const {
  return std::clamp(m_config.joint.normalise(m_arm.leftAngle()), 0.0, 1.0);
}

}  // namespace acrl
