#include "core/emg/emg_recording_reader.h"

#include "core/emg/myo_readings_file.h"
#include "core/emg/raw_emg_file.h"

namespace acrl {

std::optional<EmgFileFormat> parseEmgFileFormat(const std::string& name) {
  if (name == "myo-readings") return EmgFileFormat::kMyoReadings;
  if (name == "raw") return EmgFileFormat::kRaw;
  return std::nullopt;
}

std::string emgFileFormatName(EmgFileFormat format) {
  return format == EmgFileFormat::kRaw ? "raw" : "myo-readings";
}

EmgRecording readEmgRecording(const std::string& path, EmgFileFormat format) {
  return format == EmgFileFormat::kRaw ? readRawEmgFile(path) : readMyoReadingsFile(path);
}

}  // namespace acrl
