#pragma once

#include <cstdint>
#include <vector>

#include "core/device/myo_protocol.h"

namespace acrl::myo {

/// One sample on the rebuilt 200 Hz timeline.
struct TimedSample {
  std::int64_t index = 0;  ///< position on the 200 Hz timeline; time_s = index / 200
  EmgSample channels{};
};

/// A run of samples the armband should have sent but that never arrived.
struct SampleGap {
  std::int64_t firstIndex = 0;
  std::int64_t count = 0;
};

/// Rebuilds the armband's 200 Hz sample timeline from its notifications.
///
/// The Myo sends no timestamps. Each notification carries two samples 5 ms apart, and the four
/// EmgData characteristics take turns (0, 1, 2, 3, 0, ...), so each one notifies at 25 Hz. The
/// timeline numbers samples in arrival order and infers what was lost two ways: a skip in the
/// characteristic rotation (one to three notifications lost), and, after a silence of a second
/// or more (the watchdog's stale link) or a reconnect, the arrival clock, rounded to whole turns
/// of the rotation. Shorter silences are delays, not losses: Bluetooth and a busy host deliver
/// notifications in bursts, so arrival times alone never move a sample.
///
/// Not thread-safe: feed it from the thread that receives the notifications.
class EmgTimeline {
 public:
  /// Adds the notification from EmgData`characteristic` (0..3) that arrived at `arrivalS`
  /// (seconds on a monotonic clock). Appends its two samples to `out`, numbered after any samples
  /// found missing before them.
  void add(int characteristic, const EmgPacket& packet, double arrivalS,
           std::vector<TimedSample>& out);

  /// Marks an interruption of the stream (a reconnect): the next notification is placed by the
  /// clock alone, since the rotation restarts anywhere.
  void markInterruption();

  /// Ends the stream at `endS` with the link lost (reconnecting gave up, or the recording's time
  /// ran out while it was still reconnecting): the samples the clock says were due from the last
  /// notification to `endS` never came, so they count as missing, as one gap at the end, and
  /// samplesReceived() + samplesMissing() == samplesExpected(). From then on samplesExpected()
  /// counts up to `endS` only. Nothing is counted before the first notification (nothing was
  /// expected yet). Later notifications are still numbered after the tail.
  void endLost(double endS);
  /// Whether endLost() was called.
  bool endedLost() const { return m_ended; }

  std::int64_t samplesReceived() const { return m_received; }
  /// Samples that should have arrived between the first notification and `nowS` (or the end
  /// endLost() gave, if earlier).
  std::int64_t samplesExpected(double nowS) const;
  std::int64_t samplesMissing() const { return m_missing; }
  const std::vector<SampleGap>& gaps() const { return m_gaps; }
  /// Received samples per second of arrival time since the first notification (0 before two).
  double sampleRateHz(double nowS) const;
  /// Index the next sample will get if nothing is lost.
  std::int64_t nextIndex() const { return m_next; }

 private:
  void skip(std::int64_t samples);

  bool m_started = false;
  bool m_interrupted = false;
  bool m_ended = false;
  double m_endS = 0.0;
  double m_firstArrivalS = 0.0;
  double m_lastArrivalS = 0.0;
  int m_lastCharacteristic = -1;
  std::int64_t m_next = 0;
  std::int64_t m_received = 0;
  std::int64_t m_missing = 0;
  std::vector<SampleGap> m_gaps;
};

}  // namespace acrl::myo
