// runBatch and mergeBatches on tiny real batches (900 steps, simC and simCF, 3 runs).
#include "core/batch/batch_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/io/content_hash.h"
#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/study/conditions.h"
#include "core/study/step_record.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

constexpr int kSteps = 900;
constexpr int kTail = 500;
constexpr int kRuns = 3;

BatchOptions tinyBatch(const fs::path& out, int jobs = 2) {
  BatchOptions o;
  o.params.steps = kSteps;
  o.params.maeTailSteps = kTail;
  o.conditions = {findCondition("simC"), findCondition("simCF")};
  o.runs = kRuns;
  o.seed = 1;
  o.jobs = jobs;
  o.outDir = out;
  return o;
}

// A deliberately naive CSV reader for the per-step and runs files, which hold no quoted
// fields: split on newlines and commas, drop the CR of CRLF.
struct PlainCsv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(line);
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

PlainCsv readPlainCsv(const fs::path& path) {
  PlainCsv csv;
  std::istringstream in(readTextFile(path));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (first)
      csv.header = splitComma(line);
    else
      csv.rows.push_back(splitComma(line));
    first = false;
  }
  return csv;
}

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// mean |error_rad| over rows [first, last) of a per-step CSV
double meanAbsErrorOf(const PlainCsv& steps, std::size_t first, std::size_t last) {
  const std::size_t e = steps.col("error_rad");
  double sum = 0.0;
  for (std::size_t i = first; i < last; ++i) sum += std::fabs(number(steps.rows[i][e]));
  return sum / static_cast<double>(last - first);
}

double medianOfThree(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[1];
}

// runs.csv with the seconds column blanked out
std::string runsCsvWithoutSeconds(const fs::path& file) {
  PlainCsv csv = readPlainCsv(file);
  const std::size_t s = csv.col("seconds");
  std::string out;
  for (auto& r : csv.rows) {
    r[s].clear();
    for (const auto& f : r) out += f + ",";
    out += "\n";
  }
  return out;
}

std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

using RowKey =
    std::tuple<std::string, int, std::uint64_t, double, double, double, int, std::int64_t>;

// the rows without seconds and file, in a fixed order
std::vector<RowKey> comparable(const std::vector<RunRow>& rows) {
  std::vector<RowKey> out;
  for (const RunRow& r : rows)
    out.emplace_back(r.condition, r.run, r.seed, r.mae, r.maeFirst1000, r.emgError, r.feedbackCount,
                     r.convergenceStep);
  std::sort(out.begin(), out.end());
  return out;
}

// ---- one batch, shared by the tests that only read its output ----

class RunBatchOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_dir = std::make_unique<test::TempDir>("acrl-batch");
    s_result = std::make_unique<BatchResult>(runBatch(tinyBatch(s_dir->path() / "out")));
  }
  static void TearDownTestSuite() {
    s_result.reset();
    s_dir.reset();
  }
  static fs::path out() { return s_dir->path() / "out"; }

  static std::unique_ptr<test::TempDir> s_dir;
  static std::unique_ptr<BatchResult> s_result;
};
std::unique_ptr<test::TempDir> RunBatchOutput::s_dir;
std::unique_ptr<BatchResult> RunBatchOutput::s_result;

TEST_F(RunBatchOutput, WritesEveryBatchFileAndOneCsvPerRun) {
  EXPECT_EQ(filesUnder(out()),
            (std::vector<std::string>{
                ".acrl-manifest", "parameters.txt", "runs", "runs.csv", "runs/simC-seed1.csv",
                "runs/simC-seed2.csv", "runs/simC-seed3.csv", "runs/simCF-seed1.csv",
                "runs/simCF-seed2.csv", "runs/simCF-seed3.csv", "summary.csv", "summary.json"}));
}

TEST_F(RunBatchOutput, RowsAreSortedByConditionThenRunWithSeedBasePlusRun) {
  ASSERT_EQ(s_result->rows.size(), 6u);
  const char* codes[] = {"simC", "simC", "simC", "simCF", "simCF", "simCF"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s_result->rows[i].condition, codes[i]) << i;
    EXPECT_EQ(s_result->rows[i].run, static_cast<int>(i % 3)) << i;
    EXPECT_EQ(s_result->rows[i].seed, 1u + i % 3) << i;
  }
}

