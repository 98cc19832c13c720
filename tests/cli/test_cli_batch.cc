// acrl-cli batch and merge, run as a separate process.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/json.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

struct CliResult {
  int code = -1;  ///< exit status, or -1 if the process did not exit normally
  std::string out;
  std::string err;
};

std::string quoted(const std::string& text) { return "'" + text + "'"; }

// Runs `acrl-cli ARGS` with stdout and stderr captured into files under `scratch`.
CliResult runCli(const std::string& args, const fs::path& scratch) {
  const fs::path outFile = scratch / "cli-stdout.txt";
  const fs::path errFile = scratch / "cli-stderr.txt";
  const std::string command = quoted(ACRL_CLI_PATH) + " " + args + " >" + quoted(outFile.string()) +
                              " 2>" + quoted(errFile.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  if (status != -1 && WIFEXITED(status)) result.code = WEXITSTATUS(status);
  result.out = readTextFile(outFile);
  result.err = readTextFile(errFile);
  return result;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A scratch folder with a "cap" subfolder for the captured streams.
class CliTest : public ::testing::Test {
 protected:
  CliTest() { fs::create_directory(m_dir / "cap"); }
  CliResult cli(const std::string& args) { return runCli(args, m_dir / "cap"); }
  fs::path path(const std::string& name) const { return m_dir / name; }
  std::string arg(const std::string& name) const { return quoted(path(name).string()); }

  // A valid batch command line for a tiny sweep into `out`, plus `extra`.
  std::string tinyBatch(const std::string& out, const std::string& extra = "") const {
    return "batch --conditions simC,simCF --runs 2 --steps 900 --set maeTailSteps=400 --out " +
           arg(out) + (extra.empty() ? "" : " " + extra);
  }

  test::TempDir m_dir{"acrl-cli"};
};

// A naive reader of a per-step CSV: mean |error_rad| over its last `tail` rows.
double tailMae(const fs::path& file, std::size_t tail) {
  std::istringstream in(readTextFile(file));
  std::string line;
  std::getline(in, line);
  std::size_t column = 0;
  {
    std::istringstream header(line);
    std::string name;
    while (std::getline(header, name, ',') && name != "error_rad") ++column;
  }
  std::vector<double> errors;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string field;
    for (std::size_t i = 0; i <= column; ++i) std::getline(fields, field, ',');
    errors.push_back(std::strtod(field.c_str(), nullptr));
  }
  if (errors.size() < tail) return NAN;
  double sum = 0.0;
  for (std::size_t i = errors.size() - tail; i < errors.size(); ++i) sum += std::fabs(errors[i]);
  return sum / static_cast<double>(tail);
}

// Columns `a` and `b` of every row of a per-step CSV, by their header names.
std::vector<std::pair<double, double>> twoColumns(const fs::path& file, const std::string& a,
                                                  const std::string& b) {
  std::istringstream in(readTextFile(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  const auto index = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t ia = index(a), ib = index(b);
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(field);
    if (ia < fields.size() && ib < fields.size())
      rows.emplace_back(std::strtod(fields[ia].c_str(), nullptr),
                        std::strtod(fields[ib].c_str(), nullptr));
  }
  return rows;
}

// (condition, seed) of every record of a runs.csv
std::multiset<std::pair<std::string, std::string>> runKeys(const fs::path& runsCsv) {
  std::istringstream in(readTextFile(runsCsv));
  std::string line;
  std::getline(in, line);  // header: condition,run,seed,...
  std::multiset<std::pair<std::string, std::string>> keys;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string condition, run, seed;
    std::getline(fields, condition, ',');
    std::getline(fields, run, ',');
    std::getline(fields, seed, ',');
    keys.insert({condition, seed});
  }
  return keys;
}

std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(CliTest, BatchHelpExitsZeroAndDescribesConditions) {
  const CliResult r = cli("batch --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "--conditions")) << r.out;
  EXPECT_TRUE(contains(r.out, "--out")) << r.out;
}

TEST_F(CliTest, NoCommandExitsWithUsageError) {
  const CliResult r = cli("");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "Usage")) << r.err;
}

