#pragma once

// The Thalmic Myo armband's Bluetooth LE protocol: the GATT UUIDs, the command encoders and the
// parsers of what the armband sends. Pure C++: no I/O, no Qt.
//
// Every multi-byte field is little-endian (whatever myohw.h's comments say). The parsers check
// lengths before reading and return an error instead of a value for anything malformed.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace acrl::myo {

using Bytes = std::vector<std::uint8_t>;

// ---- GATT layout ------------------------------------------------------------------------------

/// The armband's 128-bit UUIDs are all d506XXXX-a904-deb9-4748-2c7f4a124842; XXXX is the short
/// ID. Returns the UUID in its canonical lower-case text form.
std::string uuid(std::uint16_t shortId);

inline constexpr std::uint16_t kControlService = 0x0001;
inline constexpr std::uint16_t kInfoCharacteristic = 0x0101;      // read
inline constexpr std::uint16_t kFirmwareCharacteristic = 0x0201;  // read
inline constexpr std::uint16_t kCommandCharacteristic = 0x0401;   // write
inline constexpr std::uint16_t kEmgService = 0x0005;
/// EmgData0..3 (notify). Each carries every fourth notification; all four give 200 Hz.
inline constexpr std::array<std::uint16_t, 4> kEmgCharacteristics = {0x0105, 0x0205, 0x0305,
                                                                     0x0405};
/// The standard battery service and level characteristic (16-bit SIG UUIDs).
inline constexpr std::uint16_t kBatteryService = 0x180F;
inline constexpr std::uint16_t kBatteryLevelCharacteristic = 0x2A19;
/// The Client Characteristic Configuration descriptor, and the values that switch
/// notifications on and off.
inline constexpr std::uint16_t kClientConfigDescriptor = 0x2902;
inline const Bytes kNotificationsOn = {0x01, 0x00};
inline const Bytes kNotificationsOff = {0x00, 0x00};

// ---- Commands (written to the command characteristic) -----------------------------------------

enum class EmgMode : std::uint8_t { kNone = 0x00, kFiltered = 0x02, kRaw = 0x03 };
enum class ImuMode : std::uint8_t {
  kNone = 0x00,
  kData = 0x01,
  kEvents = 0x02,
  kAll = 0x03,
  kRaw = 0x04
};
enum class ClassifierMode : std::uint8_t { kDisabled = 0x00, kEnabled = 0x01 };
enum class SleepMode : std::uint8_t { kNormal = 0x00, kNeverSleep = 0x01 };

/// set_mode: 01 03 emg imu classifier.
Bytes setMode(EmgMode emg, ImuMode imu = ImuMode::kNone,
              ClassifierMode classifier = ClassifierMode::kDisabled);
/// set_sleep_mode: 09 01 mode. Send kNeverSleep before set_mode, or the armband drops the link
/// after about 30 s.
Bytes setSleepMode(SleepMode mode);
/// vibrate, short: 03 01 01.
Bytes vibrateShort();
/// unlock, hold: 0a 01 02.
Bytes unlockHold();
/// user_action, single: 0b 01 00.
Bytes userAction();

// ---- Parsers ----------------------------------------------------------------------------------

/// Why a parser rejected its input.
struct ParseError {
  std::string reason;
};

template <typename T>
using Parsed = std::variant<T, ParseError>;

inline constexpr int kEmgChannels = 8;
inline constexpr int kSamplesPerNotification = 2;
inline constexpr double kEmgSampleRateHz = 200.0;

/// One EMG sample: the eight channels' signed 8-bit readings.
using EmgSample = std::array<std::int8_t, kEmgChannels>;

/// One EmgData notification: two consecutive samples, 5 ms apart (exactly 16 bytes).
struct EmgPacket {
  std::array<EmgSample, kSamplesPerNotification> samples;
};
Parsed<EmgPacket> parseEmgPacket(const std::uint8_t* data, std::size_t size);

/// The firmware characteristic: four u16 (exactly 8 bytes).
struct FirmwareVersion {
  std::uint16_t major = 0, minor = 0, patch = 0, hardwareRevision = 0;
  /// "major.minor.patch", e.g. "1.5.1970".
  std::string text() const;
};
Parsed<FirmwareVersion> parseFirmwareVersion(const std::uint8_t* data, std::size_t size);

/// The info characteristic (exactly 20 bytes): serial number, unlock pose, active classifier
/// type and index, whether a custom classifier is present, stream indicator, SKU and reserved.
struct ArmbandInfo {
  std::array<std::uint8_t, 6> serialNumber{};
  std::uint16_t unlockPose = 0;
  std::uint8_t activeClassifierType = 0;
  std::uint8_t activeClassifierIndex = 0;
  std::uint8_t hasCustomClassifier = 0;
  std::uint8_t streamIndicating = 0;
  std::uint8_t sku = 0;  ///< 0 unknown, 1 black, 2 white
};
Parsed<ArmbandInfo> parseArmbandInfo(const std::uint8_t* data, std::size_t size);

/// The battery level characteristic: one byte, 0..100 %.
Parsed<int> parseBatteryLevel(const std::uint8_t* data, std::size_t size);

inline Parsed<EmgPacket> parseEmgPacket(const Bytes& b) {
  return parseEmgPacket(b.data(), b.size());
}
inline Parsed<FirmwareVersion> parseFirmwareVersion(const Bytes& b) {
  return parseFirmwareVersion(b.data(), b.size());
}
inline Parsed<ArmbandInfo> parseArmbandInfo(const Bytes& b) {
  return parseArmbandInfo(b.data(), b.size());
}
inline Parsed<int> parseBatteryLevel(const Bytes& b) {
  return parseBatteryLevel(b.data(), b.size());
}

/// Which EmgData characteristic (0..3) a UUID names, or nullopt for any other UUID. Accepts
/// upper or lower case, with or without braces.
std::optional<int> emgCharacteristicIndex(const std::string& uuidText);

}  // namespace acrl::myo