TEST_F(RunBatchOutput, RunsCsvHoldsTheReturnedRows) {
  const auto rows = parseRunsCsv(readTextFile(out() / "runs.csv"), "runs.csv");
  ASSERT_EQ(rows.size(), s_result->rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].condition, s_result->rows[i].condition);
    EXPECT_EQ(rows[i].seed, s_result->rows[i].seed);
    EXPECT_EQ(rows[i].mae, s_result->rows[i].mae);
    EXPECT_EQ(rows[i].file, s_result->rows[i].file);
  }
}

TEST_F(RunBatchOutput, PerStepCsvHasOneRowPerStep) {
  const PlainCsv steps = readPlainCsv(out() / "runs/simC-seed1.csv");
  ASSERT_EQ(steps.rows.size(), static_cast<std::size_t>(kSteps));
  const std::size_t s = steps.col("step");
  for (std::size_t i = 0; i < steps.rows.size(); ++i)
    ASSERT_EQ(steps.rows[i][s], std::to_string(i));
}

TEST_F(RunBatchOutput, RunMaeIsTailMeanOfPerStepAbsoluteErrors) {
  const PlainCsv runs = readPlainCsv(out() / "runs.csv");
  for (const auto& r : runs.rows) {
    const PlainCsv steps = readPlainCsv(out() / r[runs.col("file")]);
    const double expected = meanAbsErrorOf(steps, kSteps - kTail, kSteps);
    EXPECT_DOUBLE_EQ(number(r[runs.col("mae_rad")]), expected) << r[runs.col("file")];
  }
}

TEST_F(RunBatchOutput, RunMaeFirst1000IsMeanOverAllStepsOfAShortRun) {
  // with 900 steps, "the first 1000 steps" is the whole run
  const PlainCsv runs = readPlainCsv(out() / "runs.csv");
  for (const auto& r : runs.rows) {
    const PlainCsv steps = readPlainCsv(out() / r[runs.col("file")]);
    EXPECT_DOUBLE_EQ(number(r[runs.col("mae_first1000_rad")]), meanAbsErrorOf(steps, 0, kSteps));
  }
}

TEST_F(RunBatchOutput, FeedbackCountIsSumOfPerStepPressCounts) {
  const PlainCsv runs = readPlainCsv(out() / "runs.csv");
  for (const auto& r : runs.rows) {
    const PlainCsv steps = readPlainCsv(out() / r[runs.col("file")]);
    long long presses = 0;
    for (const auto& s : steps.rows) presses += std::atoll(s[steps.col("press_count")].c_str());
    EXPECT_EQ(std::atoll(r[runs.col("feedback_count")].c_str()), presses) << r[runs.col("file")];
    if (r[runs.col("condition")] == "simC") {
      EXPECT_EQ(presses, 0);
    }
  }
}

TEST_F(RunBatchOutput, SummaryJsonHasTheDocumentedShape) {
  const JsonValue json = parseJson(readTextFile(out() / "summary.json"));
  EXPECT_TRUE(json.at("seconds").isNumber());
  EXPECT_EQ(json.at("parameters").at("steps").asNumber(), kSteps);
  EXPECT_EQ(json.at("parameters").at("maeTailSteps").asNumber(), kTail);
  const JsonValue& conditions = json.at("conditions");
  EXPECT_EQ(conditions.asObject().size(), 2u);
  for (const char* code : {"simC", "simCF"}) {
    SCOPED_TRACE(code);
    const JsonValue& c = conditions.at(code);
    EXPECT_EQ(c.at("runs").asNumber(), kRuns);
    for (const char* key : {"median", "q1", "q3", "min", "max"})
      EXPECT_TRUE(c.at("mae").at(key).isNumber()) << key;
    for (const char* key : {"median", "min", "max"})
      EXPECT_TRUE(c.at("feedback_count").at(key).isNumber()) << key;
  }
}

