#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace acrl {

/// The shape of the right elbow's motion (parameter `trajectory`): the paper's two set points,
/// several set points visited in turn, or a smooth periodic motion with no set points (the
/// paper's future work, docs/design.md section 3.1, Timing and the task).
enum class TrajectoryKind { kSetPoints, kMulti, kFluid };

/// "setpoints", "multi", "fluid".
const char* trajectoryKindName(TrajectoryKind kind);
/// The kind named `name`; false (and `kind` untouched) for any other text.
bool parseTrajectoryKind(const std::string& name, TrajectoryKind& kind);

/// The right elbow's preprogrammed trajectory (docs/design.md section 3.1, Timing and the task).
/// Per window of windowSteps steps, with k = step mod windowSteps: the low set point for
/// k < windowSteps/2, the high one after; each switch is a cosine ramp of rampSteps steps,
/// starting at k = windowSteps/2 (low to high) and at k = 0 (high to low). The first window
/// starts low.
struct TrajectoryConfig {
  int windowSteps = 800;  ///< one flex-extend cycle: 800 steps = 24 s at 30 ms
  double lowRad = 0.35;   ///< extended set point (flexion angle)
  double highRad = 1.22;  ///< flexed set point
  int rampSteps = 50;     ///< length of each cosine ramp
  TrajectoryKind kind = TrajectoryKind::kSetPoints;
  /// The set points `multi` visits in turn, one per half window (rad, each in the joint range).
  std::vector<double> setPoints = {0.35, 0.8, 1.22};
};

/// Target flexion angle of the right elbow at `step` (>= 0), in rad.
double targetAngle(const TrajectoryConfig& config, std::int64_t step);

/// Ideal control signal at `step`: 1 while the right arm is flexed (k >= windowSteps/2), else 0.
/// Negative steps (before the run) are rest, 0.
double idealEmg(const TrajectoryConfig& config, std::int64_t step);

/// Position of `step` within its window, k in [0, windowSteps).
inline int windowPosition(const TrajectoryConfig& config, std::int64_t step) {
  return static_cast<int>(step % config.windowSteps);
}

}  // namespace acrl
