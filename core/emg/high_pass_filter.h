#pragma once

#include <array>

#include "core/device/myo_protocol.h"

namespace acrl {

/// One value per EMG channel, in the armband's int8 counts (or a statistic of them).
using EmgChannels = std::array<double, myo::kEmgChannels>;

/// Stage 1: a first-order high-pass filter on each channel, the discrete RC filter
///   y[n] = a·(y[n-1] + x[n] - x[n-1]),  a = RC / (RC + dt),  RC = 1 / (2π·cutoffHz),
/// which removes the electrodes' DC offset and slow movement drift. The first sample after
/// construction or reset() primes the state (x[-1] = x[0], y[-1] = 0), so a constant input
/// gives 0 from the start. A cut-off of 0 passes the input through unchanged. Allocates nothing.
class HighPassFilter {
 public:
  /// Throws std::invalid_argument unless 0 <= cutoffHz < sampleRateHz / 2 and the rate is
  /// positive.
  HighPassFilter(double cutoffHz, double sampleRateHz);

  /// Filters one sample of all channels into `out` (counts).
  void apply(const myo::EmgSample& in, EmgChannels& out);
  void reset() { m_primed = false; }
  /// The coefficient a (1 when the filter is off).
  double alpha() const { return m_alpha; }

 private:
  double m_alpha = 1.0;
  bool m_enabled = false;
  bool m_primed = false;
  EmgChannels m_previousIn{};
  EmgChannels m_previousOut{};
};

}  // namespace acrl
