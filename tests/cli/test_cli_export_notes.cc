// acrl-cli export writes the run notes (notes.csv) and the EMG calibrations
// (calibrations.csv) of a hand-built study database, participants by their code.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

TEST(CliExportNotes, WritesNotesAndCalibrationsWithTheParticipantsCode) {
  test::TempDir dir{"acrl-cli-export-notes"};
  const fs::path db = dir.path() / "study.sqlite";
  std::string code;
  std::int64_t run = 0;
  {
    store::StudyDatabase study(db.string());
    Parameters params;  // 30 ms steps: step 1000 is 30 s into the run
    const std::int64_t id = study.createStudy("Main", 5, params.toJson().dump(), "consent:default");
    const store::ParticipantRow p = study.enrolParticipant(id);
    code = p.code;
    store::RunInfo info;
    info.arm = "kinematic";
    run = study.startParticipantRun(p.id, 0, info);
    study.addCalibration(run, "{\"rest\": 0.25,\n \"flex\": 1}");
    study.addNote(run, "participant sneezed, twice", 1000);
    study.finishRun(run, store::RunStatus::kAborted, "stopped");
  }
  const fs::path out = dir.path() / "out";
  const fs::path said = dir.path() / "stdout.txt";
  const std::string command = "'" + std::string(ACRL_CLI_PATH) + "' export --db '" + db.string() +
                              "' --out '" + out.string() + "' >'" + said.string() +
                              "' 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << readTextFile(said);
  const std::string line = readTextFile(said);
  EXPECT_NE(line.find("notes.csv"), std::string::npos) << line;
  EXPECT_NE(line.find("calibrations.csv"), std::string::npos) << line;

  const CsvTable notes = readCsvFile(out / "notes.csv");
  ASSERT_EQ(notes.rows.size(), 1u);
  const auto note = [&](const char* column) {
    return notes.rows[0].at(notes.column(column, "notes.csv"));
  };
  EXPECT_EQ(note("run_id"), std::to_string(run));
  EXPECT_EQ(note("participant"), code);
  EXPECT_EQ(note("step"), "1000");
  EXPECT_EQ(parseDouble(note("elapsed_s")).value_or(-1.0), 30.0);
  EXPECT_EQ(note("note"), "participant sneezed, twice");

  const CsvTable calibrations = readCsvFile(out / "calibrations.csv");
  ASSERT_EQ(calibrations.rows.size(), 1u);
  const auto calibration = [&](const char* column) {
    return calibrations.rows[0].at(calibrations.column(column, "calibrations.csv"));
  };
  EXPECT_EQ(calibration("participant"), code);
  EXPECT_EQ(calibration("calibration").find('\n'), std::string::npos);
  EXPECT_NE(calibration("calibration").find("\"rest\""), std::string::npos);
}

}  // namespace
}  // namespace acrl
