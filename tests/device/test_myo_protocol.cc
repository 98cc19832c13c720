// The Myo encoders and parsers against byte vectors written out by hand from the armband's
// protocol (little-endian multi-byte fields).
#include "core/device/myo_protocol.h"

#include <gtest/gtest.h>

#include <variant>

namespace acrl::myo {
namespace {

template <typename T>
T ok(const Parsed<T>& parsed) {  // by value: the argument is usually a temporary
  if (const auto* error = std::get_if<ParseError>(&parsed)) {
    ADD_FAILURE() << error->reason;
    return T{};
  }
  return std::get<T>(parsed);
}

template <typename T>
std::string errorOf(const Parsed<T>& parsed) {
  const auto* error = std::get_if<ParseError>(&parsed);
  return error ? error->reason : std::string("(accepted)");
}

TEST(MyoUuid, FillsTheShortIdIntoTheBaseUuid) {
  EXPECT_EQ(uuid(kControlService), "d5060001-a904-deb9-4748-2c7f4a124842");
  EXPECT_EQ(uuid(kCommandCharacteristic), "d5060401-a904-deb9-4748-2c7f4a124842");
  EXPECT_EQ(uuid(kEmgCharacteristics[3]), "d5060405-a904-deb9-4748-2c7f4a124842");
}

TEST(MyoUuid, EmgCharacteristicIndexAcceptsQtTextForms) {
  EXPECT_EQ(emgCharacteristicIndex("d5060105-a904-deb9-4748-2c7f4a124842"), 0);
  EXPECT_EQ(emgCharacteristicIndex("{D5060305-A904-DEB9-4748-2C7F4A124842}"), 2);
  EXPECT_EQ(emgCharacteristicIndex("d5060401-a904-deb9-4748-2c7f4a124842"), std::nullopt);
  EXPECT_EQ(emgCharacteristicIndex(""), std::nullopt);
}

TEST(MyoCommands, EncodeTheDocumentedBytes) {
  EXPECT_EQ(setMode(EmgMode::kRaw), (Bytes{0x01, 0x03, 0x03, 0x00, 0x00}));
  EXPECT_EQ(setMode(EmgMode::kFiltered), (Bytes{0x01, 0x03, 0x02, 0x00, 0x00}));
  EXPECT_EQ(setMode(EmgMode::kNone), (Bytes{0x01, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(setMode(EmgMode::kRaw, ImuMode::kData, ClassifierMode::kEnabled),
            (Bytes{0x01, 0x03, 0x03, 0x01, 0x01}));
  EXPECT_EQ(setSleepMode(SleepMode::kNeverSleep), (Bytes{0x09, 0x01, 0x01}));
  EXPECT_EQ(setSleepMode(SleepMode::kNormal), (Bytes{0x09, 0x01, 0x00}));
  EXPECT_EQ(vibrateShort(), (Bytes{0x03, 0x01, 0x01}));
  EXPECT_EQ(unlockHold(), (Bytes{0x0a, 0x01, 0x02}));
  EXPECT_EQ(userAction(), (Bytes{0x0b, 0x01, 0x00}));
}

TEST(MyoEmgPacket, SplitsSixteenBytesIntoTwoSignedSamples) {
  const Bytes bytes = {0x00, 0x01, 0x7f, 0x80, 0xff, 0xfe, 0x10, 0xf0,   // sample 0
                       0x05, 0xfb, 0x00, 0x00, 0x81, 0x7e, 0x02, 0x03};  // sample 1
  const EmgPacket packet = ok(parseEmgPacket(bytes));
  EXPECT_EQ(packet.samples[0], (EmgSample{0, 1, 127, -128, -1, -2, 16, -16}));
  EXPECT_EQ(packet.samples[1], (EmgSample{5, -5, 0, 0, -127, 126, 2, 3}));
}

TEST(MyoEmgPacket, RejectsEveryOtherLength) {
  for (std::size_t n : {0u, 1u, 8u, 15u, 17u, 20u, 32u}) {
    const Bytes bytes(n, 0x11);
    EXPECT_NE(errorOf(parseEmgPacket(bytes)).find("expected 16 bytes"), std::string::npos) << n;
  }
  EXPECT_NE(errorOf(parseEmgPacket(nullptr, 16)), "(accepted)");
}

TEST(MyoFirmware, ReadsFourLittleEndianU16) {
  // 1.5.1970, hardware revision 2: 1970 = 0x07b2.
  const FirmwareVersion v =
      ok(parseFirmwareVersion(Bytes{0x01, 0x00, 0x05, 0x00, 0xb2, 0x07, 0x02, 0x00}));
  EXPECT_EQ(v.major, 1);
  EXPECT_EQ(v.minor, 5);
  EXPECT_EQ(v.patch, 1970);
  EXPECT_EQ(v.hardwareRevision, 2);
  EXPECT_EQ(v.text(), "1.5.1970");
  EXPECT_NE(errorOf(parseFirmwareVersion(Bytes{0x01, 0x00, 0x05})), "(accepted)");
  EXPECT_NE(errorOf(parseFirmwareVersion(Bytes(9, 0))), "(accepted)");
}

TEST(MyoInfo, ReadsTheTwentyByteBlock) {
  const Bytes bytes = {0x11, 0x22, 0x33, 0x44, 0x55, 0x66,  // serial
                       0x0e, 0x01,                          // unlock pose 0x010e
                       0x01, 0x02, 0x01, 0x00, 0x02,  // classifier type, index, custom, stream, sku
                       0,    0,    0,    0,    0,    0,    0};  // reserved
  const ArmbandInfo info = ok(parseArmbandInfo(bytes));
  EXPECT_EQ(info.serialNumber, (std::array<std::uint8_t, 6>{0x11, 0x22, 0x33, 0x44, 0x55, 0x66}));
  EXPECT_EQ(info.unlockPose, 0x010e);
  EXPECT_EQ(info.activeClassifierType, 1);
  EXPECT_EQ(info.activeClassifierIndex, 2);
  EXPECT_EQ(info.hasCustomClassifier, 1);
  EXPECT_EQ(info.streamIndicating, 0);
  EXPECT_EQ(info.sku, 2);
}

TEST(MyoInfo, RejectsShortBlocksAndUnknownSku) {
  EXPECT_NE(errorOf(parseArmbandInfo(Bytes(19, 0))).find("expected 20 bytes"), std::string::npos);
  Bytes bytes(20, 0);
  bytes[12] = 7;
  EXPECT_NE(errorOf(parseArmbandInfo(bytes)).find("SKU"), std::string::npos);
}

TEST(MyoBattery, ReadsOnePercentByte) {
  EXPECT_EQ(ok(parseBatteryLevel(Bytes{87})), 87);
  EXPECT_EQ(ok(parseBatteryLevel(Bytes{100})), 100);
  EXPECT_NE(errorOf(parseBatteryLevel(Bytes{101})), "(accepted)");
  EXPECT_NE(errorOf(parseBatteryLevel(Bytes{})), "(accepted)");
  EXPECT_NE(errorOf(parseBatteryLevel(Bytes{50, 0})), "(accepted)");
}

}  // namespace
}  // namespace acrl::myo
