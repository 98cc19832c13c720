#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/signals/feedback_source.h"

namespace acrl {

/// One REWARD or PUNISH press, as logged: when it was made and the step it counted on.
struct PressEvent {
  double value = 0.0;       ///< +1 REWARD, -0.5 PUNISH by default (DESIGN.md section 2)
  double pressTimeS = 0.0;  ///< seconds since the session started, steady clock
  std::int64_t appliedStep = -1;
  bool simulated = false;     ///< made by the simulated trainer, not a person
  double appliedTimeS = 0.0;  ///< when the step that counted it took it (same clock)
};

/// Presses crossing from the GUI thread to the session runner.
///
/// Thread contract: push() from any thread (the GUI's); take() from the runner thread only.
/// One mutex guards the pending list; each call holds it for a copy of a few entries.
class PressQueue {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PressQueue(Clock::time_point sessionStart = Clock::now()) : m_start(sessionStart) {}

  /// Press times count from `sessionStart` from now on (the moment the session starts).
  void restartClock(Clock::time_point sessionStart = Clock::now());

  /// A press of `value` made at `at`. It counts on the next step the runner takes.
  void push(double value, Clock::time_point at = Clock::now());

  /// Every press made since the last call, stamped with `step` and the time `now`, appended to
  /// `applied`. Returns their sum and count. `applied` should have spare capacity, so the step
  /// does not allocate.
  Presses take(std::int64_t step, std::vector<PressEvent>& applied,
               Clock::time_point now = Clock::now());

 private:
  std::mutex m_mutex;
  Clock::time_point m_start;          // guarded by m_mutex
  std::vector<PressEvent> m_pending;  // guarded by m_mutex
};

}  // namespace acrl
