// acrl-cli report, run as a separate process on a synthetic study database and on a batch
// folder the test makes with acrl-cli batch.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <QImage>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "tests/analysis/synthetic_study.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

const char* const kFigures[] = {"fig1_mae_over_time",    "fig2_emg_window", "fig3_feedback_timing",
                                "fig4_mae_by_condition", "fig5_emg_error",  "fig6_feedback_count",
                                "fig7_feedback_vs_mae"};

std::string quoted(const std::string& text) { return "'" + text + "'"; }

class CliReportTest : public ::testing::Test {
 protected:
  // Runs `acrl-cli ARGS`; returns the exit status (-1 if it did not exit normally) and keeps
  // stderr in m_err.
  int cli(const std::string& args) {
    const fs::path err = m_dir / "stderr.txt";
    const std::string command = quoted(ACRL_CLI_PATH) + " " + args + " >/dev/null 2>" +
                                quoted(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    m_err = readTextFile(err);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string arg(const std::string& name) const { return quoted((m_dir / name).string()); }
  fs::path path(const std::string& name) const { return m_dir / name; }

  // The synthetic study (tests/analysis/synthetic_study.h) in study.sqlite.
  void makeStudy() {
    store::StudyDatabase db(path("study.sqlite").string());
    test::createSyntheticStudy(db);
  }

  test::TempDir m_dir{"acrl-cli-report"};
  std::string m_err;
};

// conditions_summary.csv as (measure, condition) -> (n, median)
std::map<std::pair<std::string, std::string>, std::pair<double, double>> summaryRows(
    const fs::path& file) {
  const CsvTable t = readCsvFile(file.string());
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> out;
  for (const auto& r : t.rows)
    out[{r[t.column("measure", "")], r[t.column("condition", "")]}] = {
        *parseDouble(r[t.column("n", "")]), *parseDouble(r[t.column("median", "")])};
  return out;
}

TEST_F(CliReportTest, ConditionsSummaryCarriesTheHandComputedMediansAndCounts) {
  makeStudy();
  ASSERT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r")), 0) << m_err;
  const auto rows = summaryRows(path("r") / "conditions_summary.csv");
  using Row = std::pair<double, double>;
  // MAE: C 0.1875 0.25 0.3125 0.75; CF 0.0625 0.125 0.25; F 0.375 0.4375 0.5; simC 0.5 0.625
  EXPECT_EQ(rows.at({"mae_rad", "C"}), Row(4, 0.28125));
  EXPECT_EQ(rows.at({"mae_rad", "CF"}), Row(3, 0.125));
  EXPECT_EQ(rows.at({"mae_rad", "F"}), Row(3, 0.4375));
  EXPECT_EQ(rows.at({"mae_rad", "simC"}), Row(2, 0.5625));
  EXPECT_EQ(rows.at({"feedback_count", "CF"}), Row(3, 30));
  EXPECT_EQ(rows.at({"feedback_count", "F"}), Row(3, 50));
  EXPECT_EQ(rows.at({"emg_error", "CF"}), Row(3, 0.25));
  // rewards and punishments apart: C+F 30 20 30 and 10 0 0, F 60 10 40 and 0 0 10
  EXPECT_EQ(rows.at({"rewards", "CF"}), Row(3, 30));
  EXPECT_EQ(rows.at({"punishments", "CF"}), Row(3, 0));
  EXPECT_EQ(rows.at({"rewards", "F"}), Row(3, 40));
  EXPECT_EQ(rows.size(), 20u);
  const std::string md = readTextFile(path("r") / "summary.md");
  EXPECT_NE(md.find("3 runs excluded"), std::string::npos) << md;
  EXPECT_NE(md.find("Friedman: n = 3"), std::string::npos) << md;
  // the arm each run ran: the sessions on the simulated Nao, the simulated runs on the servo
  EXPECT_NE(md.find("Arms: simbody in 10 runs (C, C+F, F); kinematic in 2 runs (sim(C))."),
            std::string::npos)
      << md;
  EXPECT_NE(m_err.find("Arms: simbody in 10 runs"), std::string::npos) << m_err;
  EXPECT_NE(md.find("C is left out of the feedback tests"), std::string::npos) << md;
  EXPECT_NE(readTextFile(path("r") / "per_run.csv").find(",source,arm"), std::string::npos);
  const std::string stats = readTextFile(path("r") / "statistics.csv");
  EXPECT_NE(stats.find("mae_rad,friedman,C|CF|F,3,6,2,"), std::string::npos) << stats;
  // feedback: C+F against F alone, no Friedman with C; the correlation with the MAE
  EXPECT_EQ(stats.find("feedback_count,friedman"), std::string::npos) << stats;
  EXPECT_NE(stats.find("feedback_count,wilcoxon,CF|F,3,"), std::string::npos) << stats;
  EXPECT_NE(stats.find("feedback_count_vs_mae_rad,spearman,CF,3,"), std::string::npos) << stats;
}

TEST_F(CliReportTest, PerRunCsvCountsRewardsPunishmentsAndRefusedPressesApart) {
  makeStudy();
  ASSERT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r")), 0) << m_err;
  const CsvTable t = readCsvFile((path("r") / "per_run.csv").string());
  const auto col = [&](const char* name) { return t.column(name, "per_run.csv"); };
  int feedbackRuns = 0;
  for (const auto& row : t.rows) {
    const std::string& condition = row[col("condition")];
    // every run: feedback = rewards + punishments
    EXPECT_EQ(*parseDouble(row[col("feedback_count")]),
              *parseDouble(row[col("rewards")]) + *parseDouble(row[col("punishments")]));
    const bool feedback = condition == "CF" || condition == "F";
    EXPECT_EQ(row[col("presses_rest_per_step")].empty(), !feedback) << condition;
    feedbackRuns += feedback;
  }
  EXPECT_EQ(feedbackRuns, 6);
  // P0's C+F run (synthetic_study.h), the one of 40 presses: 30 rewards, 10 punishments, 2
  // refused
  bool found = false;
  for (const auto& row : t.rows)
    if (row[col("condition")] == "CF" && row[col("feedback_count")] == "40") {
      found = true;
      EXPECT_EQ(row[col("punishments")], "10");
      EXPECT_EQ(row[col("refused")], "2");
    }
  EXPECT_TRUE(found);
}

TEST_F(CliReportTest, EveryFigureIsWrittenAsANonBlankPngAndPdf) {
  makeStudy();
  ASSERT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r")), 0) << m_err;
  for (const char* stem : kFigures) {
    const fs::path png = path("r") / (std::string(stem) + ".png");
    QImage image;
    ASSERT_TRUE(image.load(QString::fromStdString(png.string()))) << png;
    EXPECT_GE(image.width(), 800) << png;
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
      for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
    EXPECT_GE(colours.size(), 8u) << png;  // axes, text, curves and boxes, not a blank page
    const fs::path pdf = path("r") / (std::string(stem) + ".pdf");
    const std::string bytes = readTextFile(pdf);
    EXPECT_EQ(bytes.rfind("%PDF", 0), 0u) << pdf;
    EXPECT_GT(bytes.size(), 1024u) << pdf;
  }
}

TEST_F(CliReportTest, AReportOfABatchFolder) {
  ASSERT_EQ(cli("batch --conditions simC,simCF --runs 2 --steps 900 --set maeTailSteps=400 --out " +
                arg("b")),
            0)
      << m_err;
  ASSERT_EQ(cli("report --batch " + arg("b") + " --out " + arg("r")), 0) << m_err;
  const auto rows = summaryRows(path("r") / "conditions_summary.csv");
  EXPECT_EQ(rows.at({"mae_rad", "simC"}).first, 2);
  EXPECT_EQ(rows.at({"mae_rad", "simCF"}).first, 2);
  for (const char* stem : kFigures)
    for (const char* ext : {".png", ".pdf"})
      EXPECT_TRUE(fs::is_regular_file(path("r") / (std::string(stem) + ext))) << stem << ext;
  const std::string md = readTextFile(path("r") / "summary.md");
  EXPECT_NE(md.find("not tested"), std::string::npos);  // no participants: says so, no failure
  EXPECT_NE(md.find("Arm: kinematic in all 4 runs."), std::string::npos) << md;
}

TEST_F(CliReportTest, RefusesAnExistingOutputFolderWithoutForce) {
  makeStudy();
  fs::create_directories(path("r"));
  writeTextFileAtomic(path("r") / "keep.txt", "mine");
  EXPECT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r")), 2);
  EXPECT_NE(m_err.find("--force"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(path("r") / "summary.md"));
  EXPECT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r") + " --force"), 0)
      << m_err;
  EXPECT_TRUE(fs::exists(path("r") / "summary.md"));
  EXPECT_EQ(readTextFile(path("r") / "keep.txt"), "mine");  // only the report's files replaced
}

TEST_F(CliReportTest, AMissingDatabaseExitsOneAndCreatesNothing) {
  EXPECT_EQ(cli("report --db " + arg("none.sqlite") + " --out " + arg("r")), 1);
  EXPECT_NE(m_err.find("none.sqlite"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(path("none.sqlite")));
  EXPECT_FALSE(fs::exists(path("r")));
}

TEST_F(CliReportTest, ACorruptDatabaseOrAMissingBatchFolderExitsOneNamingIt) {
  writeTextFileAtomic(path("bad.sqlite"), std::string(4096, 'x'));
  EXPECT_EQ(cli("report --db " + arg("bad.sqlite") + " --out " + arg("r")), 1);
  EXPECT_NE(m_err.find("bad.sqlite"), std::string::npos) << m_err;
  EXPECT_EQ(cli("report --batch " + arg("nothing") + " --out " + arg("r2")), 1);
  EXPECT_NE(m_err.find("nothing"), std::string::npos) << m_err;
}

TEST_F(CliReportTest, ChoosesTheStudyByNameWhenTheDatabaseHoldsSeveral) {
  {
    store::StudyDatabase db(path("two.sqlite").string());
    test::createSyntheticStudy(db, "First");
    db.createStudy("Second", 2, test::syntheticParameters().toJson().dump(), "consent:default");
  }
  EXPECT_EQ(cli("report --db " + arg("two.sqlite") + " --out " + arg("r")), 2);
  EXPECT_NE(m_err.find("--study"), std::string::npos) << m_err;
  ASSERT_EQ(cli("report --db " + arg("two.sqlite") + " --study First --out " + arg("r")), 0)
      << m_err;
  EXPECT_EQ(summaryRows(path("r") / "conditions_summary.csv").size(), 20u);
}

TEST_F(CliReportTest, BadArgumentsExitTwo) {
  EXPECT_EQ(cli("report --out " + arg("r")), 2);
  EXPECT_EQ(cli("report --db a --batch b --out " + arg("r")), 2);
  EXPECT_EQ(cli("report --batch b"), 2);
  EXPECT_EQ(cli("report --batch b --study X --out " + arg("r")), 2);
}

// The fault suite's divergence in the report: runs of a batch that diverged (alphaV = 20: six
// of eight) are excluded, with the step and the value, and said to have diverged.
TEST_F(CliReportTest, ARunThatDivergedIsExcludedAndSaidToHaveDiverged) {
  ASSERT_EQ(cli("batch --conditions simC,simCF --runs 4 --steps 900 --set maeTailSteps=400 "
                "--set alphaV=20 --out " +
                arg("b")),
            7)
      << m_err;
  ASSERT_EQ(cli("report --batch " + arg("b") + " --out " + arg("r")), 0) << m_err;
  EXPECT_NE(m_err.find("6 diverged"), std::string::npos) << m_err;
  const std::string md = readTextFile(path("r") / "summary.md");
  EXPECT_NE(md.find("**6 runs diverged**"), std::string::npos) << md;
  EXPECT_NE(md.find("| diverged | diverged at step "), std::string::npos) << md;
  const CsvTable perRun = readCsvFile((path("r") / "per_run.csv").string());
  EXPECT_EQ(perRun.rows.size(), 2u);  // seed 3 of each condition stayed finite
}

// --force never deletes what the report did not write: the user's own summary.md, where the
// report's would go, stops it with the file's name, and the folder is left as it was.
TEST_F(CliReportTest, ForceRefusesToReplaceTheUsersOwnFileOfAReportFilesName) {
  makeStudy();
  ASSERT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r")), 0) << m_err;
  writeTextFileAtomic(path("r") / "summary.md", "my own summary");
  EXPECT_EQ(cli("report --db " + arg("study.sqlite") + " --out " + arg("r") + " --force"), 2);
  EXPECT_NE(m_err.find("summary.md"), std::string::npos) << m_err;
  EXPECT_NE(m_err.find("was not changed"), std::string::npos) << m_err;
  EXPECT_EQ(readTextFile(path("r") / "summary.md"), "my own summary");
  EXPECT_TRUE(fs::exists(path("r") / "fig1_mae_over_time.png"));
}

}  // namespace
}  // namespace acrl
