#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace acrl {

/// Where the agent's control signal (the state's EMG dimension, in [0, 1]) comes from: the
/// simulated EMG, a scripted stream, and later the live Myo or a recording. A run asks for
/// each step's value once, in increasing step order. Not thread-safe.
class ControlSource {
 public:
  virtual ~ControlSource() = default;

  /// Control signal for `step`, in [0, 1].
  virtual double signal(std::int64_t step) = 0;
  /// Number of steps the source can supply, or nullopt if unbounded.
  virtual std::optional<std::int64_t> length() const { return std::nullopt; }
  /// Short description recorded with a run ("simulated", "scripted", ...).
  virtual std::string name() const = 0;
  /// Why the source cannot supply a signal right now (a lost Myo link, say), or nullopt while
  /// it can. A live session pauses itself on a fault.
  virtual std::optional<std::string> fault() const { return std::nullopt; }
  /// When the newest sample behind the signal arrived (steady_clock), for a live source; the
  /// session runner marks a step stale when it is too old. nullopt for sources that are never
  /// stale (simulated, scripted, a recording replayed step by step) and before a first sample.
  virtual std::optional<std::chrono::steady_clock::time_point> newestSampleTime() const {
    return std::nullopt;
  }
};

}  // namespace acrl
