// acrl-cli power: its files, that a replication's test is the report's test of the same
// simulated study (written by demo-study with the replication's seed), determinism for a seed,
// the null check on the command line, and its refusals.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/csv.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

int cli(const std::string& args, const fs::path& dir) {
  const std::string command = "QT_QPA_PLATFORM=offscreen '" + std::string(ACRL_CLI_PATH) + "' " +
                              args + " >'" + (dir / "out.txt").string() + "' 2>'" +
                              (dir / "err.txt").string() + "'";
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string err(const fs::path& dir) { return readTextFile(dir / "err.txt"); }

// the field `column` of the first row of `table` whose fields match every key=value of `where`
std::string fieldOf(const CsvTable& table,
                    const std::vector<std::pair<std::string, std::string>>& where,
                    const std::string& column) {
  for (const auto& row : table.rows) {
    bool match = true;
    for (const auto& [key, value] : where) match = match && row[table.column(key, "")] == value;
    if (match) return row[table.column(column, "")];
  }
  ADD_FAILURE() << "no row of " << table.source << " matches";
  return {};
}

TEST(CliPower, WritesPowerCsvReplicationsAndTheCurve) {
  const test::TempDir dir("cli-power");
  const fs::path out = dir.path() / "power";
  ASSERT_EQ(cli("power --participants 5,4 --replications 3 --steps 300 --seed 5 --out '" +
                    out.string() + "'",
                dir.path()),
            0)
      << err(dir.path());
  const CsvTable power = readCsvFile((out / "power.csv").string());
  EXPECT_EQ(power.header, (std::vector<std::string>{"participants", "replications", "rejections",
                                                    "power", "wilson_low", "wilson_high"}));
  ASSERT_EQ(power.rows.size(), 2u);
  EXPECT_EQ(power.rows[0][0], "4");  // sorted
  EXPECT_EQ(power.rows[1][0], "5");
  for (const auto& row : power.rows) {
    EXPECT_EQ(row[1], "3");
    const int rejections = std::stoi(row[2]);
    EXPECT_DOUBLE_EQ(std::stod(row[3]), rejections / 3.0);
    EXPECT_LE(std::stod(row[4]), std::stod(row[3]));
    EXPECT_GE(std::stod(row[5]), std::stod(row[3]));
  }
  const CsvTable reps = readCsvFile((out / "replications.csv").string());
  EXPECT_EQ(reps.rows.size(), 6u);
  EXPECT_GT(fs::file_size(out / "power_curve.png"), 10000u);
  EXPECT_GT(fs::file_size(out / "power_curve.pdf"), 1000u);
  EXPECT_NE(readTextFile(out / "settings.txt").find("measure=feedback_count"), std::string::npos);
  EXPECT_EQ(err(dir.path()).find("figure:"), std::string::npos) << err(dir.path());
}

// The first replication's seed, given to demo-study, writes the same study; the report's
// statistics.csv then has the replication's statistic and p-value.
void expectTheReportsTest(const std::string& design, const std::string& measure,
                          const std::string& test, const std::string& conditions,
                          const std::string& pColumn) {
  const test::TempDir dir("cli-power-report");
  const fs::path out = dir.path() / "power";
  ASSERT_EQ(cli("power --participants 5 --replications 1 --steps 1000 --seed 9 " + design +
                    " --out '" + out.string() + "'",
                dir.path()),
            0)
      << err(dir.path());
  const CsvTable reps = readCsvFile((out / "replications.csv").string());
  ASSERT_EQ(reps.rows.size(), 1u);
  const std::string seed = reps.rows[0][reps.column("seed", "")];
  const fs::path db = dir.path() / "study.sqlite";
  ASSERT_EQ(cli("demo-study --db '" + db.string() +
                    "' --participants 5 --seeds 0 --steps 1000 "
                    "--population paper2017 --seed " +
                    seed,
                dir.path()),
            0)
      << err(dir.path());
  ASSERT_EQ(cli("report --db '" + db.string() + "' --out '" + (dir.path() / "r").string() + "'",
                dir.path()),
            0)
      << err(dir.path());
  const CsvTable stats = readCsvFile((dir.path() / "r" / "statistics.csv").string());
  const std::vector<std::pair<std::string, std::string>> row = {
      {"measure", measure}, {"test", test}, {"conditions", conditions}};
  EXPECT_EQ(fieldOf(stats, row, "n"), "5");
  EXPECT_EQ(reps.rows[0][reps.column("n", "")], "5");
  EXPECT_NEAR(std::stod(fieldOf(stats, row, "statistic")),
              std::stod(reps.rows[0][reps.column("statistic", "")]), 1e-9);
  EXPECT_NEAR(std::stod(fieldOf(stats, row, pColumn)),
              std::stod(reps.rows[0][reps.column("p", "")]), 1e-12);
}

TEST(CliPower, AReplicationsWilcoxonIsTheReportsOnTheSameStudy) {
  expectTheReportsTest("--measure feedback_count --test wilcoxon --pair CF,F", "feedback_count",
                       "wilcoxon", "CF|F", "p");
}

TEST(CliPower, AReplicationsFriedmanIsTheReportsOnTheSameStudy) {
  expectTheReportsTest("--measure mae --test friedman", "mae_rad", "friedman", "C|CF|F", "p_exact");
}

TEST(CliPower, TheSameSeedGivesTheSameFilesWhateverTheJobs) {
  const test::TempDir dir("cli-power-seed");
  const std::string common = "power --participants 4,6 --replications 4 --steps 300 --seed 21 ";
  ASSERT_EQ(cli(common + "--jobs 1 --out '" + (dir.path() / "a").string() + "'", dir.path()), 0);
  ASSERT_EQ(cli(common + "--jobs 2 --out '" + (dir.path() / "b").string() + "'", dir.path()), 0);
  for (const char* file : {"power.csv", "replications.csv"})
    EXPECT_EQ(readTextFile(dir.path() / "a" / file), readTextFile(dir.path() / "b" / file)) << file;
  ASSERT_EQ(cli("power --participants 4,6 --replications 4 --steps 300 --seed 22 --out '" +
                    (dir.path() / "c").string() + "'",
                dir.path()),
            0);
  EXPECT_NE(readTextFile(dir.path() / "a" / "replications.csv"),
            readTextFile(dir.path() / "c" / "replications.csv"));
}

// --null on the command line: the rejection rate stays in the binomial 99 % band around alpha,
// 0.05 ± 2.576 √(0.05 · 0.95 / 400) = [0.022, 0.078]
TEST(CliPower, TheNullCheckStaysInTheBandAroundAlpha) {
  const test::TempDir dir("cli-power-null");
  const fs::path out = dir.path() / "null";
  ASSERT_EQ(cli("power --null --participants 13 --replications 400 --steps 300 --jobs 2 --out '" +
                    out.string() + "'",
                dir.path()),
            0)
      << err(dir.path());
  const CsvTable power = readCsvFile((out / "power.csv").string());
  const double rate = std::stod(power.rows.at(0).at(3));
  EXPECT_GE(rate, 0.0219);
  EXPECT_LE(rate, 0.0781);
  EXPECT_NE(readTextFile(out / "settings.txt").find("null=yes"), std::string::npos);
}

TEST(CliPower, RefusesWhatTheReportDoesNotTest) {
  const test::TempDir dir("cli-power-usage");
  const std::string out = " --out '" + (dir.path() / "x").string() + "'";
  EXPECT_EQ(cli("power --test friedman --measure feedback_count" + out, dir.path()), 2);
  EXPECT_NE(err(dir.path()).find("Wilcoxon on C+F against F alone"), std::string::npos);
  EXPECT_EQ(cli("power --pair C,F" + out, dir.path()), 2);
  EXPECT_EQ(cli("power --participants 1,6" + out, dir.path()), 2);
  EXPECT_EQ(cli("power --measure speed" + out, dir.path()), 2);
  EXPECT_EQ(cli("power --population nobody" + out, dir.path()), 2);
  EXPECT_FALSE(fs::exists(dir.path() / "x"));
}

// --sweep: the replications as a sweep folder's tasks; run in two pieces and collected, they
// give the files of a run in one process with the same seed
TEST(CliPower, AsASweepGivesTheFilesOfARunHere) {
  const test::TempDir dir("cli-power-sweep");
  const std::string common = "power --participants 4,6 --replications 3 --steps 300 --seed 9 ";
  const fs::path here = dir.path() / "here", swept = dir.path() / "swept";
  ASSERT_EQ(cli(common + "--out '" + here.string() + "'", dir.path()), 0) << err(dir.path());
  ASSERT_EQ(cli(common + "--sweep --out '" + swept.string() + "'", dir.path()), 0)
      << err(dir.path());
  EXPECT_EQ(readTextFile(dir.path() / "out.txt"), (swept / "plan.json").string() + "\n");
  EXPECT_FALSE(fs::exists(swept / "power.csv"));  // nothing run yet
  const std::string folder = " '" + swept.string() + "'";
  EXPECT_EQ(cli("sweep status" + folder, dir.path()), 8);
  EXPECT_NE(readTextFile(dir.path() / "out.txt").find("6 tasks: 0 done"), std::string::npos);
  EXPECT_EQ(cli("sweep collect" + folder, dir.path()), 2);  // not finished
  ASSERT_EQ(cli("sweep run" + folder + " --tasks 1-4", dir.path()), 0) << err(dir.path());
  ASSERT_EQ(cli("sweep run" + folder + " --jobs 2", dir.path()), 0) << err(dir.path());
  ASSERT_EQ(cli("sweep collect" + folder, dir.path()), 0) << err(dir.path());
  for (const char* file : {"power.csv", "replications.csv", "settings.txt"})
    EXPECT_EQ(readTextFile(swept / "results" / file), readTextFile(here / file)) << file;
  EXPECT_TRUE(fs::exists(swept / "results" / "power_curve.png"));
  // an existing plan is kept without --force
  EXPECT_EQ(cli(common + "--sweep --out '" + swept.string() + "'", dir.path()), 2);
  EXPECT_NE(err(dir.path()).find("--force"), std::string::npos) << err(dir.path());
  // the job array's options are --slurm's
  EXPECT_EQ(cli(common + "--chunk 4 --out '" + (dir.path() / "y").string() + "'", dir.path()), 2);
  EXPECT_NE(err(dir.path()).find("--chunk is for --slurm"), std::string::npos);
}

}  // namespace
}  // namespace acrl
