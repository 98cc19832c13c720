#include "core/session/press_queue.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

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
  if (m_budget > 0 && m_spent >= m_budget) {
    ++m_refusedForBudget;
    return PressOutcome::kRefusedBudget;
  }
  ++m_spent;
  const double timeS = std::chrono::duration<double>(at - m_start).count();
  m_pending.push_back(PressEvent{value, timeS, -1, false, 0.0});
  return PressOutcome::kAccepted;
}

void PressQueue::setBudget(std::int64_t budget) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_budget = std::max<std::int64_t>(0, budget);
  m_spent = 0;
  m_refusedForBudget = 0;
}

void PressQueue::spend(int presses) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_budget > 0) m_spent = std::min(m_budget, m_spent + std::max(0, presses));
}

std::int64_t PressQueue::pressesLeft() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_budget > 0 ? m_budget - m_spent : -1;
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
  sum.refused = m_refusedForBudget;
  m_refusedForBudget = 0;
  return sum;
}

const char* pressOutcomeName(PressOutcome outcome) {
  // in the order of PressOutcome
  static constexpr const char* kNames[] = {"accepted", "paused", "no feedback", "no session",
                                           "budget spent"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(PressOutcome::kRefusedBudget) + 1);
  const auto i = static_cast<std::size_t>(outcome);
  return i < std::size(kNames) ? kNames[i] : "unknown";
}

std::string refusedPressNote(PressOutcome outcome, double value, double pressTimeS,
                             std::int64_t budget) {
  char text[200];
  if (outcome == PressOutcome::kRefusedBudget) {
    std::snprintf(text, sizeof text,
                  "%s: the feedback budget is spent (%lld presses): value %+g, press_time_s %.3f",
                  kRefusedPressNotePrefix, static_cast<long long>(budget), value, pressTimeS);
    return text;
  }
  const char* why = outcome == PressOutcome::kRefusedPaused ? "while paused"
                    : outcome == PressOutcome::kRefusedNoFeedback
                        ? "(the condition takes no feedback)"
                        : "(no live run)";
  std::snprintf(text, sizeof text, "%s %s: value %+g, press_time_s %.3f", kRefusedPressNotePrefix,
                why, value, pressTimeS);
  return text;
}

}  // namespace acrl
