#pragma once

#include "core/device/myo_protocol.h"
#include "core/emg/emg_calibration.h"
#include "core/emg/high_pass_filter.h"
#include "core/emg/moving_window.h"
#include "core/io/json.h"

namespace acrl {

/// Every setting of the EMG → control-signal pipeline and of its calibration. Recorded with a
/// run (toJson).
struct EmgPipelineConfig {
  double sampleRateHz = myo::kEmgSampleRateHz;
  /// Stage 1: first-order high-pass cut-off, Hz (0 = off). Surface EMG carries its power above
  /// about 20 Hz; below 15 Hz is mostly electrode offset and motion artefact.
  double highPassHz = 15.0;
  /// Stages 2–3: rectification and the moving window. 200 ms is the usual compromise between
  /// a steady amplitude estimate and lag for myoelectric control.
  EmgWindowStatistic statistic = EmgWindowStatistic::kMav;
  double windowMs = 200.0;
  /// Stage 4: how calibration weighs the channels.
  EmgReduction reduction = EmgReduction::kContrast;
  /// Stage 5: normalised values up to this read as rest (0), in [0, 1).
  double deadZone = 0.05;
  /// Stage 6: one control value per step of this length, ms.
  double stepMs = 30.0;

  /// Calibration: seconds dropped after each change of cue (and at the start), because the cue
  /// leads muscle onset by up to about 0.7 s (docs/design.md section 6, The EMG signal).
  double onsetSkipS = 0.7;
  /// Calibration without labels: the lower and upper percentiles taken as rest and flexion.
  double restPercentile = 10.0;
  double flexPercentile = 90.0;
  /// Calibration from cues: the least separation d accepted (EmgCalibration::separation, the
  /// level difference over the envelope's pooled robust SD). At d = 3.5 the midpoint between
  /// the levels lies 1.75 SD from each, so under 5 % of a normal envelope's samples fall on
  /// the wrong side. On the myo-readings recordings, 5 s rest then 5 s of the cued contraction
  /// gave d of 6.0 to 14.1 (contrast reduction; >= 4.1 with any reduction) in all 20
  /// calibrations of both participants, flexion (1.txt) and extension (2.txt); rest-only
  /// streams (0.txt) gave d <= 2.69 (<= 3.26 with any reduction) at all 402 offsets, 0.25 s
  /// apart (tests/emg/test_emg_recordings.cc).
  double minSeparation = 3.5;

  /// Samples in the moving window: round(windowMs · rate / 1000), at least 1.
  int windowSamples() const;
  /// Throws std::invalid_argument naming the first setting out of range.
  void validate() const;
  JsonValue toJson() const;
};

/// The streaming pipeline: one 200 Hz sample in, the latest control value in [0, 1] out.
///   1. high-pass (DC removal)  2. rectification  3. moving MAV/RMS window,
///   4. channel reduction and 5. normalisation with the calibration.
/// Stage 6, resampling to control steps, belongs to whoever reads the value (EmgReplay,
/// RecordedEmgControl, the live session): the control value of a step is value() after the
/// last sample before the step's end. The live Myo path, real-time replay and offline
/// processing all push samples through this one class.
///
/// push() allocates nothing. Not thread-safe: push and read from one thread.
class EmgPipeline {
 public:
  /// Throws std::invalid_argument for an invalid config.
  explicit EmgPipeline(const EmgPipelineConfig& config,
                       const EmgCalibration& calibration = EmgCalibration{});

  /// Runs stages 1–5 on one sample and returns the new control value, in [0, 1].
  double push(const myo::EmgSample& sample);

  /// The latest control value, in [0, 1] (0 before the first sample).
  double value() const { return m_value; }
  /// The latest reduced activation (stage 4 output, counts).
  double activation() const { return m_activation; }
  /// The latest per-channel window statistics (stage 3 output, counts).
  const EmgChannels& features() const { return m_features; }

  /// Replaces the calibration (stages 4–5) without disturbing the filters' state.
  void setCalibration(const EmgCalibration& calibration) { m_calibration = calibration; }
  const EmgCalibration& calibration() const { return m_calibration; }
  const EmgPipelineConfig& config() const { return m_config; }
  /// Forgets every sample pushed so far.
  void reset();

 private:
  EmgPipelineConfig m_config;
  EmgCalibration m_calibration;
  HighPassFilter m_highPass;
  MovingWindow m_window;
  EmgChannels m_filtered{};
  EmgChannels m_features{};
  double m_activation = 0.0;
  double m_value = 0.0;
};

}  // namespace acrl
