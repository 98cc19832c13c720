#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "core/signals/control_source.h"

namespace acrl {

/// A control signal fed live from another thread: the Myo's processed EMG, or a recording
/// replayed in real time. The feeder sets the latest value (and a fault while the link is
/// down); each control step reads whatever is latest. This is the resampling to the 30 ms
/// control step of a live source: a step takes the newest value.
///
/// Thread contract: set()/setFault()/clearFault() from the feeding thread; signal()/fault()/
/// newestSampleTime() from the session runner. The value and its time are atomics; the fault
/// text is guarded by a mutex.
class LiveControl final : public ControlSource {
 public:
  explicit LiveControl(std::string name) : m_name(std::move(name)) {}

  /// The newest control value, clipped to [0, 1], from samples that arrived `at`.
  void set(double value,
           std::chrono::steady_clock::time_point at = std::chrono::steady_clock::now());
  /// The source cannot supply a signal (a lost link): the session pauses on its next step.
  void setFault(std::string why);
  void clearFault();

  double signal(std::int64_t step) override;
  std::string name() const override { return m_name; }
  std::optional<std::string> fault() const override;
  std::optional<std::chrono::steady_clock::time_point> newestSampleTime() const override;

 private:
  const std::string m_name;
  std::atomic<double> m_value{0.0};
  std::atomic<bool> m_faulty{false};
  std::atomic<std::int64_t> m_newestNs{-1};  // steady_clock's time of the newest set(); -1: none
  mutable std::mutex m_mutex;
  std::string m_fault;  // guarded by m_mutex
};

}  // namespace acrl
