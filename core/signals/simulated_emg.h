#pragma once

#include <cstdint>

#include "core/random/rng.h"
#include "core/signals/control_source.h"
#include "core/task/trajectory.h"

namespace acrl {

/// Simulated participant (docs/design.md section 3.2, State and the simulated control signal).
struct SimulatedEmgConfig {
  double noiseSd = 0.05;  ///< sd of the additive Gaussian noise
  int delaySteps = 0;     ///< reaction delay d: the signal follows the ideal EMG of step t - d
};

/// Ideal EMG of step t - delaySteps (idealEmg, for the run's trajectory), plus N(0, noiseSd),
/// clipped to [0, 1]. Before the run starts the ideal signal is that of step 0: rest (0) for the
/// paper's set points and for `fluid`, the first set point's level for `multi`.
class SimulatedEmg final : public ControlSource {
 public:
  SimulatedEmg(const SimulatedEmgConfig& config, const TrajectoryConfig& trajectory,
               std::uint64_t seed);

  double signal(std::int64_t step) override;
  std::string name() const override { return "simulated"; }

 private:
  SimulatedEmgConfig m_config;
  TrajectoryConfig m_trajectory;
  Rng m_rng;
};

}  // namespace acrl
