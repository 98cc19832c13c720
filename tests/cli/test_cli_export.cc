// acrl-cli export, run as a separate process: exit codes, messages, and what it leaves on disk.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/csv.h"
#include "core/io/text_file.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

class CliExportTest : public ::testing::Test {
 protected:
  // Runs `acrl-cli export ARGS`; returns the exit status (-1 if it did not exit normally) and
  // keeps stdout and stderr in m_out and m_err.
  int exportCli(const std::string& args) {
    const fs::path out = m_dir / "stdout.txt";
    const fs::path err = m_dir / "stderr.txt";
    const std::string command = "'" + std::string(ACRL_CLI_PATH) + "' export " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(command.c_str());
    m_out = readTextFile(out);
    m_err = readTextFile(err);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string arg(const std::string& name) const { return "'" + (m_dir / name).string() + "'"; }
  fs::path path(const std::string& name) const { return m_dir / name; }

  // Two studies, one enrolled participant each (three planned runs), one run with steps.
  void makeDatabase(const std::string& name) {
    store::StudyDatabase db(path(name).string());
    const std::string params = Parameters().toJson().dump();
    for (const char* study : {"Pilot", "Main"}) {
      const std::int64_t id = db.createStudy(study, 7, params, "consent:default");
      const store::ParticipantRow p = db.enrolParticipant(id);
      if (std::string(study) != "Main") continue;
      store::RunInfo info;
      info.arm = "kinematic";
      const std::int64_t run = db.startParticipantRun(p.id, 0, info);
      std::vector<StepRecord> steps(10);
      for (std::size_t i = 0; i < steps.size(); ++i) steps[i].step = static_cast<std::int64_t>(i);
      db.append(run, steps, {}, {});
      db.finishRun(run, store::RunStatus::kComplete);
    }
  }

  bool says(const std::string& text) const { return m_err.find(text) != std::string::npos; }

  test::TempDir m_dir{"acrl-cli-export"};
  std::string m_out, m_err;
};

TEST_F(CliExportTest, ExportsEveryRunAndSaysWhatItWrote) {
  makeDatabase("study.sqlite");
  ASSERT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out")), 0) << m_err;
  EXPECT_EQ(readCsvFile(path("out") / "runs.csv").rows.size(), 6u);
  EXPECT_EQ(readCsvFile(path("out") / "summary.csv").rows.size(), 1u);
  EXPECT_NE(m_out.find("6 runs"), std::string::npos) << m_out;
  EXPECT_NE(m_out.find("runs.csv"), std::string::npos) << m_out;
  EXPECT_EQ(m_out.find('\n'), m_out.size() - 1) << "one line: " << m_out;
}

TEST_F(CliExportTest, StudyLimitsTheExportToOneStudy) {
  makeDatabase("study.sqlite");
  ASSERT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out") + " --study Main"), 0)
      << m_err;
  const CsvTable runs = readCsvFile(path("out") / "runs.csv");
  ASSERT_EQ(runs.rows.size(), 3u);
  for (const auto& row : runs.rows) EXPECT_EQ(row[runs.column("study", "runs.csv")], "Main");
}

TEST_F(CliExportTest, AnUnknownStudyIsAUsageError) {
  makeDatabase("study.sqlite");
  EXPECT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out") + " --study Nope"), 2);
  EXPECT_TRUE(says("no study \"Nope\"")) << m_err;
  EXPECT_TRUE(says("\"Pilot\"")) << m_err;  // lists the studies there are
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliExportTest, AMissingDatabaseFailsAndIsNotCreated) {
  EXPECT_EQ(exportCli("--db " + arg("missing.sqlite") + " --out " + arg("out")), 1);
  EXPECT_TRUE(says("missing.sqlite: no such file")) << m_err;
  EXPECT_FALSE(fs::exists(path("missing.sqlite")));
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliExportTest, ACorruptDatabaseFailsWithAMessageNamingIt) {
  writeTextFileAtomic(path("corrupt.sqlite"), std::string(4096, 'x'));
  EXPECT_EQ(exportCli("--db " + arg("corrupt.sqlite") + " --out " + arg("out")), 1);
  EXPECT_TRUE(says("corrupt.sqlite: cannot be read as an SQLite database")) << m_err;
  EXPECT_EQ(readTextFile(path("corrupt.sqlite")), std::string(4096, 'x'));  // untouched
}

TEST_F(CliExportTest, AnEmptyFileIsNotTakenForADatabase) {
  writeTextFileAtomic(path("empty.sqlite"), "");
  EXPECT_EQ(exportCli("--db " + arg("empty.sqlite") + " --out " + arg("out")), 1);
  EXPECT_TRUE(says("empty.sqlite: empty")) << m_err;
  EXPECT_EQ(fs::file_size(path("empty.sqlite")), 0u);
}

TEST_F(CliExportTest, TheConsentFileIsRefusedAndLeftAsItWas) {
  {
    store::ConsentStore consent(path("consent.sqlite").string());
    store::ConsentRecord record;
    record.participantCode = "P-AAAA";
    record.fullName = "Zebedee Quokkafeather";
    record.formVersion = "1.0";
    record.itemsAgreed = {"I agree."};
    record.experimenterConfirmed = true;
    consent.record(record);
  }
  const std::string before = readTextFile(path("consent.sqlite"));
  EXPECT_EQ(exportCli("--db " + arg("consent.sqlite") + " --out " + arg("out")), 1);
  EXPECT_TRUE(says("consent.sqlite: an SQLite file, but not a study database")) << m_err;
  EXPECT_EQ(readTextFile(path("consent.sqlite")), before);
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliExportTest, MissingOptionsAreUsageErrors) {
  EXPECT_EQ(exportCli(""), 2);
  EXPECT_TRUE(says("--db is required")) << m_err;
  EXPECT_EQ(exportCli("--db " + arg("study.sqlite")), 2);
  EXPECT_TRUE(says("--out is required")) << m_err;
  EXPECT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out") + " --bogus"), 2);
  EXPECT_TRUE(says("unknown option --bogus")) << m_err;
  EXPECT_FALSE(fs::exists(path("study.sqlite")));
}

TEST_F(CliExportTest, AFolderInUseNeedsForce) {
  makeDatabase("study.sqlite");
  fs::create_directories(path("out"));
  writeTextFileAtomic(path("out") / "runs.csv", "old\n");
  EXPECT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out")), 2);
  EXPECT_TRUE(says("pass --force")) << m_err;
  EXPECT_EQ(readTextFile(path("out") / "runs.csv"), "old\n");
  ASSERT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("out") + " --force"), 0)
      << m_err;
  EXPECT_EQ(readCsvFile(path("out") / "runs.csv").rows.size(), 6u);
}

TEST_F(CliExportTest, AFolderThatCannotBeMadeIsAnIoErrorNamingIt) {
  makeDatabase("study.sqlite");
  writeTextFileAtomic(path("plain-file"), "not a folder\n");
  EXPECT_EQ(exportCli("--db " + arg("study.sqlite") + " --out " + arg("plain-file/out")), 1);
  EXPECT_TRUE(says("cannot create " + path("plain-file/out").string())) << m_err;
  // one line of error, after the progress bar's
  const std::size_t at = m_err.find("acrl-cli export: ");
  ASSERT_NE(at, std::string::npos) << m_err;
  EXPECT_EQ(m_err.find('\n', at), m_err.size() - 1) << m_err;
}

TEST_F(CliExportTest, TheCommandIsListedInTheUsage) {
  const std::string command =
      "'" + std::string(ACRL_CLI_PATH) + "' --help >'" + path("help.txt").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_NE(readTextFile(path("help.txt")).find("  export  "), std::string::npos);
}

}  // namespace
}  // namespace acrl