TEST_F(RunBatchOutput, SummaryMedianEqualsMedianRecomputedFromPerStepCsvs) {
  const JsonValue json = parseJson(readTextFile(out() / "summary.json"));
  for (const char* code : {"simC", "simCF"}) {
    std::vector<double> maes;
    for (int seed = 1; seed <= kRuns; ++seed) {
      const PlainCsv steps = readPlainCsv(
          out() / "runs" / (std::string(code) + "-seed" + std::to_string(seed) + ".csv"));
      ASSERT_EQ(steps.rows.size(), static_cast<std::size_t>(kSteps));
      maes.push_back(meanAbsErrorOf(steps, kSteps - kTail, kSteps));
    }
    const JsonValue& mae = json.at("conditions").at(code).at("mae");
    EXPECT_DOUBLE_EQ(mae.at("median").asNumber(), medianOfThree(maes)) << code;
    EXPECT_DOUBLE_EQ(mae.at("min").asNumber(), *std::min_element(maes.begin(), maes.end())) << code;
    EXPECT_DOUBLE_EQ(mae.at("max").asNumber(), *std::max_element(maes.begin(), maes.end())) << code;
  }
}

TEST_F(RunBatchOutput, SummaryQuartilesOfThreeRunsAreMidpoints) {
  // type 7 with n = 3: q1 halfway between the two lowest, q3 between the two highest
  const JsonValue json = parseJson(readTextFile(out() / "summary.json"));
  const PlainCsv runs = readPlainCsv(out() / "runs.csv");
  std::vector<double> maes;
  for (const auto& r : runs.rows)
    if (r[runs.col("condition")] == "simCF") maes.push_back(number(r[runs.col("mae_rad")]));
  ASSERT_EQ(maes.size(), 3u);
  std::sort(maes.begin(), maes.end());
  const JsonValue& mae = json.at("conditions").at("simCF").at("mae");
  EXPECT_DOUBLE_EQ(mae.at("q1").asNumber(), (maes[0] + maes[1]) / 2);
  EXPECT_DOUBLE_EQ(mae.at("q3").asNumber(), (maes[1] + maes[2]) / 2);
}

TEST_F(RunBatchOutput, ParametersTxtReadsBackAsTheRunParameters) {
  const Parameters p = Parameters::fromKeyValue(readTextFile(out() / "parameters.txt"));
  EXPECT_EQ(p.steps, kSteps);
  EXPECT_EQ(p.maeTailSteps, kTail);
  EXPECT_EQ(p, tinyBatch(out()).params);
}

TEST_F(RunBatchOutput, SummaryCsvHasOneRecordPerCondition) {
  const PlainCsv summary = readPlainCsv(out() / "summary.csv");
  ASSERT_EQ(summary.rows.size(), 2u);
  EXPECT_EQ(summary.rows[0][summary.col("condition")], "simC");
  EXPECT_EQ(summary.rows[1][summary.col("condition")], "simCF");
  EXPECT_EQ(summary.rows[0][summary.col("runs")], "3");
}

// ---- batches of their own ----

// The default task's numbers from before the task variants existed: computed with
//   acrl-cli batch --conditions simC,simCF --runs 5 --out DIR
// built from commit d08eeb0 (runs.csv, 17 significant digits). Every default run must give the
// same numbers bit for bit, whatever trajectory, budget and metric code was added since.
TEST(RunBatch, DefaultRunsGiveTheNumbersOfTheReleaseBeforeTheVariants) {
  test::TempDir dir("acrl-batch");
  BatchOptions o;
  o.conditions = {findCondition("simC"), findCondition("simCF")};
  o.runs = 5;
  o.seed = 1;
  o.jobs = 2;
  o.writeSteps = false;
  o.outDir = dir / "out";
  const BatchResult result = runBatch(o);
  struct Expected {
    double mae;
    int feedback;
    std::int64_t convergence;
  };
  const Expected expected[] = {
      {0.08090900438643077, 0, 5647},     {0.0823712816469244, 0, 7237},
      {0.08838247042107167, 0, 7287},     {0.07709303144148622, 0, 6113},
      {0.08951187075683899, 0, 8458},     {0.07764472243914124, 1051, 5644},
      {0.08495300228620242, 1047, 8789},  {0.0827904322997102, 1002, 9217},
      {0.08573321236053687, 1015, 10060}, {0.10422744621630832, 1033, 8460}};
  ASSERT_EQ(result.rows.size(), 10u);
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    SCOPED_TRACE(result.rows[i].condition + " seed " + std::to_string(result.rows[i].seed));
    EXPECT_EQ(result.rows[i].mae, expected[i].mae);
    EXPECT_EQ(result.rows[i].feedbackCount, expected[i].feedback);
    EXPECT_EQ(result.rows[i].convergenceStep, expected[i].convergence);
    EXPECT_EQ(result.rows[i].refusedCount, 0);
  }
  const std::vector<ConditionSummary> s = summarizeRuns(result.rows);
  EXPECT_EQ(s[0].mae.median, 0.0823712816469244);   // sim(C)
  EXPECT_EQ(s[1].mae.median, 0.08495300228620242);  // sim(C+F)
  EXPECT_EQ(s[1].feedbackCount.median, 1033);
}

