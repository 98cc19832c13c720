#include "core/emg/recorded_emg_control.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace acrl {

EmgStepClock::EmgStepClock(double stepMs, double sampleRateHz)
    : m_stepS(stepMs / 1000.0), m_samplesPerStep(stepMs * sampleRateHz / 1000.0) {
  if (!(stepMs > 0.0) || !(sampleRateHz > 0.0))
    throw std::invalid_argument("the step and the sample rate must be positive");
}

std::int64_t EmgStepClock::endPosition(std::int64_t step) const {
  // the tolerance keeps 6.000000001 from becoming 7
  return static_cast<std::int64_t>(
      std::ceil(static_cast<double>(step + 1) * m_samplesPerStep - 1e-9));
}

std::int64_t EmgStepClock::stepsIn(std::int64_t positions) const {
  std::int64_t steps = static_cast<std::int64_t>(
      std::floor(static_cast<double>(positions) / m_samplesPerStep + 1e-9));
  while (steps > 0 && endPosition(steps - 1) > positions) --steps;
  return steps;
}

std::string recordedControlName(const EmgRecording& recording) {
  return "file:" + std::filesystem::path(recording.source).filename().string();
}

RecordedEmgControl::RecordedEmgControl(const EmgRecording& recording,
                                       const EmgPipelineConfig& config,
                                       const EmgCalibration& calibration, std::int64_t startIndex,
                                       bool loop)
    : m_pipeline(config, calibration),
      m_replay(recording, m_pipeline, startIndex, loop),
      m_clock(config.stepMs, recording.sampleRateHz()),
      m_name(recordedControlName(recording)) {}

std::optional<std::int64_t> RecordedEmgControl::length() const {
  if (m_replay.loops()) return std::nullopt;
  return m_clock.stepsIn(m_replay.lengthPositions());
}

double RecordedEmgControl::signal(std::int64_t step) {
  if (step == m_lastStep) return m_lastValue;
  if (step < m_lastStep)
    throw std::logic_error("RecordedEmgControl: step " + std::to_string(step) + " after step " +
                           std::to_string(m_lastStep));
  if (const auto n = length(); n && step >= *n)
    throw std::out_of_range("the recording has " + std::to_string(*n) + " steps; step " +
                            std::to_string(step) + " asked for");
  m_lastValue = m_replay.advanceTo(m_clock.endPosition(step));
  m_lastStep = step;
  return m_lastValue;
}

std::vector<double> recordedControlSignal(const EmgRecording& recording,
                                          const EmgPipelineConfig& config,
                                          const EmgCalibration& calibration,
                                          std::int64_t startIndex,
                                          std::optional<std::int64_t> steps, bool loop) {
  RecordedEmgControl source(recording, config, calibration, startIndex, loop);
  const std::int64_t n = steps ? *steps : source.length().value_or(0);
  if (steps && !loop && *steps > *source.length())
    throw std::out_of_range("the recording holds " + std::to_string(*source.length()) + " steps; " +
                            std::to_string(*steps) + " asked for");
  std::vector<double> out(static_cast<std::size_t>(n));
  for (std::int64_t s = 0; s < n; ++s) out[static_cast<std::size_t>(s)] = source.signal(s);
  return out;
}

}  // namespace acrl
