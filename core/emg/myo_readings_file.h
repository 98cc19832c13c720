#pragma once

// The myo-readings-dataset's text format (tests/data/myo-readings/README.md): one line per
// sample, `ch0,...,ch7,label`, signed 8-bit EMG at 200 Hz, no header, the last line with or
// without a line end. Label 0 is rest; any other label is a movement cue.

#include <string>

#include "core/emg/emg_recording.h"

namespace acrl {

/// Parses myo-readings text; `sourceName` names it in errors. The samples are numbered 0, 1, ...
/// at 200 Hz (the format records no timing). Throws EmgFileError naming the line for a line
/// without nine fields, a channel outside -128..127, a negative or non-integer label, and for
/// an empty text.
EmgRecording parseMyoReadings(const std::string& text, const std::string& sourceName);
/// Reads and parses a myo-readings file. Throws acrl::FileError if it cannot be read, and
/// EmgFileError.
EmgRecording readMyoReadingsFile(const std::string& path);

}  // namespace acrl