TEST(RunBatch, ResultDoesNotDependOnJobs) {
  test::TempDir dir("acrl-batch");
  runBatch(tinyBatch(dir / "one", 1));
  runBatch(tinyBatch(dir / "two", 2));
  EXPECT_EQ(runsCsvWithoutSeconds(dir / "one" / "runs.csv"),
            runsCsvWithoutSeconds(dir / "two" / "runs.csv"));
}

TEST(RunBatch, PerStepCsvsDoNotDependOnJobs) {
  test::TempDir dir("acrl-batch");
  runBatch(tinyBatch(dir / "one", 1));
  runBatch(tinyBatch(dir / "two", 3));
  for (const char* name : {"runs/simC-seed2.csv", "runs/simCF-seed3.csv"})
    EXPECT_EQ(readTextFile(dir / "one" / name), readTextFile(dir / "two" / name)) << name;
}

// FNV-1a 64 of a file's bytes, as the manifest lists it
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

TEST(RunBatch, PerStepCsvsAreByteForByteTheTextOfTheReleaseBeforeTheFastWriter) {
  // `acrl-cli batch --conditions simC,simCF --runs 2 --steps 400 --seed 7`, written by the
  // CsvWriter and std::to_chars per field before the per-step writer was made fast
  const std::map<std::string, std::pair<std::size_t, std::uint64_t>> released = {
      {"runs/simC-seed7.csv", {77982, 0x460af00c199890f5ull}},
      {"runs/simC-seed8.csv", {78245, 0xdbc80f00ef08e962ull}},
      {"runs/simCF-seed7.csv", {84096, 0xe1d9a625814cc0c2ull}},
      {"runs/simCF-seed8.csv", {85667, 0xfa762d8e8fcc02bbull}}};
  test::TempDir dir("acrl-batch");
  BatchOptions o;
  o.params.steps = 400;
  o.conditions = {findCondition("simC"), findCondition("simCF")};
  o.runs = 2;
  o.seed = 7;
  o.outDir = dir / "out";
  runBatch(o);
  for (const auto& [name, entry] : released) {
    const std::string text = readTextFile(dir / "out" / name);
    EXPECT_EQ(text.size(), entry.first) << name;
    EXPECT_EQ(fnv1a(text), entry.second) << name;
  }
  // and the manifest lists what is on the disk, by its own hash
  const std::string manifest = readTextFile(dir / "out" / ".acrl-manifest");
  char line[96];
  std::snprintf(line, sizeof line, "\n84096 %016llx runs/simCF-seed7.csv\n",
                static_cast<unsigned long long>(
                    ContentHash::of(readTextFile(dir / "out" / "runs/simCF-seed7.csv"))));
  EXPECT_NE(manifest.find(line), std::string::npos) << manifest;
}

