#include "core/session/press_queue.h"

namespace acrl {

void PressQueue::restartClock(Clock::time_point sessionStart) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_start = sessionStart;
}

void PressQueue::push(double value, Clock::time_point at) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  const double timeS = std::chrono::duration<double>(at - m_start).count();
  m_pending.push_back(PressEvent{value, timeS, -1, false, 0.0});
}

Presses PressQueue::take(std::int64_t step, std::vector<PressEvent>& applied,
                         Clock::time_point now) {
  Presses sum;
  const std::lock_guard<std::mutex> lock(m_mutex);
  const double nowS = std::chrono::duration<double>(now - m_start).count();
  for (PressEvent& press : m_pending) {
    press.appliedStep = step;
    press.appliedTimeS = nowS;
    sum.value += press.value;
    ++sum.count;
    applied.push_back(press);
  }
  m_pending.clear();  // keeps its capacity
  return sum;
}

}  // namespace acrl
