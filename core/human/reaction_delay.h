#pragma once

#include <cstdint>

#include "core/human/human_params.h"
#include "core/random/rng.h"
#include "core/task/trajectory.h"

namespace acrl::human {

/// A participant's reaction delay (docs/design.md section 3.8, The human model): drawn anew at
/// each set-point change around their mean, N(delayMeanSteps, delaySdSteps) rounded to whole
/// steps and clipped at 0. The changes are acrl::setPointChange()'s, where the ideal EMG moves
/// to the next set point's level; a fluid trajectory has none, so its continuous ideal EMG is
/// delayed as a whole by the delay drawn at construction, the first of every trajectory.
class ReactionDelay {
 public:
  ReactionDelay(double meanSteps, double sdSteps, const TrajectoryConfig& trajectory,
                std::uint64_t seed);

  /// The delay in force at `step`; call in increasing step order, once per step.
  int delayAt(std::int64_t step);

 private:
  int draw();

  double m_mean;
  double m_sd;
  TrajectoryConfig m_trajectory;
  Rng m_rng;
  int m_delay = 0;
};

}  // namespace acrl::human
