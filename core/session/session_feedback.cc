#include "core/session/session_feedback.h"

#include <cmath>

namespace acrl {

SessionFeedback::SessionFeedback(PressQueue& live, bool countLive,
                                 std::unique_ptr<FeedbackSource> simulated, double stepS,
                                 const FeedbackConfig& buttons)
    : m_live(live),
      m_countLive(countLive),
      m_simulated(std::move(simulated)),
      m_stepS(stepS),
      m_buttons(buttons) {
  m_applied.reserve(64);
  m_dropped.reserve(64);
}

Presses SessionFeedback::presses(std::int64_t step, const TrainerView& view) {
  m_applied.clear();
  Presses sum;
  if (m_simulated) {
    sum = m_simulated->presses(step, view);
    m_live.spend(sum.count);  // the trainer's presses spend the run's feedback budget too
    // the simulated trainer presses once per step at most, at the step's start
    if (sum.count > 0)
      m_applied.push_back(PressEvent{sum.value, step * m_stepS, step, true, step * m_stepS});
  }
  if (!m_countLive) {
    m_dropped.clear();
    m_live.take(step, m_dropped);
    return sum;
  }
  const std::size_t first = m_applied.size();
  // the presses the queue refused for the budget are the step's refused ones (Run::withinBudget
  // adds those it refuses itself)
  sum.refused += m_live.take(step, m_applied).refused;
  for (std::size_t i = first; i < m_applied.size(); ++i) {
    const double v = m_applied[i].value;
    // the button whose value this is (the nearer one, should a value ever be off by rounding)
    sum.add(std::abs(v - m_buttons.rewardValue) <= std::abs(v - m_buttons.punishValue), v);
  }
  return sum;
}

std::string SessionFeedback::name() const {
  if (m_simulated && m_countLive) return m_simulated->name() + " + participant";
  if (m_simulated) return m_simulated->name();
  return m_countLive ? "participant" : "none";
}

}  // namespace acrl
