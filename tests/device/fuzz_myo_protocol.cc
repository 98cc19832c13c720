// libFuzzer target for the Myo parsers and the sample timeline.
//
// The first input byte picks what to exercise; the rest is what the armband would have sent.
// Besides the sanitizers' checks, every accepted input must satisfy the parser's contract:
// the documented length, and values that reproduce the bytes they came from.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <string>
#include <variant>
#include <vector>

#include "core/device/emg_timeline.h"
#include "core/device/myo_protocol.h"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

void fuzzEmgPacket(const std::uint8_t* data, std::size_t size) {
  const auto parsed = acrl::myo::parseEmgPacket(data, size);
  if (const auto* packet = std::get_if<acrl::myo::EmgPacket>(&parsed)) {
    require(size == 16);
    for (int s = 0; s < 2; ++s)
      for (int c = 0; c < 8; ++c)
        require(static_cast<std::uint8_t>(packet->samples[s][c]) == data[s * 8 + c]);
  }
}

void fuzzFirmware(const std::uint8_t* data, std::size_t size) {
  const auto parsed = acrl::myo::parseFirmwareVersion(data, size);
  if (const auto* v = std::get_if<acrl::myo::FirmwareVersion>(&parsed)) {
    require(size == 8);
    require(v->major == (data[0] | data[1] << 8) &&
            v->hardwareRevision == (data[6] | data[7] << 8));
    require(!v->text().empty());
  }
}

void fuzzInfo(const std::uint8_t* data, std::size_t size) {
  const auto parsed = acrl::myo::parseArmbandInfo(data, size);
  if (const auto* info = std::get_if<acrl::myo::ArmbandInfo>(&parsed)) {
    require(size == 20 && info->sku <= 2 && info->unlockPose == (data[6] | data[7] << 8));
  }
}

void fuzzBattery(const std::uint8_t* data, std::size_t size) {
  const auto parsed = acrl::myo::parseBatteryLevel(data, size);
  if (const int* level = std::get_if<int>(&parsed))
    require(size == 1 && *level >= 0 && *level <= 100);
}

void fuzzUuidText(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto index = acrl::myo::emgCharacteristicIndex(text))
    require(*index >= 0 && *index < 4);
}

// Records of (characteristic byte, arrival step in ms, 16 bytes of EMG).
void fuzzTimeline(const std::uint8_t* data, std::size_t size) {
  acrl::myo::EmgTimeline timeline;
  std::vector<acrl::myo::TimedSample> out;
  double arrivalS = 0.0;
  std::int64_t lastIndex = -1;
  constexpr std::size_t kRecord = 18;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const int characteristic = data[at] & 0x03;
    if (data[at] & 0x80) timeline.markInterruption();
    arrivalS += data[at + 1] * 1e-3;
    const auto parsed = acrl::myo::parseEmgPacket(data + at + 2, 16);
    require(std::holds_alternative<acrl::myo::EmgPacket>(parsed));
    out.clear();
    timeline.add(characteristic, std::get<acrl::myo::EmgPacket>(parsed), arrivalS, out);
    require(out.size() == 2);
    for (const auto& sample : out) {
      require(sample.index > lastIndex);  // indices only ever increase
      lastIndex = sample.index;
    }
  }
  require(timeline.samplesReceived() + timeline.samplesMissing() == lastIndex + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // the first byte picks the parser: every parser sees every kind of input
  using Target = void (*)(const std::uint8_t*, std::size_t);
  static constexpr Target kTargets[] = {fuzzEmgPacket, fuzzFirmware, fuzzInfo,
                                        fuzzBattery,   fuzzUuidText, fuzzTimeline};
  kTargets[data[0] % std::size(kTargets)](data + 1, size - 1);
  return 0;
}
