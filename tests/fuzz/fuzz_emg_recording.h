#pragma once

// The properties every EMG recording a reader returns must have (core/emg/emg_recording.h).
#include <cmath>
#include <cstdint>

#include "core/emg/emg_recording.h"
#include "core/emg/raw_emg_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace acrl::fuzz {

inline void checkRecording(const EmgRecording& rec) {
  require(rec.sampleIndices.size() == rec.samples.size());
  require(rec.labels.empty() || rec.labels.size() == rec.samples.size());
  require(!rec.samples.empty());
  require(rec.sampleRateHz() > 0.0 && std::isfinite(rec.sampleRateHz()));
  // strictly increasing positions, and no gap longer than the readers' bound (with room for
  // rounding): the span, and any buffer sized by it, grows with the file, not with its numbers
  const double maxGap = 2.0 * kMaxRawEmgGapS * rec.sampleRateHz() + 2.0;
  std::int64_t previous = -1;
  for (const std::int64_t index : rec.sampleIndices) {
    require(index > previous);
    require(static_cast<double>(index - previous) <= maxGap);
    previous = index;
  }
  require(rec.missingSamples() >= 0);
}

}  // namespace acrl::fuzz
