#pragma once

#include <cstdint>

#include "core/task/trajectory.h"

namespace acrl::human {

/// Whether the target moves at `step`: its angle changed since the previous step (the paper's
/// Fig. 3: k in [400, 450) and [0, 50) for its two set points). Step 0 is at rest.
bool targetMoving(const TrajectoryConfig& trajectory, std::int64_t step);

}  // namespace acrl::human
