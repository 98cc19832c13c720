// The raw-EMG log: writer, reader, and the .part file.
#include "core/emg/raw_emg_file.h"

#include <gtest/gtest.h>

#include "tests/emg/emg_test_support.h"

#include <filesystem>
#include <string>

#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

std::string parseError(const std::string& text) {
  return test::emgFileErrorOf([&] { parseRawEmg(text, "rec.csv"); });
}
namespace fs = std::filesystem;

myo::EmgSample sampleOf(int base) {
  myo::EmgSample s{};
  for (int c = 0; c < myo::kEmgChannels; ++c)
    s[static_cast<std::size_t>(c)] = static_cast<std::int8_t>(base + c);
  return s;
}

RawEmgHeader header() {
  RawEmgHeader h;
  h.emgMode = "raw";
  h.firmware = "1.5.1970";
  h.batteryPercent = 87;
  h.startedUtc = "2024-05-01T09:30:00Z";
  return h;
}

const std::string kHead =
    "# acrl raw-emg 1\n# emg_mode: raw\n# sample_rate_hz: 200\n"
    "sample_index,time_s,ch0,ch1,ch2,ch3,ch4,ch5,ch6,ch7\n";

TEST(RawEmgFile, RoundTripKeepsHeaderSamplesAndGap) {
  test::TempDir dir;
  const std::string path = (dir / "rec.csv").string();
  RawEmgWriter w(path, header());
  w.append(0, sampleOf(-128));
  w.append(1, sampleOf(1));
  w.append(5, sampleOf(120));  // samples 2..4 lost
  w.finish();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));

  const EmgRecording rec = readRawEmgFile(path);
  EXPECT_EQ(rec.header.emgMode, "raw");
  EXPECT_EQ(rec.header.firmware, "1.5.1970");
  EXPECT_EQ(rec.header.batteryPercent, 87);
  EXPECT_EQ(rec.header.startedUtc, "2024-05-01T09:30:00Z");
  EXPECT_DOUBLE_EQ(rec.header.sampleRateHz, 200.0);
  ASSERT_EQ(rec.samples.size(), 3u);
  EXPECT_EQ(rec.samples[0], sampleOf(-128));
  EXPECT_EQ(rec.samples[2], sampleOf(120));
  EXPECT_EQ(rec.sampleIndices, (std::vector<std::int64_t>{0, 1, 5}));
  EXPECT_EQ(rec.spanSamples(), 6);
  EXPECT_EQ(rec.missingSamples(), 3);
  EXPECT_TRUE(rec.labels.empty());
}

TEST(RawEmgFile, RowsCarryTimeFromIndexAndRate) {
  test::TempDir dir;
  const std::string path = (dir / "rec.csv").string();
  RawEmgWriter w(path, header());
  w.append(3, sampleOf(0));
  w.finish();
  const std::string text = readTextFile(path);
  EXPECT_EQ(text.rfind("# acrl raw-emg 1\n", 0), 0u);
  // 3 / 200 Hz = 0.015 s
  EXPECT_NE(
      text.find("sample_index,time_s,ch0,ch1,ch2,ch3,ch4,ch5,ch6,ch7\n3,0.015,0,1,2,3,4,5,6,7\n"),
      std::string::npos);
}

TEST(RawEmgFile, WithoutFinishThePartFileKeepsTheSamples) {
  test::TempDir dir;
  const std::string path = (dir / "rec.csv").string();
  {
    RawEmgWriter w(path, header());
    for (int i = 0; i < 450; ++i) w.append(i, sampleOf(i % 100));
    // more than a second of samples was flushed without finish()
    EXPECT_EQ(parseRawEmg(readTextFile(path + ".part"), "part").samples.size() >= 400, true);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(readRawEmgFile(path + ".part").samples.size(), 450u);
}

TEST(RawEmgFile, IndicesMustIncrease) {
  test::TempDir dir;
  RawEmgWriter w((dir / "rec.csv").string(), header());
  w.append(4, sampleOf(0));
  EXPECT_THROW(w.append(4, sampleOf(0)), std::invalid_argument);
  EXPECT_THROW(w.append(2, sampleOf(0)), std::invalid_argument);
}

TEST(RawEmgFile, AppendAfterFinishIsALogicError) {
  test::TempDir dir;
  RawEmgWriter w((dir / "rec.csv").string(), header());
  w.finish();
  EXPECT_THROW(w.append(0, sampleOf(0)), std::logic_error);
  EXPECT_THROW(w.finish(), std::logic_error);
}

TEST(RawEmgFile, UnwritableFolderThrowsFileErrorNamingThePath) {
  test::TempDir dir;
  const std::string path = (dir / "missing" / "rec.csv").string();
  try {
    RawEmgWriter w(path, header());
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ".part"), std::string::npos) << e.what();
  }
}

