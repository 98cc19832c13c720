#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/device/myo_protocol.h"

namespace acrl {

/// The header of a raw-EMG log (core/emg/raw_emg_file.h): what the armband was set to when the
/// recording started. It names no participant.
struct RawEmgHeader {
  std::string emgMode;      ///< "raw" or "filtered"
  std::string firmware;     ///< e.g. "1.5.1970", may be empty
  int batteryPercent = -1;  ///< 0..100, -1 unknown
  std::string startedUtc;   ///< ISO 8601, may be empty
  double sampleRateHz = 200.0;
};

/// A recording of EMG read from a file: the samples in order, their positions on the sampling
/// timeline, and the cue labels where the format has them.
struct EmgRecording {
  std::string source;   ///< the file it was read from
  std::string format;   ///< "myo-readings" or "raw" (emgFileFormatName of its reader)
  RawEmgHeader header;  ///< for myo-readings files: the defaults, emgMode "raw"
  std::vector<myo::EmgSample> samples;
  /// sampleIndices[i] is the timeline position of samples[i] (time_s = index / sampleRateHz);
  /// strictly increasing, with jumps where samples were lost.
  std::vector<std::int64_t> sampleIndices;
  /// One cue label per sample (0 = rest), or empty if the format has none.
  std::vector<int> labels;

  double sampleRateHz() const { return header.sampleRateHz; }
  /// Timeline positions the recording spans, lost samples included: last index + 1, or 0.
  std::int64_t spanSamples() const { return sampleIndices.empty() ? 0 : sampleIndices.back() + 1; }
  /// Samples lost inside the recording (positions in the span with no sample).
  std::int64_t missingSamples() const {
    return spanSamples() - static_cast<std::int64_t>(samples.size());
  }
};

/// A recording file whose content is malformed; what() names the file and, where it applies,
/// the line (1-based). Files that cannot be opened throw acrl::FileError instead.
class EmgFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace acrl
