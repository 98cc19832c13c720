#include "core/session/press_queue.h"

#include <cstdio>

namespace acrl {

void PressQueue::restartClock(Clock::time_point sessionStart) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_start = sessionStart;
}

void PressQueue::setAdmission(PressOutcome outcome, Clock::time_point since) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (outcome == PressOutcome::kAccepted && m_admission != PressOutcome::kAccepted) {
    m_refusedBeforeOpening = m_admission;
    m_openedAt = since;
  }
  m_admission = outcome;
}

PressOutcome PressQueue::push(double value, Clock::time_point at) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_admission != PressOutcome::kAccepted) return m_admission;
  if (at < m_openedAt) return m_refusedBeforeOpening;
  const double timeS = std::chrono::duration<double>(at - m_start).count();
  m_pending.push_back(PressEvent{value, timeS, -1, false, 0.0});
  return PressOutcome::kAccepted;
}

double PressQueue::sessionTimeS(Clock::time_point at) const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return std::chrono::duration<double>(at - m_start).count();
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

const char* pressOutcomeName(PressOutcome outcome) {
  // in the order of PressOutcome
  static constexpr const char* kNames[] = {"accepted", "paused", "no feedback", "no session"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(PressOutcome::kRefusedNoSession) + 1);
  const auto i = static_cast<std::size_t>(outcome);
  return i < std::size(kNames) ? kNames[i] : "unknown";
}

std::string refusedPressNote(PressOutcome outcome, double value, double pressTimeS) {
  const char* why = outcome == PressOutcome::kRefusedPaused ? "while paused"
                    : outcome == PressOutcome::kRefusedNoFeedback
                        ? "(the condition takes no feedback)"
                        : "(no live run)";
  char text[160];
  std::snprintf(text, sizeof text, "%s %s: value %+g, press_time_s %.3f", kRefusedPressNotePrefix,
                why, value, pressTimeS);
  return text;
}

}  // namespace acrl
