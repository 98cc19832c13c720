#pragma once

#include <cstdint>

#include "core/emg/emg_pipeline.h"
#include "core/emg/emg_recording.h"

namespace acrl {

/// Plays a recording through a pipeline in timeline order, as fast as asked (batch) or paced
/// by elapsed time (real time; the caller passes the clock in).
///
/// Positions count timeline samples from the start of the played part, which begins at
/// timeline index `startIndex`; the samples before it warm the pipeline up at construction.
/// A lost sample (a gap in the indices) is not invented: the pipeline's value holds through
/// the gap, as it would live. With `loop`, the played part repeats end to end without
/// resetting the pipeline.
///
/// The recording and the pipeline must outlive the replay. Advancing allocates nothing.
/// Not thread-safe.
class EmgReplay {
 public:
  /// Throws std::invalid_argument if startIndex is outside [0, span) of the recording.
  EmgReplay(const EmgRecording& recording, EmgPipeline& pipeline, std::int64_t startIndex = 0,
            bool loop = false);

  /// Pushes every sample at positions before `endPosition` not pushed yet and returns the
  /// pipeline's value. Without looping, positions past the end are clamped (see finished()).
  /// Positions never go back: an earlier endPosition pushes nothing.
  double advanceTo(std::int64_t endPosition);
  /// Real time: the positions due `elapsedS` seconds after the played part began, that is
  /// the samples with position / rate <= elapsedS (1 at 0 s, 201 at 1 s at 200 Hz).
  std::int64_t positionsDue(double elapsedS) const;
  /// advanceTo(positionsDue(elapsedS)).
  double advanceToTime(double elapsedS) { return advanceTo(positionsDue(elapsedS)); }

  /// Positions pushed so far.
  std::int64_t position() const { return m_position; }
  /// Positions in the played part (its span, lost samples included).
  std::int64_t lengthPositions() const { return m_length; }
  bool loops() const { return m_loop; }
  /// True once every position of a non-looping replay has been pushed.
  bool finished() const { return !m_loop && m_position >= m_length; }

 private:
  const EmgRecording& m_recording;
  EmgPipeline& m_pipeline;
  std::int64_t m_startIndex;
  std::size_t m_firstSample;  // first sample of the played part
  std::int64_t m_length;
  bool m_loop;
  std::int64_t m_position = 0;  // next position to push
  std::size_t m_next;           // next sample to push
  std::int64_t m_lapBase = 0;   // position of the current lap's first position
};

}  // namespace acrl