TEST(RawEmgFile, HeaderFieldWithLineBreakIsRejected) {
  test::TempDir dir;
  RawEmgHeader h = header();
  h.firmware = "1.5\n# injected: yes";
  EXPECT_THROW(RawEmgWriter((dir / "rec.csv").string(), h), std::invalid_argument);
}

TEST(RawEmgFile, EmptyFileIsAnError) {
  EXPECT_NE(parseError("").find("rec.csv: empty file"), std::string::npos);
}

TEST(RawEmgFile, HeaderOnlyHasNoSamples) {
  EXPECT_NE(parseError(kHead).find("no samples"), std::string::npos);
}

TEST(RawEmgFile, WrongFirstLineNamesLine1) {
  EXPECT_NE(parseError("1,2,3\n").find("rec.csv line 1:"), std::string::npos);
}

TEST(RawEmgFile, WrongChannelCountNamesTheLine) {
  const std::string e = parseError(kHead + "0,0,1,2,3,4,5,6,7,8\n1,0.005,1,2,3,4,5,6,7\n");
  EXPECT_NE(e.find("rec.csv line 6:"), std::string::npos) << e;
  EXPECT_NE(e.find("found 9"), std::string::npos) << e;
}

TEST(RawEmgFile, OutOfRangeChannelNamesTheLine) {
  const std::string e = parseError(kHead + "0,0,1,2,3,4,5,6,7,128");
  EXPECT_NE(e.find("rec.csv line 5, column 19: ch7 128 is out of range -128..127"),
            std::string::npos)
      << e;
}

TEST(RawEmgFile, NonNumericFieldNamesTheLine) {
  const std::string e = parseError(kHead + "0,0,1,2,x,4,5,6,7,8\n");
  EXPECT_NE(e.find("rec.csv line 5, column 9: ch2 \"x\""), std::string::npos) << e;
}

TEST(RawEmgFile, DecreasingIndexNamesTheLine) {
  const std::string e = parseError(kHead + "1,0.005,1,2,3,4,5,6,7,8\n1,0.005,1,2,3,4,5,6,7,8\n");
  EXPECT_NE(e.find("rec.csv line 6:"), std::string::npos) << e;
}

// 60 s at 200 Hz is 12000 lost samples: index 12001 after 0 is still a recording, 12002 not
TEST(RawEmgFile, AGapOfAMinuteIsKeptAndALongerOneRefusedNamingTheLine) {
  const EmgRecording kept =
      parseRawEmg(kHead + "0,0,1,2,3,4,5,6,7,8\n12001,60.005,1,2,3,4,5,6,7,8\n", "rec.csv");
  EXPECT_EQ(kept.samples.size(), 2u);
  const std::string e = parseError(kHead + "0,0,1,2,3,4,5,6,7,8\n12002,60.01,1,2,3,4,5,6,7,8\n");
  EXPECT_NE(e.find("rec.csv line 6: sample_index 12002 after 0 leaves 60.005 s"), std::string::npos)
      << e;
}

// a jump of 1e9 samples (57 days) made the emg command grow past 2.7 GB; 1e15 ran out of memory
TEST(RawEmgFile, AHugeJumpOrALateStartIsRefusedAtOnce) {
  EXPECT_NE(parseError(kHead + "0,0,1,2,3,4,5,6,7,8\n1000000001,5000000.005,1,2,3,4,5,6,7,8\n")
                .find("line 6: sample_index 1000000001"),
            std::string::npos);
  EXPECT_NE(parseError(kHead + "1000000000000000,5000000000000,1,2,3,4,5,6,7,8\n")
                .find("line 5: sample_index 1000000000000000 after the start"),
            std::string::npos);
}

TEST(RawEmgFile, TimeThatDisagreesWithIndexNamesTheLine) {
  const std::string e = parseError(kHead + "2,0.5,1,2,3,4,5,6,7,8\n");
  EXPECT_NE(e.find("rec.csv line 5: time_s"), std::string::npos) << e;
}