TEST(RunBatch, PerStepCsvsMatchTheFieldByFieldWriter) {
  // stepRecordsCsv writes each record straight into its buffer; CsvWriter, field by field,
  // is the reference for the same records (a longer run: presses, band and all)
  Parameters p;
  p.steps = 3000;
  const RunResult run = simulateRun(p, *findCondition("simCF"), 3);
  CsvWriter reference;
  reference.row(stepRecordColumns());
  for (const StepRecord& r : run.records) {
    reference.field(static_cast<long long>(r.step)).field(r.timeS).field(r.targetRad);
    reference.field(r.learnerRad).field(r.errorRad).field(r.emg).field(r.idealEmg);
    reference.field(r.action).field(r.mu).field(r.sigma).field(r.rewardMdp).field(r.presses);
    reference.field(r.pressCount).field(r.rewardHuman).field(r.rewardTotal).field(r.delta);
    reference.field(r.emgStale ? 1 : 0).field(r.rewardCount).field(r.punishCount);
    reference.field(r.refusedCount).endRow();
  }
  EXPECT_EQ(stepRecordsCsv(run.records), reference.text());
  TextBuffer appended;  // a writer's buffer, kept for many runs: it appends
  appended.append("kept");
  appendStepRecordsCsv(appended, run.records);
  EXPECT_EQ(appended.view(), "kept" + reference.text());
  appended.clear();
  appendStepRecordsCsv(appended, run.records);
  EXPECT_EQ(appended.view(), reference.text());
}

TEST(RunBatch, RefusesExistingFolderWithoutForceAndLeavesItUntouched) {
  test::TempDir dir("acrl-batch");
  const fs::path out = dir / "out";
  fs::create_directory(out);
  writeTextFileAtomic(out / "runs.csv", "old runs");
  writeTextFileAtomic(out / "notes.txt", "mine");
  EXPECT_THROW(runBatch(tinyBatch(out)), BatchError);
  EXPECT_EQ(filesUnder(out), (std::vector<std::string>{"notes.txt", "runs.csv"}));
  EXPECT_EQ(readTextFile(out / "runs.csv"), "old runs");
  EXPECT_EQ(readTextFile(out / "notes.txt"), "mine");
}

TEST(RunBatch, ForceReplacesTheFilesABatchWroteAndKeepsTheUsers) {
  test::TempDir dir("acrl-batch");
  const fs::path out = dir / "out";
  runBatch(tinyBatch(out));  // 3 runs of each condition
  writeTextFileAtomic(out / "runs" / "mine.csv", "my own run");
  writeTextFileAtomic(out / "notes.txt", "mine");
  BatchOptions o = tinyBatch(out);
  o.runs = 1;
  o.force = true;
  const BatchResult result = runBatch(o);
  EXPECT_FALSE(fs::exists(out / "runs" / "simC-seed2.csv"));  // the earlier batch's, replaced
  EXPECT_EQ(readTextFile(out / "runs" / "mine.csv"), "my own run");
  EXPECT_EQ(readTextFile(out / "notes.txt"), "mine");
  EXPECT_EQ(parseRunsCsv(readTextFile(out / "runs.csv"), "runs.csv").size(), 2u);
  ASSERT_EQ(result.notes.size(), 1u);
  EXPECT_NE(result.notes[0].find("kept 2 file(s)"), std::string::npos) << result.notes[0];
  // nothing beside it: the temporary and the old folder are gone
  std::vector<std::string> beside;
  for (const auto& e : fs::directory_iterator(dir.path()))
    beside.push_back(e.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"out"});
}

TEST(RunBatch, ForceIntoAFolderWithoutManifestKeepsWhatItDoesNotReplace) {
  test::TempDir dir("acrl-batch");
  const fs::path out = dir / "out";
  fs::create_directories(out / "runs");
  writeTextFileAtomic(out / "runs" / "stale.csv", "stale");
  writeTextFileAtomic(out / "runs.csv", "old runs");
  BatchOptions o = tinyBatch(out);
  o.force = true;
  runBatch(o);
  EXPECT_EQ(readTextFile(out / "runs" / "stale.csv"), "stale");  // not known to be a batch's
  EXPECT_EQ(parseRunsCsv(readTextFile(out / "runs.csv"), "runs.csv").size(), 6u);
}

