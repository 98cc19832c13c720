#include "core/human/reaction_delay.h"

#include <algorithm>
#include <cmath>

namespace acrl::human {

ReactionDelay::ReactionDelay(double meanSteps, double sdSteps, const TrajectoryConfig& trajectory,
                             std::uint64_t seed)
    : m_mean(meanSteps),
      m_sd(sdSteps),
      m_trajectory(trajectory),
      m_rng(seed, RngStream::kReactionDelay) {
  m_delay = draw();
}

int ReactionDelay::draw() {
  const double d = std::floor(m_mean + m_sd * m_rng.normal() + 0.5);
  return static_cast<int>(std::clamp(d, 0.0, 1.0e6));
}

int ReactionDelay::delayAt(std::int64_t step) {
  if (acrl::setPointChange(m_trajectory, step)) m_delay = draw();
  return m_delay;
}

}  // namespace acrl::human
