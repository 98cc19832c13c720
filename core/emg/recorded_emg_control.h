#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/emg/emg_pipeline.h"
#include "core/emg/emg_recording.h"
#include "core/emg/emg_replay.h"
#include "core/signals/control_source.h"

namespace acrl {

/// Where one control step ends on the sample timeline (stage 6). Step s covers the samples
/// with time in [s·stepMs, (s+1)·stepMs); its control value is the pipeline's value after the
/// last of them, i.e. after positions [0, endPosition(s)). At 200 Hz and 30 ms that is after
/// samples 0..6s+5: exactly 6 samples per step.
class EmgStepClock {
 public:
  /// Throws std::invalid_argument unless both are positive.
  EmgStepClock(double stepMs, double sampleRateHz);
  /// ceil((s + 1)·stepMs·rate / 1000).
  std::int64_t endPosition(std::int64_t step) const;
  /// Whole steps that fit in `positions` samples.
  std::int64_t stepsIn(std::int64_t positions) const;
  /// Seconds at the end of step s: (s + 1)·stepMs / 1000.
  double endTimeS(std::int64_t step) const { return static_cast<double>(step + 1) * m_stepS; }

 private:
  double m_stepS;
  double m_samplesPerStep;
};

/// The control signal of a recorded participant: the recording replayed through the EMG
/// pipeline, one value per control step, as fast as the run asks. Before the played part
/// (from `startIndex`), the earlier samples warm the pipeline up, the way a live session's
/// calibration precedes its run. name() is "file:<file name>".
///
/// The recording must outlive the source. signal() allocates nothing. Not thread-safe.
class RecordedEmgControl final : public ControlSource {
 public:
  /// Throws std::invalid_argument for an invalid config or start.
  RecordedEmgControl(const EmgRecording& recording, const EmgPipelineConfig& config,
                     const EmgCalibration& calibration, std::int64_t startIndex = 0,
                     bool loop = false);

  /// The value at the end of `step`. Steps must not go back (repeating the last one is fine):
  /// std::logic_error otherwise; std::out_of_range past length().
  double signal(std::int64_t step) override;
  /// Whole steps in the played part, or nullopt when looping.
  std::optional<std::int64_t> length() const override;
  std::string name() const override { return m_name; }

  const EmgPipeline& pipeline() const { return m_pipeline; }

 private:
  EmgPipeline m_pipeline;
  EmgReplay m_replay;
  EmgStepClock m_clock;
  std::string m_name;
  std::int64_t m_lastStep = -1;
  double m_lastValue = 0.0;
};

/// "file:<file name of recording.source>".
std::string recordedControlName(const EmgRecording& recording);

/// The offline form: the control value of each step of a recording, from `startIndex` on:
/// every whole step of the played part, or exactly `steps` steps (looping the played part
/// when `loop`). Throws std::out_of_range if `steps` is more than the part holds and not
/// looping, std::invalid_argument for an invalid config.
std::vector<double> recordedControlSignal(const EmgRecording& recording,
                                          const EmgPipelineConfig& config,
                                          const EmgCalibration& calibration,
                                          std::int64_t startIndex = 0,
                                          std::optional<std::int64_t> steps = std::nullopt,
                                          bool loop = false);

}  // namespace acrl
