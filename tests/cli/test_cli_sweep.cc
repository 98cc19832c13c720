// acrl-cli sweep plan, run, status and collect, run as separate processes: a sweep's runs are
// batch's runs, two processes share a sweep without running a task twice, a failed task is
// reported and rerun, and collect writes its tables and figures only when every task is done.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string quoted(const std::string& text) { return "'" + text + "'"; }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class CliSweepTest : public ::testing::Test {
 protected:
  CliSweepTest() { fs::create_directory(m_dir.path() / "cap"); }

  // `acrl-cli ARGS`, its streams captured
  CliResult cli(const std::string& args) {
    const fs::path out = m_dir.path() / "cap" / "out.txt", err = m_dir.path() / "cap" / "err.txt";
    const std::string command = quoted(ACRL_CLI_PATH) + " " + args + " >" + quoted(out.string()) +
                                " 2>" + quoted(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    CliResult r;
    if (status != -1 && WIFEXITED(status)) r.code = WEXITSTATUS(status);
    r.out = readTextFile(out);
    r.err = readTextFile(err);
    return r;
  }
  fs::path path(const std::string& name) const { return m_dir.path() / name; }
  std::string arg(const std::string& name) const { return quoted(path(name).string()); }

  // a plan of short runs: smear 0.1, 0.5 x simC, simCF x `runs` seeds from 3
  CliResult plan(const std::string& dir, int runs, const std::string& extra = "") {
    return cli("sweep plan --grid smear=0.1,0.5 --conditions simC,simCF --runs " +
               std::to_string(runs) + " --seed 3 --steps 900 --set maeTailSteps=400 --out " +
               arg(dir) + (extra.empty() ? "" : " " + extra));
  }

  test::TempDir m_dir{"acrl-cli-sweep"};
};

TEST_F(CliSweepTest, ASweepsRunsAreBatchsRunsForTheSameParametersAndSeeds) {
  ASSERT_EQ(plan("sw", 2).code, 0);
  const CliResult run = cli("sweep run " + arg("sw") + " --jobs 2");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "8 tasks: 8 run, 0 failed")) << run.out;
  ASSERT_EQ(cli("sweep collect " + arg("sw")).code, 0);
  const CliResult batch =
      cli("batch --conditions simC,simCF --runs 2 --seed 3 --steps 900 --set maeTailSteps=400 "
          "--set smear=0.5 --no-steps --out " +
          arg("batch"));
  ASSERT_EQ(batch.code, 0) << batch.err;

  const CsvTable sweep = readCsvFile(path("sw/results/runs.csv").string());
  const CsvTable ref = readCsvFile(path("batch/runs.csv").string());
  ASSERT_EQ(sweep.rows.size(), 8u);
  ASSERT_EQ(ref.rows.size(), 4u);
  std::map<std::string, std::size_t> byRun;  // condition and seed -> batch row
  for (std::size_t i = 0; i < ref.rows.size(); ++i)
    byRun[ref.rows[i][ref.column("condition", "")] + "/" + ref.rows[i][ref.column("seed", "")]] = i;
  int compared = 0;
  for (const auto& row : sweep.rows) {
    if (row[sweep.column("smear", "")] != "0.5") continue;
    const auto& b = ref.rows.at(
        byRun.at(row[sweep.column("condition", "")] + "/" + row[sweep.column("seed", "")]));
    for (const char* column :
         {"mae_rad", "mae_first1000_rad", "emg_error", "feedback_count", "reward_count",
          "punish_count", "refused_count", "convergence_step", "status"})
      EXPECT_EQ(row[sweep.column(column, "")], b[ref.column(column, "")]) << column;
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

TEST_F(CliSweepTest, TwoProcessesOnTheSameTasksRunEachOnce) {
  ASSERT_EQ(plan("sw", 10).code, 0);  // 40 tasks
  const std::string one = quoted(ACRL_CLI_PATH) + " sweep run " + arg("sw") + " --tasks 1-40";
  const std::string both = "(" + one + " >" + arg("a.txt") + " 2>/dev/null & " + one + " >" +
                           arg("b.txt") + " 2>/dev/null & wait)";
  ASSERT_EQ(std::system(both.c_str()), 0);
  // each process says "40 tasks: N run, 0 failed"
  int ran = 0;
  for (const char* name : {"a.txt", "b.txt"}) {
    const std::string text = readTextFile(path(name));
    const std::size_t at = text.find("40 tasks: ");
    ASSERT_NE(at, std::string::npos) << text;
    const std::size_t number = at + std::string("40 tasks: ").size();
    const std::size_t end = text.find(" run, 0 failed", number);
    ASSERT_NE(end, std::string::npos) << text;
    ran += std::stoi(text.substr(number, end - number));
  }
  EXPECT_EQ(ran, 40);  // no task run twice, none left out
  for (const auto& entry : fs::directory_iterator(path("sw/tasks"))) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.size(), 11u) << name;  // NNNNNN.json only: no claim, no temporary file left
    EXPECT_NO_THROW(parseJson(readTextFile(entry.path()))) << name;
  }
  const CliResult status = cli("sweep status " + arg("sw"));
  EXPECT_EQ(status.code, 0);
  EXPECT_TRUE(contains(status.out, "40 tasks: 40 done, 0 failed, 0 running, 0 missing"))
      << status.out;
}

