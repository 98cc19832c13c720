#include "core/signals/scripted_feedback.h"

#include <algorithm>

namespace acrl {

ScriptedFeedback::ScriptedFeedback(std::vector<ScriptedPress> presses, const FeedbackConfig& config)
    : m_presses(std::move(presses)), m_config(config) {
  std::stable_sort(m_presses.begin(), m_presses.end(),
                   [](const ScriptedPress& a, const ScriptedPress& b) { return a.step < b.step; });
}

Presses ScriptedFeedback::presses(std::int64_t step, const TrainerView&) {
  Presses out;
  while (m_next < m_presses.size() && m_presses[m_next].step < step) ++m_next;  // skipped steps
  while (m_next < m_presses.size() && m_presses[m_next].step == step) {
    const bool reward = m_presses[m_next].reward;
    out.add(reward, reward ? m_config.rewardValue : m_config.punishValue);
    ++m_next;
  }
  return out;
}

}  // namespace acrl
