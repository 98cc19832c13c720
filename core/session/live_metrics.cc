#include "core/session/live_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {

LiveMetrics::LiveMetrics(int windowSteps) {
  if (windowSteps <= 0) throw std::invalid_argument("LiveMetrics: windowSteps must be > 0");
  m_window.assign(static_cast<std::size_t>(windowSteps), 0.0);
}

void LiveMetrics::add(const StepRecord& record) {
  const double absError = std::abs(record.errorRad);
  double& slot =
      m_window[static_cast<std::size_t>(m_steps % static_cast<std::int64_t>(m_window.size()))];
  m_windowSum += absError - slot;
  slot = absError;
  m_sum += absError;
  m_feedback += record.pressCount;
  m_rewards += record.rewardCount;
  m_punishments += record.punishCount;
  m_refused += record.refusedCount;
  ++m_steps;
  // the running window sum drifts by rounding; recompute it once per window
  if (m_steps % static_cast<std::int64_t>(m_window.size()) == 0) {
    m_windowSum = 0.0;
    for (double e : m_window) m_windowSum += e;
  }
}

void LiveMetrics::reset() {
  std::fill(m_window.begin(), m_window.end(), 0.0);
  m_steps = m_feedback = m_rewards = m_punishments = m_refused = 0;
  m_sum = m_windowSum = 0.0;
}

double LiveMetrics::maeSoFar() const {
  return m_steps ? m_sum / static_cast<double>(m_steps) : 0.0;
}

double LiveMetrics::maeLastWindow() const {
  const std::int64_t n =
      std::min<std::int64_t>(m_steps, static_cast<std::int64_t>(m_window.size()));
  return n ? m_windowSum / static_cast<double>(n) : 0.0;
}

}  // namespace acrl
