#include "core/emg/high_pass_filter.h"

#include <cmath>
#include <stdexcept>

namespace acrl {

HighPassFilter::HighPassFilter(double cutoffHz, double sampleRateHz) {
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    throw std::invalid_argument("the EMG sample rate must be positive");
  if (!(cutoffHz >= 0.0) || !(cutoffHz < sampleRateHz / 2.0))
    throw std::invalid_argument("the high-pass cut-off must be in [0, sample rate / 2) Hz");
  m_enabled = cutoffHz > 0.0;
  if (m_enabled) {
    const double rc = 1.0 / (2.0 * M_PI * cutoffHz);
    const double dt = 1.0 / sampleRateHz;
    m_alpha = rc / (rc + dt);
  }
}

void HighPassFilter::apply(const myo::EmgSample& in, EmgChannels& out) {
  if (!m_enabled) {
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = in[c];
    return;
  }
  if (!m_primed) {
    for (std::size_t c = 0; c < out.size(); ++c) {
      m_previousIn[c] = in[c];
      m_previousOut[c] = 0.0;
    }
    m_primed = true;
  }
  for (std::size_t c = 0; c < out.size(); ++c) {
    const double x = in[c];
    const double y = m_alpha * (m_previousOut[c] + x - m_previousIn[c]);
    m_previousIn[c] = x;
    m_previousOut[c] = y;
    out[c] = y;
  }
}

}  // namespace acrl