TEST(RawEmgFile, MissingFileThrowsFileError) {
  EXPECT_THROW(readRawEmgFile("/nonexistent/acrl/rec.csv"), FileError);
}

TEST(RawEmgFile, CrlfAndUnknownHeaderKeysAreAccepted) {
  const EmgRecording rec = parseRawEmg("# acrl raw-emg 1\r\n# future_key: 3\r\n" +
                                           std::string(kRawEmgColumns) + "\r\n0,0,1,2,3,4,5,6,7,8",
                                       "rec.csv");
  ASSERT_EQ(rec.samples.size(), 1u);
  EXPECT_EQ(rec.samples[0][7], 8);
}

// ---- the hardened reader and writer (H)

TEST(RawEmgFile, ByteOrderMarkIsSkipped) {
  const EmgRecording rec = parseRawEmg("\xEF\xBB\xBF" + kHead + "0,0,1,2,3,4,5,6,7,8\n", "rec.csv");
  ASSERT_EQ(rec.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(rec.sampleRateHz(), 200.0);
}

TEST(RawEmgFile, AHeaderFieldGivenTwiceIsRefusedNamingBothLines) {
  const std::string e = parseError(
      "# acrl raw-emg 1\n# sample_rate_hz: 200\n# emg_mode: raw\n"
      "# sample_rate_hz: 1000\n" +
      std::string(kRawEmgColumns) + "\n0,0,1,2,3,4,5,6,7,8\n");
  EXPECT_EQ(e, "rec.csv line 4: header field \"sample_rate_hz\" appears twice (first on line 2)");
}

// a rate of 1e12 let a jump of 6e13 positions pass as 60 s: the replay then spans them all
TEST(RawEmgFile, AnImplausibleSampleRateIsRefused) {
  const std::string e =
      parseError("# acrl raw-emg 1\n# sample_rate_hz: 1e12\n" + std::string(kRawEmgColumns) +
                 "\n0,0,1,2,3,4,5,6,7,8\n" + "60000000000000,60,1,2,3,4,5,6,7,8\n");
  EXPECT_EQ(e.rfind("rec.csv line 2: sample_rate_hz must be a number from 1 to 10000", 0), 0u) << e;
  EXPECT_NE(parseError("# acrl raw-emg 1\n# sample_rate_hz: 0.001\n" + std::string(kRawEmgColumns) +
                       "\n0,0,1,2,3,4,5,6,7,8\n"),
            "");
  RawEmgHeader h = header();
  h.sampleRateHz = 1e12;
  test::TempDir dir;
  EXPECT_THROW(RawEmgWriter((dir / "r.csv").string(), h), std::invalid_argument);
}

TEST(RawEmgFile, ABadFieldIsNamedByLineAndColumnAndShownEscaped) {
  EXPECT_EQ(parseError(kHead + "0,0,1,2,\xFF\x1B,4,5,6,7,8\n"),
            "rec.csv line 5, column 9: ch2 \"\\xFF\\x1B\" is not an integer");
  EXPECT_EQ(parseError("# acrl raw-emg 2\x07\n"),
            "rec.csv line 1: unsupported raw-EMG version \"# acrl raw-emg 2\\x07\"");
}

// the writer refuses what the reader would: a log it writes always reads back
TEST(RawEmgFile, TheWriterRefusesAGapTheReaderWouldRefuseAndTheFileStaysReadable) {
  test::TempDir dir;
  const std::string path = (dir / "rec.csv").string();
  RawEmgWriter w(path, header());
  w.append(0, sampleOf(1));
  w.append(12001, sampleOf(2));  // 60 s lost: allowed
  try {
    w.append(24003, sampleOf(3));  // 60.005 s lost
    FAIL() << "expected RawEmgGapError";
  } catch (const RawEmgGapError& e) {
    EXPECT_NEAR(e.gapS(), 60.005, 1e-9);
  }
  w.finish();
  const EmgRecording rec = readRawEmgFile(path);
  EXPECT_EQ(rec.sampleIndices, (std::vector<std::int64_t>{0, 12001}));
  RawEmgWriter late((dir / "late.csv").string(), header());
  EXPECT_THROW(late.append(12001, sampleOf(1)), RawEmgGapError) << "a late start is a gap too";
}

}  // namespace
}  // namespace acrl