TEST_F(CliSweepTest, AFailedTaskIsReportedByStatusAndRerun) {
  ASSERT_EQ(plan("sw", 1).code, 0);
  const fs::path planFile = path("sw/plan.json");
  std::string text = readTextFile(planFile);
  const std::size_t at = text.find("\"smear\": \"0.5\"", text.find("\"task\": 3,"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"smear\": \"7.5\"");  // outside [0, 1]: the run refuses to start
  writeTextFileAtomic(planFile, text);

  const CliResult run = cli("sweep run " + arg("sw"));
  EXPECT_EQ(run.code, 8);
  EXPECT_TRUE(contains(run.out, "4 tasks: 3 run, 1 failed")) << run.out;
  const CliResult status = cli("sweep status " + arg("sw"));
  EXPECT_EQ(status.code, 8);
  EXPECT_TRUE(contains(status.out, "4 tasks: 3 done, 1 failed, 0 running, 0 missing"))
      << status.out;
  EXPECT_TRUE(contains(status.out, "task 3 failed: ")) << status.out;
  EXPECT_TRUE(contains(status.out, "smear")) << status.out;
  const CliResult collect = cli("sweep collect " + arg("sw"));
  EXPECT_EQ(collect.code, 2);
  EXPECT_TRUE(contains(collect.err, "1 failed (3)")) << collect.err;

  text.replace(at, 14, "\"smear\": \"0.5\"");
  writeTextFileAtomic(planFile, text);
  const CliResult again = cli("sweep run " + arg("sw"));
  EXPECT_EQ(again.code, 0);
  EXPECT_TRUE(contains(again.out, "4 tasks: 1 run, 0 failed, 3 done before")) << again.out;
  EXPECT_EQ(cli("sweep status " + arg("sw")).code, 0);
}

TEST_F(CliSweepTest, CollectWritesTablesAndFiguresOnceEveryTaskIsDone) {
  ASSERT_EQ(plan("sw", 2, "--grid thresholdRad=lin:0.04:0.08:2 --keep-steps").code, 0);
  const CliResult early = cli("sweep collect " + arg("sw"));
  EXPECT_EQ(early.code, 2);
  EXPECT_TRUE(contains(early.err, "16 task(s) missing (1, 2, 3, 4, 5, ...)")) << early.err;
  EXPECT_FALSE(fs::exists(path("sw/results")));
  const CliResult status = cli("sweep status " + arg("sw"));
  EXPECT_EQ(status.code, 8);
  EXPECT_TRUE(contains(status.out, "16 tasks: 0 done, 0 failed, 0 running, 16 missing"));

  ASSERT_EQ(cli("sweep run " + arg("sw") + " --tasks 1-9").code, 0);
  ASSERT_EQ(cli("sweep run " + arg("sw") + " --tasks 10-16 --jobs 2").code, 0);
  EXPECT_TRUE(fs::exists(path("sw/steps/000016.csv")));  // --keep-steps
  const CliResult collect = cli("sweep collect " + arg("sw") + " --out " + arg("res"));
  ASSERT_EQ(collect.code, 0) << collect.err;
  for (const char* file :
       {"runs.csv", "points.csv", "mae_vs_smear.png", "mae_vs_smear.pdf", "mae_vs_thresholdRad.png",
        "heatmap_smear_thresholdRad_simC.png", "heatmap_smear_thresholdRad_simCF.pdf"})
    EXPECT_TRUE(fs::exists(path("res") / file)) << file;
  EXPECT_EQ(readTextFile(path("res/mae_vs_smear.png")).substr(1, 3), "PNG");
  EXPECT_EQ(readCsvFile(path("res/points.csv").string()).rows.size(), 8u);        // 4 points x 2
  EXPECT_EQ(cli("sweep collect " + arg("sw") + " --out " + arg("res")).code, 2);  // no --force
}

TEST_F(CliSweepTest, PlanRefusesAnExistingPlanUnknownKeysAndParticipantConditions) {
  ASSERT_EQ(plan("sw", 1).code, 0);
  const JsonValue json = parseJson(readTextFile(path("sw/plan.json")));
  EXPECT_EQ(json.at("task_count").asNumber(), 4);
  EXPECT_EQ(json.at("parameters").at("steps").asNumber(), 900);
  const CliResult again = plan("sw", 1);
  EXPECT_EQ(again.code, 2);
  EXPECT_TRUE(contains(again.err, "exists; pass --force")) << again.err;
  EXPECT_EQ(plan("sw", 1, "--force").code, 0);

  const CliResult key = cli("sweep plan --grid noSuchKey=1,2 --conditions simC --out " + arg("x"));
  EXPECT_EQ(key.code, 2);
  EXPECT_TRUE(contains(key.err, "noSuchKey")) << key.err;
  const CliResult range = cli("sweep plan --grid smear=0.5,3 --conditions simC --out " + arg("x"));
  EXPECT_EQ(range.code, 2);
  EXPECT_TRUE(contains(range.err, "invalid parameter smear")) << range.err;
  EXPECT_EQ(cli("sweep plan --grid smear=0.5 --conditions CF --out " + arg("x")).code, 2);
  EXPECT_EQ(cli("sweep plan --conditions simC --out " + arg("x")).code, 2);
  EXPECT_EQ(cli("sweep run " + arg("x")).code, 2);  // no plan there
  EXPECT_FALSE(fs::exists(path("x/plan.json")));
  const CliResult bare = cli("sweep");
  EXPECT_EQ(bare.code, 2);
  EXPECT_TRUE(contains(bare.err, "plan|run|status|collect"));
}

}  // namespace
}  // namespace acrl