TEST(RunBatch, ARunThatDivergesStopsThereAndIsListedAsDiverged) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.params.set("alphaV", "100");
  const BatchResult result = runBatch(o);
  for (const RunRow& row : result.rows) {
    EXPECT_EQ(row.status, "diverged") << row.condition << row.seed;
    ASSERT_GE(row.divergedStep, 0);
    EXPECT_FALSE(row.divergedValue.empty());
    EXPECT_TRUE(std::isfinite(row.mae));  // the steps before the divergence
    // the per-step CSV ends at the step that diverged
    const std::string csv = readTextFile(dir / "out" / row.file);
    const std::size_t lastLine = csv.rfind('\n', csv.size() - 2) + 1;
    EXPECT_EQ(csv.substr(lastLine, csv.find(',', lastLine) - lastLine),
              std::to_string(row.divergedStep));
  }
  const std::vector<RunRow> read = parseRunsCsv(readTextFile(dir / "out" / "runs.csv"), "runs.csv");
  ASSERT_EQ(read.size(), result.rows.size());
  EXPECT_EQ(read[0].status, "diverged");
  EXPECT_EQ(read[0].divergedStep, result.rows[0].divergedStep);
  EXPECT_EQ(read[0].divergedValue, result.rows[0].divergedValue);
  const JsonValue summary = parseJson(readTextFile(dir / "out" / "summary.json"));
  EXPECT_EQ(summary.at("diverged_runs").asArray().size(), result.rows.size());
  EXPECT_EQ(summary.at("conditions").at("simC").at("diverged").asNumber(), kRuns);
  EXPECT_EQ(summary.at("conditions").at("simC").at("runs").asNumber(), 0);
  EXPECT_TRUE(summary.at("conditions").at("simC").at("mae").isNull());
}

TEST(RunBatch, RunsThatStayFiniteAreComplete) {
  test::TempDir dir("acrl-batch");
  for (const RunRow& row : runBatch(tinyBatch(dir / "out")).rows) {
    EXPECT_EQ(row.status, "complete");
    EXPECT_EQ(row.divergedStep, -1);
  }
}

TEST(RunBatch, NoStepsWritesNoPerRunFiles) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.writeSteps = false;
  const BatchResult result = runBatch(o);
  EXPECT_TRUE(fs::is_empty(dir / "out" / "runs"));
  for (const RunRow& r : result.rows) EXPECT_EQ(r.file, "");
}

TEST(RunBatch, ShardRunsOnlyItsOwnSeeds) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.shard = Shard{2, 2};
  const BatchResult result = runBatch(o);
  // runs 0..2, shard 2 of 2 holds run 1 (seed 2) of each condition
  ASSERT_EQ(result.rows.size(), 2u);
  for (const RunRow& r : result.rows) {
    EXPECT_EQ(r.run, 1);
    EXPECT_EQ(r.seed, 2u);
  }
}

TEST(RunBatch, ReportsProgressOncePerRunUpToTheTotal) {
  test::TempDir dir("acrl-batch");
  std::vector<std::pair<int, int>> calls;
  runBatch(tinyBatch(dir / "out"),
           [&calls](int done, int total) { calls.emplace_back(done, total); });
  ASSERT_EQ(calls.size(), 6u);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, static_cast<int>(i) + 1);
    EXPECT_EQ(calls[i].second, 6);
  }
}

TEST(RunBatch, HumanControlConditionWithoutControlStreamFailsBeforeWriting) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.conditions = {findCondition("C")};
  EXPECT_THROW(runBatch(o), RunError);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(RunBatch, HumanControlConditionRunsWithAControlStream) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.conditions = {findCondition("C")};
  o.runs = 1;
  o.inputs.control = std::vector<double>(kSteps, 0.5);
  const BatchResult result = runBatch(o);
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_EQ(result.rows[0].condition, "C");
  const PlainCsv steps = readPlainCsv(dir / "out" / result.rows[0].file);
  ASSERT_EQ(steps.rows.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(number(steps.rows[10][steps.col("emg")]), 0.5);  // the agent saw the scripted signal
}

TEST(RunBatch, InvalidParametersFailBeforeWriting) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.params.feedback.smear = 2.0;
  EXPECT_THROW(runBatch(o), RunError);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(RunBatch, NoConditionsIsBatchError) {
  test::TempDir dir("acrl-batch");
  BatchOptions o = tinyBatch(dir / "out");
  o.conditions.clear();
  EXPECT_THROW(runBatch(o), BatchError);
}

// ---- merging shards ----

