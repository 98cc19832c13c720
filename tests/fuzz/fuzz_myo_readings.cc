// libFuzzer target for the myo-readings dataset's reader (parseMyoReadings,
// core/emg/myo_readings_file.h): `ch0,...,ch7,label` lines, no header.
#include "core/emg/myo_readings_file.h"
#include "tests/fuzz/fuzz_emg_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  acrl::EmgRecording rec;
  if (acrl::fuzz::accepts(
          [&] { rec = acrl::parseMyoReadings(acrl::fuzz::text(data, size), "fuzz.txt"); })) {
    acrl::fuzz::checkRecording(rec);
    // the format records no timing: the samples are numbered 0, 1, ... and each has its label
    acrl::fuzz::require(rec.labels.size() == rec.samples.size());
    for (std::size_t i = 0; i < rec.samples.size(); ++i) {
      acrl::fuzz::require(rec.sampleIndices[i] == static_cast<std::int64_t>(i));
      acrl::fuzz::require(rec.labels[i] >= 0);
    }
  }
  return 0;
}
