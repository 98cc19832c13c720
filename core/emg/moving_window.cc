#include "core/emg/moving_window.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {

MovingWindow::MovingWindow(EmgWindowStatistic statistic, int lengthSamples)
    : m_statistic(statistic), m_length(lengthSamples) {
  if (lengthSamples < 1) throw std::invalid_argument("the EMG window must hold at least 1 sample");
  m_ring.assign(static_cast<std::size_t>(lengthSamples), EmgChannels{});
}

void MovingWindow::reset() {
  m_sum = {};
  m_next = 0;
  m_filled = 0;
}

void MovingWindow::push(const EmgChannels& in, EmgChannels& out) {
  EmgChannels& slot = m_ring[static_cast<std::size_t>(m_next)];
  for (std::size_t c = 0; c < in.size(); ++c) {
    const double rectified =
        m_statistic == EmgWindowStatistic::kMav ? std::abs(in[c]) : in[c] * in[c];
    if (m_filled == m_length) m_sum[c] -= slot[c];
    slot[c] = rectified;
    m_sum[c] += rectified;
  }
  if (m_filled < m_length) ++m_filled;
  if (++m_next == m_length) {
    m_next = 0;
    // exact re-sum once per window: O(1) per sample on average, and no drift
    m_sum = {};
    for (const EmgChannels& s : m_ring)
      for (std::size_t c = 0; c < s.size(); ++c) m_sum[c] += s[c];
  }
  const double n = m_filled;
  for (std::size_t c = 0; c < out.size(); ++c) {
    const double mean = std::max(0.0, m_sum[c]) / n;
    out[c] = m_statistic == EmgWindowStatistic::kMav ? mean : std::sqrt(mean);
  }
}

}  // namespace acrl
