#include "core/human/fatigue.h"

#include <algorithm>

namespace acrl::human {

double plateauAt(const ControlStyle& control, const TrajectoryConfig& trajectory,
                 std::int64_t step) {
  if (control.fatiguePerWindow == 0.0) return control.amplitude;
  const double windows = static_cast<double>(step) / trajectory.windowSteps;
  return std::max(0.0, control.amplitude - control.fatiguePerWindow * windows);
}

}  // namespace acrl::human
