#include "core/session/press_queue.h"

namespace acrl {

void PressQueue::restartClock(Clock::time_point sessionStart) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_start = sessionStart;
}

void PressQueue::push(double value, Clock::time_point at) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  const double timeS = std::chrono::duration<double>(at - m_start).count();
  m_pending.push_back(PressEvent{value, timeS, -1, false});
}

Presses PressQueue::take(std::int64_t step, std::vector<PressEvent>& applied) {
  Presses sum;
  const std::lock_guard<std::mutex> lock(m_mutex);
  for (PressEvent& press : m_pending) {
    press.appliedStep = step;
    sum.value += press.value;
    ++sum.count;
    applied.push_back(press);
  }
  m_pending.clear();  // keeps its capacity
  return sum;
}

}  // namespace acrl
