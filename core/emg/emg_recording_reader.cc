#include "core/emg/emg_recording_reader.h"

#include "core/emg/myo_readings_file.h"
#include "core/emg/raw_emg_file.h"
#include "core/io/text_file.h"

namespace acrl {

std::optional<EmgFileFormat> parseEmgFileFormat(const std::string& name) {
  if (name == "myo-readings") return EmgFileFormat::kMyoReadings;
  if (name == "raw") return EmgFileFormat::kRaw;
  return std::nullopt;
}

std::string emgFileFormatName(EmgFileFormat format) {
  return format == EmgFileFormat::kRaw ? "raw" : "myo-readings";
}

EmgFileFormat detectEmgFileFormat(const std::string& text) {
  // a byte-order mark before the magic line is still a raw log (parseRawEmg() skips it too)
  return withoutByteOrderMark(text).substr(0, 14) == "# acrl raw-emg" ? EmgFileFormat::kRaw
                                                                      : EmgFileFormat::kMyoReadings;
}

EmgRecording readEmgRecording(const std::string& path, std::optional<EmgFileFormat> format) {
  const std::string text = readTextFile(path);
  if (!format) format = detectEmgFileFormat(text);
  return *format == EmgFileFormat::kRaw ? parseRawEmg(text, path) : parseMyoReadings(text, path);
}

}  // namespace acrl
