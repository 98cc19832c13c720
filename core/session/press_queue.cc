#include "core/session/press_queue.h"

namespace acrl {

void PressQueue::push(double value, Clock::time_point at) {
  const double timeS = std::chrono::duration<double>(at - m_start).count();
  const std::lock_guard<std::mutex> lock(m_mutex);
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
