#include "core/signals/simulated_emg.h"

#include <algorithm>

namespace acrl {

SimulatedEmg::SimulatedEmg(const SimulatedEmgConfig& config, const TrajectoryConfig& trajectory,
                           std::uint64_t seed)
    : m_config(config), m_trajectory(trajectory), m_rng(seed, RngStream::kEmg) {}

double SimulatedEmg::signal(std::int64_t step) {
  const double ideal = idealEmg(m_trajectory, step - m_config.delaySteps);
  return std::clamp(ideal + m_config.noiseSd * m_rng.normal(), 0.0, 1.0);
}

}  // namespace acrl
