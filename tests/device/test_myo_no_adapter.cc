// The Myo client and `acrl-cli myo scan` on this computer as it is: no Bluetooth adapter (and
// here no system bus either). Every path must fail cleanly with the no-adapter error.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTest>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/device/myo_error.h"
#include "core/io/text_file.h"
#include "tests/device/run_scan.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

using myo::MyoError;

bool hasAdapter() {
  std::error_code ec;
  return std::filesystem::exists("/sys/class/bluetooth", ec) &&
         !std::filesystem::is_empty("/sys/class/bluetooth", ec);
}

class NoAdapter : public ::testing::Test {
 protected:
  void SetUp() override {
    if (hasAdapter()) GTEST_SKIP() << "this computer has a Bluetooth adapter";
  }
};

TEST_F(NoAdapter, ScannerFailsWithNoAdapter) {
  int argc = 1;
  char name[] = "test_myo_no_adapter";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  const test::ScanResult r = test::runScan(2000, 20000);
  ASSERT_TRUE(r.ended) << "the scan hung";
  EXPECT_EQ(r.error, MyoError::kNoAdapter);
  EXPECT_TRUE(r.devices.empty());
}

TEST_F(NoAdapter, CliScanExits3WithOneLine) {
  test::TempDir dir("acrl-myo-noadapter");
  const std::string err = (dir.path() / "err.txt").string();
  const std::string command = std::string("timeout 60 '") + ACRL_CLI_PATH +
                              "' myo scan --seconds 1 >/dev/null 2>'" + err + "' </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string text = readTextFile(err);
  EXPECT_NE(text.find("No Bluetooth adapter"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

TEST_F(NoAdapter, CliRecordExits3AndWritesNoFile) {
  test::TempDir dir("acrl-myo-noadapter");
  const std::filesystem::path out = dir.path() / "emg.txt";
  const std::string command = std::string("timeout 60 '") + ACRL_CLI_PATH +
                              "' myo record --seconds 1 --out '" + out.string() +
                              "' >/dev/null 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".part"));
}

}  // namespace
}  // namespace acrl
