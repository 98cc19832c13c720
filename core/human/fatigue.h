#pragma once

#include <cstdint>

#include "core/human/human_params.h"
#include "core/task/trajectory.h"

namespace acrl::human {

/// The flexed plateau at `step` (docs/design.md section 3.8, The human model): the amplitude,
/// less fatiguePerWindow for every window of the trajectory gone by (a slow linear drift, in
/// fractions of a window), never below 0.
double plateauAt(const ControlStyle& control, const TrajectoryConfig& trajectory,
                 std::int64_t step);

}  // namespace acrl::human
