#include "core/emg/myo_readings_file.h"

#include <gtest/gtest.h>

#include "tests/emg/emg_test_support.h"

#include <string>

#include "core/emg/emg_recording_reader.h"
#include "core/emg/raw_emg_file.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

std::string parseError(const std::string& text) {
  return test::emgFileErrorOf([&] { parseMyoReadings(text, "1.txt"); });
}

TEST(MyoReadingsFile, ParsesChannelsLabelsAndNumbersTheSamples) {
  const EmgRecording rec =
      parseMyoReadings("-4,-2,0,-5,-2,-2,-1,2,0\n127,-128,0,0,0,0,0,9,1", "1.txt");
  ASSERT_EQ(rec.samples.size(), 2u);
  EXPECT_EQ(rec.samples[0][0], -4);
  EXPECT_EQ(rec.samples[0][7], 2);
  EXPECT_EQ(rec.samples[1][0], 127);
  EXPECT_EQ(rec.samples[1][1], -128);
  EXPECT_EQ(rec.labels, (std::vector<int>{0, 1}));
  EXPECT_EQ(rec.sampleIndices, (std::vector<std::int64_t>{0, 1}));
  EXPECT_DOUBLE_EQ(rec.sampleRateHz(), 200.0);
}

TEST(MyoReadingsFile, TrailingNewlineAndCrlfAreAccepted) {
  EXPECT_EQ(parseMyoReadings("1,2,3,4,5,6,7,8,0\r\n1,2,3,4,5,6,7,8,0\r\n", "1.txt").samples.size(),
            2u);
}

TEST(MyoReadingsFile, WrongChannelCountNamesTheLine) {
  const std::string e = parseError("1,2,3,4,5,6,7,8,0\n1,2,3,4,5,6,7,0\n");
  EXPECT_NE(e.find("1.txt line 2: expected 9 fields"), std::string::npos) << e;
  EXPECT_NE(e.find("found 8"), std::string::npos) << e;
}

TEST(MyoReadingsFile, OutOfRangeValueNamesTheLine) {
  const std::string e = parseError("1,2,3,4,5,6,7,8,0\n1,2,3,-129,5,6,7,8,0\n");
  EXPECT_NE(e.find("1.txt line 2, column 7: ch3 -129 is out of range -128..127"), std::string::npos)
      << e;
}

TEST(MyoReadingsFile, MalformedNumberNamesTheLine) {
  const std::string e = parseError("1,2,3,4,5,6,7,8,0\n1,2,3,4,5,6,7,8,0\n1,2,3,4.5,5,6,7,8,0\n");
  EXPECT_NE(e.find("1.txt line 3, column 7: ch3 \"4.5\" is not an integer"), std::string::npos)
      << e;
}

TEST(MyoReadingsFile, NegativeLabelNamesTheLine) {
  EXPECT_NE(parseError("1,2,3,4,5,6,7,8,-1\n").find("1.txt line 1, column 17: label"),
            std::string::npos);
}

TEST(MyoReadingsFile, EmptyLineInsideNamesTheLine) {
  EXPECT_NE(parseError("1,2,3,4,5,6,7,8,0\n\n1,2,3,4,5,6,7,8,0\n").find("1.txt line 2: empty line"),
            std::string::npos);
}

TEST(MyoReadingsFile, EmptyFileIsAnError) {
  EXPECT_EQ(parseError(""), "1.txt: empty file");
  EXPECT_EQ(parseError("\n"), "1.txt: empty file");
}

TEST(MyoReadingsFile, MissingFileThrowsFileErrorNamingIt) {
  try {
    readMyoReadingsFile("/nonexistent/acrl/1.txt");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/acrl/1.txt"), std::string::npos);
  }
}

TEST(MyoReadingsFile, ShippedRecordingHasEveryLineAndAlternatingCues) {
  const std::string path = std::string(ACRL_SOURCE_DIR) + "/tests/data/myo-readings/21547-1/1.txt";
  const EmgRecording rec = readEmgRecording(path, EmgFileFormat::kMyoReadings);
  // 11980 lines; the last one has no line end
  EXPECT_EQ(rec.samples.size(), 11980u);
  EXPECT_EQ(rec.labels.front(), 0);
  int changes = 0;
  for (std::size_t i = 1; i < rec.labels.size(); ++i) changes += rec.labels[i] != rec.labels[i - 1];
  EXPECT_GE(changes, 10);  // every 5 s over 60 s
}

