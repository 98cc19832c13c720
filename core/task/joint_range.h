#pragma once

#include <algorithm>

namespace acrl {

/// Flexion range of an elbow, in positive flexion angles (the core's convention). The Nao's
/// RElbowRoll spans [0.0349, 1.5446] rad; its LElbowRoll is the mirror image, and only the
/// robot model flips the sign.
struct JointRange {
  double minRad = 0.0349;
  double maxRad = 1.5446;

  double clamp(double angleRad) const { return std::clamp(angleRad, minRad, maxRad); }
  /// The angle mapped to [0, 1] over the range (the state's second dimension).
  double normalise(double angleRad) const { return (angleRad - minRad) / (maxRad - minRad); }
};

}  // namespace acrl
