#pragma once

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
};

}  // namespace acrl