TEST(EmgFileFormat, NamesRoundTrip) {
  EXPECT_EQ(parseEmgFileFormat("raw"), EmgFileFormat::kRaw);
  EXPECT_EQ(parseEmgFileFormat("myo-readings"), EmgFileFormat::kMyoReadings);
  EXPECT_FALSE(parseEmgFileFormat("csv"));
  EXPECT_EQ(emgFileFormatName(EmgFileFormat::kRaw), "raw");
}

TEST(EmgFileFormat, DetectsTheRawLogByItsFirstLine) {
  EXPECT_EQ(detectEmgFileFormat("# acrl raw-emg 1\n"), EmgFileFormat::kRaw);
  EXPECT_EQ(detectEmgFileFormat("1,2,3,4,5,6,7,8,0\n"), EmgFileFormat::kMyoReadings);
}

// ---- the hardened reader (H)

bool printableAscii(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) return false;
  return true;
}

TEST(MyoReadingsFile, ByteOrderMarkIsSkipped) {
  // ch0 read as "\xEF\xBB\xBF-4"
  const EmgRecording rec = parseMyoReadings("\xEF\xBB\xBF-4,-2,0,-5,-2,-2,-1,2,0\n", "1.txt");
  ASSERT_EQ(rec.samples.size(), 1u);
  EXPECT_EQ(rec.samples[0][0], -4);
  EXPECT_NE(parseError("\xEF\xBB\xBF\n").find("empty file"), std::string::npos);
}

TEST(MyoReadingsFile, ABadFieldIsNamedByLineAndColumnAndShownEscaped) {
  const std::string e = parseError("1,2,3,4,5,6,7,8,0\n1,2,\x1B[2J\xFF,4,5,6,7,8,0\n");
  EXPECT_EQ(e, "1.txt line 2, column 5: ch2 \"\\x1B[2J\\xFF\" is not an integer");
  const std::string longJunk = parseError("1,2," + std::string(100000, '\x01') + ",4,5,6,7,8,0\n");
  EXPECT_TRUE(printableAscii(longJunk)) << longJunk.substr(0, 200);
  EXPECT_LT(longJunk.size(), 300u) << "cut, not 100000 bytes";
}

// the format has no number that sizes anything: the samples are as many as the lines, whatever
// a field says (a label is bounded, 0..1000)
TEST(MyoReadingsFile, MemoryFollowsTheLinesNotTheNumbersInThem) {
  EXPECT_NE(parseError("1,2,3,4,5,6,7,8,9223372036854775807\n").find("label"), std::string::npos);
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "1,2,3,4,5,6,7,8,1000\n";
  const EmgRecording rec = parseMyoReadings(text, "1.txt");
  EXPECT_EQ(rec.samples.size(), 1000u);
  EXPECT_EQ(rec.spanSamples(), 1000);
  EXPECT_LE(rec.samples.capacity(), text.size() / 20 + 1);
}

TEST(EmgFileFormat, ARawLogWithAByteOrderMarkIsStillARawLog) {
  // it was read as myo-readings and refused at its first line
  const std::string raw = "\xEF\xBB\xBF# acrl raw-emg 1\n# sample_rate_hz: 200\n" +
                          std::string(kRawEmgColumns) + "\n0,0,1,2,3,4,5,6,7,8\n";
  EXPECT_EQ(detectEmgFileFormat(raw), EmgFileFormat::kRaw);
  test::TempDir dir;
  const std::string path = (dir / "bom.txt").string();
  writeTextFileAtomic(path, raw);
  const EmgRecording rec = readEmgRecording(path, std::nullopt);
  EXPECT_EQ(rec.format, "raw");
  ASSERT_EQ(rec.samples.size(), 1u);
}

}  // namespace
}  // namespace acrl
