// acrl-cli emg and acrl-cli batch --emg, run as a separate process.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/emg/myo_readings_file.h"
#include "core/emg/raw_emg_file.h"
#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

const std::string kRecording =
    std::string(ACRL_SOURCE_DIR) + "/tests/data/myo-readings/21547-1/1.txt";

struct CliResult {
  int code = -1;
  std::string out, err;
};

class CliEmg : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (m_dir / name).string(); }

  // acrl-cli ARGS, its streams captured in the scratch folder
  CliResult cli(const std::string& args) const {
    const std::string command = std::string("'") + ACRL_CLI_PATH + "' " + args + " >'" +
                                path("stdout") + "' 2>'" + path("stderr") + "' </dev/null";
    const int status = std::system(command.c_str());
    CliResult r;
    if (status != -1 && WIFEXITED(status)) r.code = WEXITSTATUS(status);
    r.out = readTextFile(path("stdout"));
    r.err = readTextFile(path("stderr"));
    return r;
  }

  test::TempDir m_dir{"acrl-cli-emg"};
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CliEmg, WritesOneRowPerStepWithValuesInTheUnitInterval) {
  const CliResult r =
      cli("emg --input '" + kRecording + "' --format myo-readings --calibrate-seconds 10");
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable table = parseCsv(r.out, "stdout");
  EXPECT_EQ(table.header, (std::vector<std::string>{"time_s", "signal"}));
  // 11980 samples at 200 Hz = 59.9 s; 59.9 / 0.03 = 1996.7, so 1996 whole steps
  ASSERT_EQ(table.rows.size(), 1996u);
  EXPECT_DOUBLE_EQ(*parseDouble(table.rows.front()[0]), 0.03);
  EXPECT_NEAR(*parseDouble(table.rows.back()[0]), 1996 * 0.03, 1e-9);
  double lo = 1.0, hi = 0.0;
  for (const auto& row : table.rows) {
    const double v = *parseDouble(row[1]);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_EQ(lo, 0.0);  // rest reads as 0 (dead zone) and flexion saturates at 1
  EXPECT_EQ(hi, 1.0);
}

TEST_F(CliEmg, MalformedLineExits1NamingFileAndLine) {
  writeTextFileAtomic(path("bad.txt"),
                      "1,2,3,4,5,6,7,8,0\n1,2,3,4,5,6,7,8,0\n1,2,3,4,5,6,7,200,0\n");
  const CliResult r = cli("emg --input '" + path("bad.txt") + "' --format myo-readings");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "bad.txt line 3, column 15: ch7 200 is out of range")) << r.err;
}

TEST_F(CliEmg, MissingInputExits1) {
  const CliResult r = cli("emg --input '" + path("none.txt") + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "none.txt")) << r.err;
}

TEST_F(CliEmg, OutRefusesToOverwriteWithoutForce) {
  writeTextFileAtomic(path("signal.csv"), "keep me\n");
  const CliResult r = cli("emg --input '" + kRecording + "' --out '" + path("signal.csv") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "--force")) << r.err;
  EXPECT_EQ(readTextFile(path("signal.csv")), "keep me\n");

  const CliResult forced =
      cli("emg --input '" + kRecording + "' --out '" + path("signal.csv") + "' --force");
  ASSERT_EQ(forced.code, 0) << forced.err;
  EXPECT_EQ(readCsvFile(path("signal.csv")).rows.size(), 1996u);
  EXPECT_TRUE(forced.out.empty());
}

TEST_F(CliEmg, BadOptionValuesAreUsageErrors) {
  EXPECT_EQ(cli("emg --input '" + kRecording + "' --format csv").code, 2);
  EXPECT_EQ(cli("emg --input '" + kRecording + "' --reduction pca").code, 2);
  EXPECT_EQ(cli("emg --input '" + kRecording + "' --dead-zone 2").code, 2);
  EXPECT_EQ(cli("emg --format raw").code, 2);  // no --input
}

TEST_F(CliEmg, RawLogCalibratesFromPercentiles) {
  // the shipped recording rewritten as a raw-EMG log, which has no labels
  const EmgRecording rec = readMyoReadingsFile(kRecording);
  {
    RawEmgWriter w(path("rec.csv"), RawEmgHeader{"raw", "", -1, "", 200.0});
    for (std::size_t i = 0; i < rec.samples.size(); ++i)
      w.append(static_cast<std::int64_t>(i), rec.samples[i]);
    w.finish();
  }
  const CliResult r =
      cli("emg --input '" + path("rec.csv") + "' --format raw --calibrate-seconds 20");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "percentiles 10..90")) << r.err;
  EXPECT_EQ(parseCsv(r.out, "stdout").rows.size(), 1996u);
}

TEST_F(CliEmg, BatchReplaysTheRecordingAsConditionC) {
  // calibration on 9 s = 1800 samples = 300 whole steps, so run step s is the emg row 300 + s
  const CliResult r = cli("batch --conditions C --runs 1 --steps 1000 --out '" + path("out") +
                          "' --emg 'file:" + kRecording + "' --emg-calibrate-seconds 9");
  ASSERT_EQ(r.code, 0) << r.err;
  const JsonValue summary = parseJson(readTextFile(path("out") + "/summary.json"));
  EXPECT_EQ(summary.at("control_source").asString(), "file:1.txt");
  const JsonValue& emg = summary.at("emg");
  EXPECT_EQ(emg.at("calibrate_seconds").asNumber(), 9.0);
  EXPECT_EQ(emg.at("calibration").at("derived_from").asString(), "labels");
  EXPECT_GT(emg.at("calibration").at("flex").asNumber(),
            emg.at("calibration").at("rest").asNumber());

  const CliResult e = cli("emg --input '" + kRecording + "' --calibrate-seconds 9");
  ASSERT_EQ(e.code, 0) << e.err;
  const CsvTable signal = parseCsv(e.out, "stdout");
  const CsvTable steps = readCsvFile(path("out") + "/runs/C-seed1.csv");
  const std::size_t col = steps.column("emg", "steps");
  ASSERT_EQ(steps.rows.size(), 1000u);
  for (std::size_t s = 0; s < steps.rows.size(); s += 37)
    EXPECT_DOUBLE_EQ(*parseDouble(steps.rows[s][col]), *parseDouble(signal.rows[300 + s][1])) << s;
}

TEST_F(CliEmg, BatchWithARecordingShorterThanTheRunNamesBothLengths) {
  const CliResult r = cli("batch --conditions C --runs 1 --out '" + path("out") +
                          "' --emg 'file:" + kRecording + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "holds 49.9 s after the 10 s of calibration")) << r.err;
  EXPECT_TRUE(has(r.err, "needs 312 s")) << r.err;
  EXPECT_TRUE(has(r.err, "--emg-loop")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliEmg, BatchLoopsTheRecordingWhenAskedTo) {
  const CliResult r = cli("batch --conditions C --runs 1 --steps 3000 --no-steps --out '" +
                          path("out") + "' --emg 'file:" + kRecording + "' --emg-loop");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(parseJson(readTextFile(path("out") + "/summary.json")).at("emg").at("loop").asBool());
}

TEST_F(CliEmg, BatchEmgNeedsTheFilePrefix) {
  const CliResult r =
      cli("batch --conditions C --runs 1 --out '" + path("out") + "' --emg '" + kRecording + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, "file:PATH")) << r.err;
}

}  // namespace
}  // namespace acrl
