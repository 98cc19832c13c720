#include "core/device/myo_protocol.h"

#include <cctype>
#include <cstdio>

namespace acrl::myo {
namespace {

std::uint16_t readU16(const std::uint8_t* p) {  // little-endian
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

ParseError wrongLength(const char* what, std::size_t expected, std::size_t got) {
  return ParseError{std::string(what) + ": expected " + std::to_string(expected) + " bytes, got " +
                    std::to_string(got)};
}

Bytes command(std::uint8_t id, std::initializer_list<std::uint8_t> payload) {
  Bytes bytes;
  bytes.reserve(2 + payload.size());
  bytes.push_back(id);
  bytes.push_back(static_cast<std::uint8_t>(payload.size()));
  for (std::uint8_t b : payload) bytes.push_back(b);
  return bytes;
}

}  // namespace

std::string uuid(std::uint16_t shortId) {
  char text[40];
  std::snprintf(text, sizeof text, "d506%04x-a904-deb9-4748-2c7f4a124842", shortId);
  return text;
}

// Command IDs from the armband's protocol header: set_mode 0x01, vibrate 0x03, set_sleep_mode
// 0x09, unlock 0x0a, user_action 0x0b. The second byte is the payload's length.
Bytes setMode(EmgMode emg, ImuMode imu, ClassifierMode classifier) {
  return command(0x01, {static_cast<std::uint8_t>(emg), static_cast<std::uint8_t>(imu),
                        static_cast<std::uint8_t>(classifier)});
}
Bytes setSleepMode(SleepMode mode) { return command(0x09, {static_cast<std::uint8_t>(mode)}); }
Bytes vibrateShort() { return command(0x03, {0x01}); }
Bytes unlockHold() { return command(0x0a, {0x02}); }
Bytes userAction() { return command(0x0b, {0x00}); }

Parsed<EmgPacket> parseEmgPacket(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kSize = kSamplesPerNotification * kEmgChannels;
  if (data == nullptr || size != kSize) return wrongLength("EMG notification", kSize, size);
  EmgPacket packet{};
  for (int s = 0; s < kSamplesPerNotification; ++s)
    for (int c = 0; c < kEmgChannels; ++c)
      packet.samples[s][c] = static_cast<std::int8_t>(data[s * kEmgChannels + c]);
  return packet;
}

std::string FirmwareVersion::text() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

Parsed<FirmwareVersion> parseFirmwareVersion(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size != 8) return wrongLength("firmware version", 8, size);
  return FirmwareVersion{readU16(data), readU16(data + 2), readU16(data + 4), readU16(data + 6)};
}

Parsed<ArmbandInfo> parseArmbandInfo(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size != 20) return wrongLength("armband info", 20, size);
  ArmbandInfo info;
  for (int i = 0; i < 6; ++i) info.serialNumber[i] = data[i];
  info.unlockPose = readU16(data + 6);
  info.activeClassifierType = data[8];
  info.activeClassifierIndex = data[9];
  info.hasCustomClassifier = data[10];
  info.streamIndicating = data[11];
  info.sku = data[12];
  // data[13..19] are reserved.
  if (info.sku > 2) return ParseError{"armband info: unknown SKU " + std::to_string(info.sku)};
  return info;
}

Parsed<int> parseBatteryLevel(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size != 1) return wrongLength("battery level", 1, size);
  if (data[0] > 100)
    return ParseError{"battery level: " + std::to_string(data[0]) + " % is above 100"};
  return static_cast<int>(data[0]);
}

std::optional<int> emgCharacteristicIndex(const std::string& uuidText) {
  std::string text;
  for (char ch : uuidText)
    if (ch != '{' && ch != '}')
      text += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (int i = 0; i < 4; ++i)
    if (text == uuid(kEmgCharacteristics[i])) return i;
  return std::nullopt;
}

}  // namespace acrl::myo
