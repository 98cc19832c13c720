// acrl-cli batch --params reads a parameters file as acrl-studio --params does: key=value or
// JSON, through the one reader (parseParametersText), its refusals naming file, line, column.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/text_file.h"
#include "core/study/parameters.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

struct CliResult {
  int code = -1;
  std::string err;
};

class CliParams : public ::testing::Test {
 protected:
  CliResult batch(const std::string& paramsText, const std::string& name) {
    const std::filesystem::path file = m_dir.path() / name;
    writeTextFileAtomic(file, paramsText);
    const std::filesystem::path errFile = m_dir.path() / "err.txt";
    const std::string cmd =
        std::string(ACRL_CLI_PATH) + " batch --conditions simC --runs 1 --no-steps --params '" +
        file.string() + "' --out '" + out().string() + "' >/dev/null 2>'" + errFile.string() + "'";
    CliResult r;
    r.code = WEXITSTATUS(std::system(cmd.c_str()));
    r.err = readTextFile(errFile);
    return r;
  }
  std::filesystem::path out() const { return m_dir.path() / "out"; }

  test::TempDir m_dir{"acrl-cli-params"};
};

TEST_F(CliParams, BatchReadsTheJsonTheStudioAccepts) {
  // it refused it: "line 1: expected key=value"
  const CliResult r = batch("{\n  \"steps\": 60,\n  \"smear\": 0.5\n}\n", "p.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Parameters written = readParametersFile((out() / "parameters.txt").string());
  EXPECT_EQ(written.steps, 60);
  EXPECT_EQ(written.feedback.smear, 0.5);
  EXPECT_EQ(written.arm, "kinematic") << "batch keeps its own default arm";
}

TEST_F(CliParams, BatchReadsAKeyValueFileWithAByteOrderMark) {
  const CliResult r = batch("\xEF\xBB\xBFsteps=60\r\n", "p.txt");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readParametersFile((out() / "parameters.txt").string()).steps, 60);
}

TEST_F(CliParams, BatchRefusesAKeyGivenTwiceNamingBothLines) {
  const CliResult r = batch("steps=60\nsteps=70\n", "p.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find("p.txt line 2, column 1: parameter \"steps\" is set twice (first on line 1)"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out()));
}

TEST_F(CliParams, BatchShowsJunkEscaped) {
  const CliResult r = batch(std::string("\x7F"
                                        "ELF\x02\x01\x01\x00\x00\x00",
                                        10) +
                                "\n",
                            "p.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("\\x7FELF\\x02\\x01\\x01\\x00"), std::string::npos) << r.err;
  for (const char c : r.err)
    EXPECT_TRUE(c == '\n' ||
                (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F));
}

}  // namespace
}  // namespace acrl
