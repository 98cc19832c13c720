#include "core/emg/myo_readings_file.h"

#include "core/emg/emg_text_parser.h"
#include "core/io/text_file.h"

namespace acrl {

EmgRecording parseMyoReadings(const std::string& text, const std::string& sourceName) {
  EmgTextParser in(text, sourceName);
  if (withoutByteOrderMark(text).find_first_not_of(" \t\r\n") == std::string_view::npos)
    in.failFile("empty file");
  EmgRecording rec;
  rec.source = sourceName;
  rec.format = "myo-readings";
  rec.header.emgMode = "raw";
  const std::size_t expected = text.size() / 20 + 1;
  rec.samples.reserve(expected);
  rec.sampleIndices.reserve(expected);
  rec.labels.reserve(expected);
  while (in.next()) {
    if (in.line().empty() && in.atEnd()) break;  // one blank line at the very end is tolerated
    in.split(myo::kEmgChannels + 1, "8 channels and a label");
    rec.samples.push_back(in.channels(0));
    rec.labels.push_back(static_cast<int>(in.integer(myo::kEmgChannels, 0, 1000, "label")));
    rec.sampleIndices.push_back(static_cast<std::int64_t>(rec.sampleIndices.size()));
  }
  return rec;
}

EmgRecording readMyoReadingsFile(const std::string& path) {
  return parseMyoReadings(readTextFile(path), path);
}

}  // namespace acrl
