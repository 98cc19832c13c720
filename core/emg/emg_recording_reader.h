#pragma once

#include <optional>
#include <string>

#include "core/emg/emg_recording.h"

namespace acrl {

/// The recording file formats the EMG tools read.
enum class EmgFileFormat { kMyoReadings, kRaw };

/// "myo-readings" or "raw"; nullopt for anything else.
std::optional<EmgFileFormat> parseEmgFileFormat(const std::string& name);
std::string emgFileFormatName(EmgFileFormat format);

/// Reads a recording in `format`. Throws acrl::FileError or EmgFileError (see the readers).
EmgRecording readEmgRecording(const std::string& path, EmgFileFormat format);

}  // namespace acrl
