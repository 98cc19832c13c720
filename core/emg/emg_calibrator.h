#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/emg/emg_calibration.h"
#include "core/emg/emg_pipeline.h"
#include "core/emg/emg_recording.h"

namespace acrl {

/// Learns an EmgCalibration from samples taken at rest and at flexion: in the study window,
/// 5 s relaxed then 5 s flexed (repeatable); offline, the labelled start of a recording.
///
/// Samples go through the pipeline's stages 1–3 in the order given, as one stream; restart()
/// begins a new, separate stream. The first onsetSkipS seconds of a stream and after each
/// change of cue are dropped, since the cue leads muscle onset (and the window needs filling).
/// Levels are medians (or percentiles), so stray samples move them little.
///
/// Not thread-safe.
class EmgCalibrator {
 public:
  /// Throws std::invalid_argument for an invalid config.
  explicit EmgCalibrator(const EmgPipelineConfig& config);

  /// Adds one sample cued as flexion (`flex`) or rest.
  void add(const myo::EmgSample& sample, bool flex);
  /// Adds one sample without a cue (for fromPercentiles()); only the stream's start is dropped.
  void addUnlabelled(const myo::EmgSample& sample);
  /// Starts a new stream: the filters forget the previous samples.
  void restart();

  /// Calibration from the cued samples: weights by the config's reduction, rest and flex as
  /// the medians of the reduced activation, and their separation d = (flex - rest) / pooled
  /// robust SD (1.4826 MAD) of the reduced activation, the SD floored at 0.25 count. Falls
  /// back to the channel mean when the weights are degenerate (no channel stronger at
  /// flexion). Throws EmgCalibrationError if rest or flexion has no samples or flexion is not
  /// stronger than rest, and EmgSeparationError if d < the config's minSeparation.
  EmgCalibration fromLabels() const;
  /// Calibration from every sample added, cued or not: samples whose channel mean lies at or
  /// below the restPercentile are taken as rest, at or above the flexPercentile as flexion;
  /// weights from those, rest and flex the two percentiles of the reduced activation. Throws
  /// EmgCalibrationError if there are too few samples or no spread.
  EmgCalibration fromPercentiles() const;

  int restSamples() const { return static_cast<int>(m_rest.size()); }
  int flexSamples() const { return static_cast<int>(m_flex.size()); }

  /// Stage-4 weights for the reduction from rest and flexion features, normalised so their
  /// absolute values sum to 1; nullopt when degenerate. Exposed for the tests.
  static std::optional<EmgChannels> weightsFor(EmgReduction reduction,
                                               const std::vector<EmgChannels>& rest,
                                               const std::vector<EmgChannels>& flex);

 private:
  // kind: 0 rest, 1 flex, -1 unlabelled
  void addSample(const myo::EmgSample& sample, int kind);
  // weights and levels; the levels are the medians of rest and flexion, or the given quantiles
  // of every sample of the stream
  EmgCalibration finish(const std::vector<EmgChannels>& rest, const std::vector<EmgChannels>& flex,
                        const std::optional<std::pair<double, double>>& streamQuantiles,
                        const std::string& derivedFrom) const;

  EmgPipelineConfig m_config;
  EmgPipeline m_frontEnd;  // only its stage 1–3 features are used
  std::int64_t m_skipSamples;
  std::int64_t m_sinceChange = 0;
  int m_lastKind = -2;
  std::vector<EmgChannels> m_rest, m_flex, m_all;
};

}  // namespace acrl

namespace acrl {

/// Calibrates from the first `seconds` of a recording: from its labels where it has them
/// (0 = rest, any other = flexion; fromLabels()), else from percentiles (fromPercentiles()).
/// Throws EmgCalibrationError if the recording is shorter than `seconds` or calibration fails.
EmgCalibration calibrateFromRecording(const EmgRecording& recording,
                                      const EmgPipelineConfig& config, double seconds);

}  // namespace acrl
