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

/// The format of a recording's text: kRaw if it starts with the raw-EMG log's first line,
/// else kMyoReadings.
EmgFileFormat detectEmgFileFormat(const std::string& text);

/// Reads a recording in `format`, or in the format detectEmgFileFormat() finds if nullopt.
/// Throws acrl::FileError or EmgFileError (see the readers).
EmgRecording readEmgRecording(const std::string& path, std::optional<EmgFileFormat> format);

}  // namespace acrl
