#include "core/session/live_control.h"

#include <algorithm>

namespace acrl {

void LiveControl::set(double value, std::chrono::steady_clock::time_point at) {
  m_value.store(std::clamp(value, 0.0, 1.0), std::memory_order_relaxed);
  m_newestNs.store(
      std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch()).count(),
      std::memory_order_relaxed);
}

std::optional<std::chrono::steady_clock::time_point> LiveControl::newestSampleTime() const {
  const std::int64_t ns = m_newestNs.load(std::memory_order_relaxed);
  if (ns < 0) return std::nullopt;
  return std::chrono::steady_clock::time_point(std::chrono::nanoseconds(ns));
}

void LiveControl::setFault(std::string why) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_fault = std::move(why);
  m_faulty.store(true);
}

void LiveControl::clearFault() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_fault.clear();
  m_faulty.store(false);
}

double LiveControl::signal(std::int64_t) { return m_value.load(std::memory_order_relaxed); }

std::optional<std::string> LiveControl::fault() const {
  if (!m_faulty.load()) return std::nullopt;  // the common case takes no lock
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_fault.empty()) return std::nullopt;
  return m_fault;
}

}  // namespace acrl
