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
/// With h = windowSteps/2 and k = step mod windowSteps:
/// - `setpoints` (the paper's): the low set point for k < h, the high one after; each switch is
///   a cosine ramp of rampSteps steps, starting at k = h (low to high) and at k = 0 (high to
///   low). The first window starts low.
/// - `multi`: setPoints visited in turn, one per half window: half window i (steps [i·h,
///   (i+1)·h)) heads for setPoints[i mod n], reached along the same cosine ramp of rampSteps
///   steps from setPoints[(i-1) mod n]. The first half window is at setPoints[0] without a ramp.
///   With setPoints = {lowRad, highRad} it is `setpoints`, value for value.
/// - `fluid`: lowRad + (highRad - lowRad)·(1 - cos(2π·k/windowSteps))/2, a raised cosine of
///   period windowSteps with no set points: at lowRad with zero velocity at k = 0, at highRad
///   at k = h.
struct TrajectoryConfig {
  int windowSteps = 800;  ///< one flex-extend cycle: 800 steps = 24 s at 30 ms
  double lowRad = 0.35;   ///< extended set point (flexion angle)
  double highRad = 1.22;  ///< flexed set point
  int rampSteps = 50;     ///< length of each cosine ramp
  TrajectoryKind kind = TrajectoryKind::kSetPoints;
  /// The set points `multi` visits in turn, one per half window (rad, each in the joint range).
  std::vector<double> setPoints = {0.35, 0.8, 1.22};
};

/// Target flexion angle of the right elbow at `step`, in rad. A negative step (before the run)
/// is where the target starts, as step 0. Throws std::invalid_argument for `multi` without set
/// points (Parameters::validate refuses them).
double targetAngle(const TrajectoryConfig& config, std::int64_t step);

/// Ideal control signal at `step`, in [0, 1]: what a perfect participant sends, the target's
/// place in the trajectory's range (docs/design.md section 3.2). It moves with the set point
/// the target heads for, at the start of its ramp, not along the ramp:
/// - `setpoints`: 1 while the right arm is flexed (k >= windowSteps/2), else 0.
/// - `multi`: (setPoints[i mod n] - lowest)/(highest - lowest) over half window i, lowest and
///   highest of setPoints; 0 if all set points are equal. With setPoints = {lowRad, highRad}
///   it is `setpoints`' 0 and 1.
/// - `fluid`: (1 - cos(2π·k/windowSteps))/2, that is (target - lowRad)/(highRad - lowRad) at the
///   same step, without lag.
/// Negative steps (before the run) take the value of step 0: rest (0) for `setpoints` and
/// `fluid`, setPoints[0]'s level for `multi`.
double idealEmg(const TrajectoryConfig& config, std::int64_t step);

/// True while the target moves: in the rampSteps steps of a ramp from one set point to the next
/// (`setpoints`: k in [h, h + rampSteps) and, after the first window, k in [0, rampSteps);
/// `multi`: the first rampSteps steps of every half window but the first), always for `fluid`
/// (from step 0). False before the run (negative steps).
bool targetMoving(const TrajectoryConfig& config, std::int64_t step);

/// True at the first step of each ramp, where the set point the target heads for, and the
/// ideal EMG with it, change (`setpoints`: k = h, and k = 0 after the first window; `multi`:
/// the start of every half window but the first). Never for `fluid`, which has no set points.
bool setPointChange(const TrajectoryConfig& config, std::int64_t step);

/// Steps of one cycle of the target, after which it repeats: windowSteps for `setpoints` and
/// `fluid`, setPoints.size()·windowSteps/2 for `multi`.
std::int64_t trajectoryPeriod(const TrajectoryConfig& config);

/// Position of `step` within its window, k in [0, windowSteps).
inline int windowPosition(const TrajectoryConfig& config, std::int64_t step) {
  return static_cast<int>(step % config.windowSteps);
}

}  // namespace acrl