class MergeBatches : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_dir = std::make_unique<test::TempDir>("acrl-merge");
    s_whole = std::make_unique<BatchResult>(runBatch(tinyBatch(s_dir->path() / "whole")));
    for (int i = 1; i <= 2; ++i) {
      BatchOptions o = tinyBatch(shard(i));
      o.shard = Shard{i, 2};
      runBatch(o);
    }
  }
  static void TearDownTestSuite() {
    s_whole.reset();
    s_dir.reset();
  }
  static fs::path shard(int i) { return s_dir->path() / ("shard" + std::to_string(i)); }
  static fs::path whole() { return s_dir->path() / "whole"; }

  test::TempDir m_out{"acrl-merge-out"};
  static std::unique_ptr<test::TempDir> s_dir;
  static std::unique_ptr<BatchResult> s_whole;
};
std::unique_ptr<test::TempDir> MergeBatches::s_dir;
std::unique_ptr<BatchResult> MergeBatches::s_whole;

TEST_F(MergeBatches, ShardsGiveTheSameRowsAsTheUnshardedBatch) {
  const BatchResult merged = mergeBatches({shard(1), shard(2)}, m_out / "m", false);
  EXPECT_EQ(comparable(merged.rows), comparable(s_whole->rows));
  const auto written = parseRunsCsv(readTextFile(m_out / "m" / "runs.csv"), "runs.csv");
  EXPECT_EQ(comparable(written), comparable(s_whole->rows));
}

TEST_F(MergeBatches, MergedSummaryEqualsUnshardedSummary) {
  mergeBatches({shard(2), shard(1)}, m_out / "m", false);
  const JsonValue merged = parseJson(readTextFile(m_out / "m" / "summary.json"));
  const JsonValue single = parseJson(readTextFile(whole() / "summary.json"));
  EXPECT_EQ(merged.at("conditions").dump(0), single.at("conditions").dump(0));
  EXPECT_EQ(merged.at("parameters").dump(0), single.at("parameters").dump(0));
}

TEST_F(MergeBatches, PerRunCsvsAreCopiedIntoTheMergedFolder) {
  const BatchResult merged = mergeBatches({shard(1), shard(2)}, m_out / "m", false);
  ASSERT_EQ(merged.rows.size(), 6u);
  for (const RunRow& r : merged.rows) {
    ASSERT_TRUE(fs::exists(m_out / "m" / r.file)) << r.file;
    EXPECT_EQ(readTextFile(m_out / "m" / r.file), readTextFile(whole() / r.file)) << r.file;
  }
}

TEST_F(MergeBatches, SecondsIsTheSumOfTheShards) {
  mergeBatches({shard(1), shard(2)}, m_out / "m", false);
  const auto seconds = [](const fs::path& dir) {
    return parseJson(readTextFile(dir / "summary.json")).at("seconds").asNumber();
  };
  EXPECT_DOUBLE_EQ(seconds(m_out / "m"), seconds(shard(1)) + seconds(shard(2)));
}

TEST_F(MergeBatches, RejectsADuplicatedShard) {
  EXPECT_THROW(mergeBatches({shard(1), shard(2), shard(1)}, m_out / "m", false), BatchError);
  EXPECT_FALSE(fs::exists(m_out / "m"));
}

TEST_F(MergeBatches, RejectsShardsRunWithDifferentParameters) {
  BatchOptions o = tinyBatch(m_out / "other");
  o.shard = Shard{2, 2};
  o.params.feedback.smear = 0.5;
  runBatch(o);
  EXPECT_THROW(mergeBatches({shard(1), m_out / "other"}, m_out / "m", false), BatchError);
  EXPECT_FALSE(fs::exists(m_out / "m"));
}

TEST_F(MergeBatches, RejectsAFolderThatIsNotABatch) {
  fs::create_directory(m_out / "empty");
  EXPECT_THROW(mergeBatches({shard(1), m_out / "empty"}, m_out / "m", false), BatchError);
}

TEST_F(MergeBatches, RefusesExistingOutputWithoutForce) {
  fs::create_directory(m_out / "m");
  writeTextFileAtomic(m_out / "m" / "runs.csv", "old");
  EXPECT_THROW(mergeBatches({shard(1), shard(2)}, m_out / "m", false), BatchError);
  EXPECT_EQ(readTextFile(m_out / "m" / "runs.csv"), "old");
}

}  // namespace
}  // namespace acrl
