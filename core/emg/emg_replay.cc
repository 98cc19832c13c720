#include "core/emg/emg_replay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {

EmgReplay::EmgReplay(const EmgRecording& recording, EmgPipeline& pipeline, std::int64_t startIndex,
                     bool loop)
    : m_recording(recording),
      m_pipeline(pipeline),
      m_startIndex(startIndex),
      m_length(recording.spanSamples() - startIndex),
      m_loop(loop) {
  if (startIndex < 0 || startIndex >= recording.spanSamples())
    throw std::invalid_argument("replay start " + std::to_string(startIndex) +
                                " is outside the recording's " +
                                std::to_string(recording.spanSamples()) + " samples");
  const auto& idx = recording.sampleIndices;
  m_firstSample =
      static_cast<std::size_t>(std::lower_bound(idx.begin(), idx.end(), startIndex) - idx.begin());
  for (std::size_t i = 0; i < m_firstSample; ++i) m_pipeline.push(recording.samples[i]);
  m_next = m_firstSample;
}

std::int64_t EmgReplay::positionsDue(double elapsedS) const {
  if (!(elapsedS >= 0.0)) return 0;
  // a tolerance so that k / rate seconds counts sample k despite rounding
  return static_cast<std::int64_t>(std::floor(elapsedS * m_recording.sampleRateHz() + 1e-9)) + 1;
}

double EmgReplay::advanceTo(std::int64_t endPosition) {
  if (!m_loop) endPosition = std::min(endPosition, m_length);
  const auto& idx = m_recording.sampleIndices;
  const std::size_t count = idx.size();
  while (m_position < endPosition) {
    // the next sample's position in this lap; a lap ends after m_length positions
    if (m_next < count) {
      const std::int64_t samplePosition = m_lapBase + (idx[m_next] - m_startIndex);
      if (samplePosition >= endPosition) break;
      m_pipeline.push(m_recording.samples[m_next]);
      ++m_next;
      m_position = samplePosition + 1;
      continue;
    }
    // past the last sample: the rest of the lap is a gap up to its end
    const std::int64_t lapEnd = m_lapBase + m_length;
    if (endPosition < lapEnd || !m_loop) break;
    m_position = lapEnd;
    m_lapBase = lapEnd;
    m_next = m_firstSample;
  }
  m_position = std::max(m_position, endPosition);
  return m_pipeline.value();
}

}  // namespace acrl