TEST_F(CliTest, UnknownCommandExitsWithUsageError) {
  const CliResult r = cli("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "frobnicate")) << r.err;
}

TEST_F(CliTest, UnknownConditionExitsWithUsageError) {
  const CliResult r = cli("batch --conditions simC,simX --runs 1 --steps 900 --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "unknown condition")) << r.err;
  EXPECT_TRUE(contains(r.err, "simX")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, ZeroRunsExitsWithUsageError) {
  const CliResult r = cli("batch --conditions simC --runs 0 --steps 900 --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--runs")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, NonNumericRunsExitsWithUsageError) {
  const CliResult r = cli("batch --conditions simC --runs abc --steps 900 --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--runs")) << r.err;
  EXPECT_TRUE(contains(r.err, "abc")) << r.err;
}

TEST_F(CliTest, ShardIndexAboveCountExitsWithUsageError) {
  const CliResult r = cli(tinyBatch("out", "--shard 5/4"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--shard")) << r.err;
  EXPECT_TRUE(contains(r.err, "5/4")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, UnknownParameterKeyExitsWithUsageError) {
  const CliResult r = cli(tinyBatch("out", "--set nosuchkey=1"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "nosuchkey")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, OutOfRangeParameterExitsWithUsageError) {
  const CliResult r = cli(tinyBatch("out", "--set smear=2"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "smear")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, UnreadableParameterValueExitsWithUsageError) {
  const CliResult r = cli(tinyBatch("out", "--set smear=lots"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "lots")) << r.err;
}

TEST_F(CliTest, MissingOutExitsWithUsageError) {
  const CliResult r = cli("batch --conditions simC --runs 1 --steps 900");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
}

// "--out=" gives an empty path: a usage error, and nothing is written into the current folder.
// The command runs inside a scratch folder so that a regression only writes there.
TEST_F(CliTest, EmptyOutValueExitsWithUsageError) {
  fs::create_directory(path("cwd"));
  writeTextFileAtomic(path("cwd") / "runs.csv", "mine");
  const std::string cap = (path("cap")).string();
  const std::string command = "cd " + arg("cwd") + " && " + quoted(ACRL_CLI_PATH) +
                              " batch --conditions simC --runs 1 --steps 900 --no-steps --out= >" +
                              quoted(cap + "/o.txt") + " 2>" + quoted(cap + "/e.txt");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_TRUE(contains(readTextFile(cap + "/e.txt"), "--out")) << readTextFile(cap + "/e.txt");
  EXPECT_EQ(readTextFile(path("cwd") / "runs.csv"), "mine");
}

TEST_F(CliTest, UnknownOptionExitsWithUsageError) {
  const CliResult r = cli(tinyBatch("out", "--frobnicate"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--frobnicate")) << r.err;
}

TEST_F(CliTest, ExistingOutWithoutForceExitsWithUsageErrorAndLeavesFolder) {
  fs::create_directory(path("out"));
  writeTextFileAtomic(path("out") / "runs.csv", "mine");
  const CliResult r = cli(tinyBatch("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--force")) << r.err;
  EXPECT_EQ(filesUnder(path("out")), std::vector<std::string>{"runs.csv"});
  EXPECT_EQ(readTextFile(path("out") / "runs.csv"), "mine");
}

TEST_F(CliTest, ExistingOutWithForceIsReplaced) {
  fs::create_directory(path("out"));
  writeTextFileAtomic(path("out") / "runs.csv", "mine");
  const CliResult r = cli(tinyBatch("out", "--force"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runKeys(path("out") / "runs.csv").size(), 4u);
}

TEST_F(CliTest, TinyBatchExitsZeroAndWritesSummaryJson) {
  const CliResult r = cli(tinyBatch("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const JsonValue json = parseJson(readTextFile(path("out") / "summary.json"));
  EXPECT_EQ(json.at("conditions").at("simC").at("runs").asNumber(), 2.0);
  EXPECT_EQ(json.at("conditions").at("simCF").at("runs").asNumber(), 2.0);
  EXPECT_EQ(json.at("parameters").at("steps").asNumber(), 900.0);
  EXPECT_EQ(json.at("parameters").at("maeTailSteps").asNumber(), 400.0);
}

TEST_F(CliTest, TinyBatchSummaryMedianIsMeanOfTwoRecomputedRunMaes) {
  const CliResult r = cli(tinyBatch("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const JsonValue json = parseJson(readTextFile(path("out") / "summary.json"));
  for (const std::string code : {"simC", "simCF"}) {
    const double a = tailMae(path("out") / "runs" / (code + "-seed1.csv"), 400);
    const double b = tailMae(path("out") / "runs" / (code + "-seed2.csv"), 400);
    EXPECT_DOUBLE_EQ(json.at("conditions").at(code).at("mae").at("median").asNumber(), (a + b) / 2)
        << code;
  }
}

// The harder task variant end to end: outside the 0.05 rad band the MDP reward is
// -constantPunishment at every error, where the paper's is -|error|.
TEST_F(CliTest, ConstantPunishmentGivesTheSameRewardAtEveryErrorOutsideTheBand) {
  ASSERT_EQ(cli(tinyBatch("paper")).code, 0);
  const CliResult r =
      cli(tinyBatch("constant", "--set punishment=constant --set constantPunishment=0.7"));
  ASSERT_EQ(r.code, 0) << r.err;
  const JsonValue json = parseJson(readTextFile(path("constant") / "summary.json"));
  EXPECT_EQ(json.at("parameters").at("punishment").asString(), "constant");
  int outside = 0;
  for (const auto& [error, reward] :
       twoColumns(path("constant") / "runs" / "simC-seed1.csv", "error_rad", "reward_mdp")) {
    if (std::fabs(std::fabs(error) - 0.05) < 1e-4) continue;  // the CSV rounds the error
    if (std::fabs(error) < 0.05) {
      EXPECT_EQ(reward, 1.0);
    } else {
      EXPECT_EQ(reward, -0.7) << "error " << error;
      ++outside;
    }
  }
  EXPECT_GT(outside, 100);
  for (const auto& [error, reward] :
       twoColumns(path("paper") / "runs" / "simC-seed1.csv", "error_rad", "reward_mdp"))
    if (std::fabs(error) >= 0.05 + 1e-4) {
      EXPECT_NEAR(reward, -std::fabs(error), 1e-6);
    }
}

TEST_F(CliTest, TinyBatchRunsTwoSeedsPerCondition) {
  const CliResult r = cli(tinyBatch("out", "--jobs 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runKeys(path("out") / "runs.csv"),
            (std::multiset<std::pair<std::string, std::string>>{
                {"simC", "1"}, {"simC", "2"}, {"simCF", "1"}, {"simCF", "2"}}));
}

TEST_F(CliTest, SeedOptionShiftsTheSeeds) {
  const CliResult r = cli(tinyBatch("out", "--seed 10 --no-steps"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runKeys(path("out") / "runs.csv"),
            (std::multiset<std::pair<std::string, std::string>>{
                {"simC", "10"}, {"simC", "11"}, {"simCF", "10"}, {"simCF", "11"}}));
}

TEST_F(CliTest, NoStepsWritesNoPerRunCsvs) {
  const CliResult r = cli(tinyBatch("out", "--no-steps"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_empty(path("out") / "runs"));
  EXPECT_TRUE(fs::exists(path("out") / "summary.json"));
}

TEST_F(CliTest, SetSmearIsRecordedInParametersTxt) {
  const CliResult r = cli(tinyBatch("out", "--set smear=0.99 --no-steps"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string params = readTextFile(path("out") / "parameters.txt");
  EXPECT_TRUE(contains("\n" + params, "\nsmear=0.99\n")) << params;
}

TEST_F(CliTest, ParamsFileIsReadAndSetOverridesIt) {
  writeTextFileAtomic(path("p.txt"), "# tiny\nsmear=0.5\ngamma=0.8\n");
  const CliResult r =
      cli(tinyBatch("out", "--params " + arg("p.txt") + " --set smear=0.25 --no-steps"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string params = "\n" + readTextFile(path("out") / "parameters.txt");
  EXPECT_TRUE(contains(params, "\nsmear=0.25\n")) << params;
  EXPECT_TRUE(contains(params, "\ngamma=0.8\n")) << params;
}

TEST_F(CliTest, MergedShardsHoldEveryRunOnce) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/2")).code, 0);
  ASSERT_EQ(cli(tinyBatch("s2", "--shard 2/2")).code, 0);
  const CliResult r = cli("merge --out " + arg("m") + " " + arg("s1") + " " + arg("s2"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runKeys(path("m") / "runs.csv"),
            (std::multiset<std::pair<std::string, std::string>>{
                {"simC", "1"}, {"simC", "2"}, {"simCF", "1"}, {"simCF", "2"}}));
}

TEST_F(CliTest, MergeOfTheSameShardTwiceExitsWithUsageError) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/2")).code, 0);
  const CliResult r = cli("merge --out " + arg("m") + " " + arg("s1") + " " + arg("s1"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "repeats shard 1/2")) << r.err;
  EXPECT_FALSE(fs::exists(path("m")));
}

TEST_F(CliTest, MergeOfAnIncompleteSweepNamesTheMissingShards) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/3")).code, 0);
  ASSERT_EQ(cli(tinyBatch("s3", "--shard 3/3")).code, 0);
  const CliResult r = cli("merge --out " + arg("m") + " " + arg("s1") + " " + arg("s3"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "missing")) << r.err;
  EXPECT_TRUE(contains(r.err, "2/3")) << r.err;
  EXPECT_FALSE(fs::exists(path("m")));
}

TEST_F(CliTest, MergeOfShardsFromDifferentSeedsIsRefused) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/2 --seed 1")).code, 0);
  ASSERT_EQ(cli(tinyBatch("s2", "--shard 2/2 --seed 100")).code, 0);
  const CliResult r = cli("merge --out " + arg("m") + " " + arg("s1") + " " + arg("s2"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "another sweep")) << r.err;
}

TEST_F(CliTest, TrailingCommaInConditionsIsAUsageError) {
  const CliResult r = cli("batch --conditions simC, --runs 1 --steps 900 --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "empty entry")) << r.err;
}

TEST_F(CliTest, MergeIntoOneOfItsShardsIsRefusedAndTheShardSurvives) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/2")).code, 0);
  ASSERT_EQ(cli(tinyBatch("s2", "--shard 2/2")).code, 0);
  const CliResult r = cli("merge --force --out " + arg("s1") + " " + arg("s1") + " " + arg("s2"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "new folder")) << r.err;
  EXPECT_TRUE(fs::exists(path("s1") / "runs.csv"));
  EXPECT_FALSE(fs::is_empty(path("s1") / "runs"));
}

TEST_F(CliTest, MergeOfShardsOfDifferentConditionsIsRefused) {
  ASSERT_EQ(cli("batch --conditions simC --runs 2 --steps 900 --shard 1/2 --out " + arg("s1")).code,
            0);
  ASSERT_EQ(
      cli("batch --conditions simCF --runs 2 --steps 900 --shard 2/2 --out " + arg("s2")).code, 0);
  const CliResult r = cli("merge --out " + arg("m") + " " + arg("s1") + " " + arg("s2"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "conditions")) << r.err;
  EXPECT_FALSE(fs::exists(path("m")));
}

TEST_F(CliTest, NonFiniteParametersAreUsageErrors) {
  for (const char* set :
       {"initialAngleRad=nan", "stepMs=inf", "rewardValue=nan", "jointMinRad=-inf"}) {
    const CliResult r = cli("batch --conditions simC --runs 1 --steps 20 --set " +
                            std::string(set) + " --out " + arg("out"));
    EXPECT_EQ(r.code, 2) << set;
    EXPECT_TRUE(contains(r.err, "finite")) << set << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, OversizedTileCodingIsAUsageError) {
  const CliResult r =
      cli("batch --conditions simC --runs 1 --steps 20 --set numTilings=1000 "
          "--set resolutions=1000 --out " +
          arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "2^24")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, AModelFileWithoutTheSimbodyArmIsAUsageError) {
  const CliResult r = cli(
      "batch --conditions simC --runs 1 --steps 20 --model /nonexistent.json --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "simbody")) << r.err;
}

TEST_F(CliTest, ParamsFileErrorsNameTheFile) {
  { std::ofstream(path("p.txt")) << "smear=0.5\nfoo=1\n"; }
  const CliResult r = cli("batch --conditions simC --runs 1 --steps 20 --params " + arg("p.txt") +
                          " --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "p.txt")) << r.err;
  EXPECT_TRUE(contains(r.err, "line 2")) << r.err;
}

TEST_F(CliTest, MergeWithoutOutExitsWithUsageError) {
  const CliResult r = cli("merge " + arg("s1"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
}

TEST_F(CliTest, HumanConditionWithoutControlScriptExitsWithUsageError) {
  const CliResult r = cli("batch --conditions C --runs 1 --steps 900 --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "control signal")) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliTest, HumanConditionWithControlScriptSucceeds) {
  std::string script = "signal\n";
  for (int i = 0; i < 900; ++i) script += std::to_string(0.25 + 0.001 * (i % 100)) + "\n";
  writeTextFileAtomic(path("control.csv"), script);
  const CliResult r = cli("batch --conditions C --runs 1 --steps 900 --control-script " +
                          arg("control.csv") + " --out " + arg("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runKeys(path("out") / "runs.csv"),
            (std::multiset<std::pair<std::string, std::string>>{{"C", "1"}}));
}

TEST_F(CliTest, ShortControlScriptExitsWithUsageError) {
  writeTextFileAtomic(path("control.csv"), "signal\n0.1\n0.2\n");
  const CliResult r = cli("batch --conditions C --runs 1 --steps 900 --control-script " +
                          arg("control.csv") + " --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "900")) << r.err;
}

TEST_F(CliTest, ControlScriptWithoutSignalColumnExitsWithUsageError) {
  writeTextFileAtomic(path("control.csv"), "value\n0.1\n");
  const CliResult r = cli("batch --conditions C --runs 1 --steps 900 --control-script " +
                          arg("control.csv") + " --out " + arg("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "signal")) << r.err;
}

TEST_F(CliTest, BatchSaysTheKinematicArmIsItsDefaultAndTheStudiosIsSimbody) {
  const CliResult help = cli("batch --help");
  EXPECT_TRUE(contains(help.out, "use the kinematic arm")) << help.out;
  EXPECT_TRUE(contains(help.out, "run the simbody arm")) << help.out;
  const CliResult r =
      cli("batch --conditions simC --runs 1 --steps 50 --no-steps --out " + arg("k"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "kinematic arm is the batch default")) << r.err;
  EXPECT_EQ(
      parseJson(readTextFile(path("k") / "summary.json")).at("parameters").at("arm").asString(),
      "kinematic");
  const CliResult s =
      cli("batch --conditions simC --runs 1 --steps 50 --no-steps --arm simbody --out " + arg("s"));
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_FALSE(contains(s.err, "batch default")) << s.err;
}

// The fault suite's divergence: a step size a thousand times too large (alphaV = 100) makes
// the agent's values overflow within a few hundred steps. Every run stops there, is marked
// diverged in runs.csv and summary.json, is left out of the summary, and the batch exits 7.
TEST_F(CliTest, DivergedRunsAreMarkedAndTheBatchExitsSeven) {
  const CliResult r = cli(tinyBatch("out", "--set alphaV=100"));
  EXPECT_EQ(r.code, 7) << r.err;
  EXPECT_TRUE(contains(r.err, "4 runs diverged")) << r.err;
  EXPECT_TRUE(contains(r.err, "sim(C) run 0 (seed 1) diverged at step ")) << r.err;
  EXPECT_TRUE(contains(r.out, "diverged")) << r.out;
  const std::string runs = readTextFile(path("out") / "runs.csv");
  EXPECT_TRUE(contains(runs.substr(0, runs.find('\n')), "status,diverged_step,diverged_value"))
      << runs;
  EXPECT_FALSE(contains(runs, ",complete,")) << runs;
  const JsonValue summary = parseJson(readTextFile(path("out") / "summary.json"));
  EXPECT_EQ(summary.at("diverged_runs").asArray().size(), 4u);
  EXPECT_EQ(summary.at("conditions").at("simCF").at("diverged").asNumber(), 2);
  // no NaN was passed off as a step: each per-step CSV ends at the step that diverged
  const std::string first = readTextFile(path("out") / "runs" / "simC-seed1.csv");
  EXPECT_LT(std::count(first.begin(), first.end(), '\n'), 900) << "the run did not stop";
  // the exit status is documented
  const CliResult help = cli("batch --help");
  EXPECT_TRUE(contains(help.out, "7  done, but a run diverged")) << help.out;
}

TEST_F(CliTest, ARunThatStaysFiniteIsCompleteAndTheBatchExitsZero) {
  const CliResult r = cli(tinyBatch("out"));
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string runs = readTextFile(path("out") / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n') - 1,
            static_cast<long>(runKeys(path("out") / "runs.csv").size()));
  EXPECT_TRUE(contains(runs, ",complete,,")) << runs;
}

// The fault suite's kill -9 of a batch replacing an earlier one: the earlier folder stays as
// it was, nothing half-written appears under its name, and the temporary folder left behind is
// named after the folder and the process; the next batch into the folder removes it and says so.
TEST_F(CliTest, AKilledBatchLeavesTheEarlierResultsAndItsLeftoverIsCleanedNextTime) {
  ASSERT_EQ(cli(tinyBatch("out")).code, 0);
  std::map<std::string, std::string> before;
  for (const std::string& f : filesUnder(path("out")))
    if (fs::is_regular_file(path("out") / f)) before[f] = readTextFile(path("out") / f);

  const std::string out = path("out").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(ACRL_CLI_PATH, "acrl-cli", "batch", "--conditions", "simC,simCF", "--runs", "2000",
            "--steps", "2000", "--force", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  const fs::path leftover = path(".out.partial-" + std::to_string(pid));
  bool writing = false;  // until a run's CSV is in the temporary folder
  for (int i = 0; i < 600 && !writing; ++i) {
    std::error_code ec;
    writing = fs::exists(leftover / "runs" / "simC-seed2.csv", ec);
    if (!writing) ::usleep(50000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ASSERT_TRUE(writing) << "the batch never wrote into " << leftover;

  std::map<std::string, std::string> after;
  for (const std::string& f : filesUnder(path("out")))
    if (fs::is_regular_file(path("out") / f)) after[f] = readTextFile(path("out") / f);
  EXPECT_TRUE(after == before) << "the earlier results changed";
  EXPECT_TRUE(fs::is_directory(leftover));
  EXPECT_FALSE(fs::exists(leftover / ".acrl-manifest"));  // never finished

  const CliResult r = cli(tinyBatch("out", "--force"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "removed " + leftover.string())) << r.err;
  EXPECT_FALSE(fs::exists(leftover));
}

// --force replaces the files a batch wrote and keeps the user's, in runs/ too.
TEST_F(CliTest, ForceKeepsTheUsersOwnFilesInTheFolderAndInRuns) {
  ASSERT_EQ(cli(tinyBatch("out")).code, 0);
  writeTextFileAtomic(path("out") / "runs" / "my-notes.txt", "mine");
  writeTextFileAtomic(path("out") / "analysis.R", "my script");
  const CliResult r = cli(tinyBatch("out", "--force --seed 5"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readTextFile(path("out") / "runs" / "my-notes.txt"), "mine");
  EXPECT_EQ(readTextFile(path("out") / "analysis.R"), "my script");
  EXPECT_FALSE(fs::exists(path("out") / "runs" / "simC-seed1.csv"));  // the earlier batch's
  EXPECT_TRUE(fs::exists(path("out") / "runs" / "simC-seed6.csv"));
  EXPECT_TRUE(contains(r.err, "kept 2 file(s)")) << r.err;
}

TEST_F(CliTest, MergeForceKeepsTheUsersOwnFiles) {
  ASSERT_EQ(cli(tinyBatch("s1", "--shard 1/2")).code, 0);
  ASSERT_EQ(cli(tinyBatch("s2", "--shard 2/2")).code, 0);
  const std::string merge = "merge --out " + arg("m") + " " + arg("s1") + " " + arg("s2");
  ASSERT_EQ(cli(merge).code, 0);
  writeTextFileAtomic(path("m") / "runs" / "mine.csv", "mine");
  EXPECT_EQ(cli(merge + " --force").code, 0);
  EXPECT_EQ(readTextFile(path("m") / "runs" / "mine.csv"), "mine");
  EXPECT_EQ(runKeys(path("m") / "runs.csv").size(), 4u);
}

}  // namespace
}  // namespace acrl
