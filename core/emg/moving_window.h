#pragma once

#include <vector>

#include "core/emg/high_pass_filter.h"

namespace acrl {

/// How the moving window rectifies and averages.
enum class EmgWindowStatistic {
  kMav,  ///< mean absolute value: mean of |x|
  kRms,  ///< root mean square: sqrt(mean of x²)
};

/// Stages 2 and 3: rectification and a moving window over the last `lengthSamples` samples of
/// each channel. Running sums make it O(1) per sample; they are re-summed exactly once per
/// window length, so rounding cannot drift over a long session. Until the window has filled,
/// the statistic is over the samples seen so far. Allocates only in the constructor.
class MovingWindow {
 public:
  /// Throws std::invalid_argument if lengthSamples < 1.
  MovingWindow(EmgWindowStatistic statistic, int lengthSamples);

  /// Adds one sample of every channel and writes the window's statistic to `out`.
  void push(const EmgChannels& in, EmgChannels& out);
  void reset();
  int length() const { return m_length; }
  /// Samples in the window now (length() once it has filled).
  int filled() const { return m_filled; }

 private:
  EmgWindowStatistic m_statistic;
  int m_length;
  std::vector<EmgChannels> m_ring;  // the rectified samples (|x| or x²)
  EmgChannels m_sum{};
  int m_next = 0;
  int m_filled = 0;
};

}  // namespace acrl
