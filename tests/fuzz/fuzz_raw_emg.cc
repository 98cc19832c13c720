// libFuzzer target for the application's raw-EMG log reader (parseRawEmg,
// core/emg/raw_emg_file.h), and for the format detection that sends a file to it.
#include "core/emg/emg_recording_reader.h"
#include "core/emg/myo_readings_file.h"
#include "core/emg/raw_emg_file.h"
#include "tests/fuzz/fuzz_emg_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acrl::fuzz::text(data, size);
  acrl::EmgRecording rec;
  if (acrl::fuzz::accepts([&] { rec = acrl::parseRawEmg(text, "fuzz.emg.csv"); })) {
    acrl::fuzz::checkRecording(rec);
    acrl::fuzz::require(rec.labels.empty() && rec.format == "raw");
  }
  if (acrl::detectEmgFileFormat(text) == acrl::EmgFileFormat::kMyoReadings &&
      acrl::fuzz::accepts([&] { rec = acrl::parseMyoReadings(text, "fuzz.txt"); }))
    acrl::fuzz::checkRecording(rec);
  return 0;
}
