// summarizeRuns, runs.csv writing/reading, and summary.json's shape.
#include "core/batch/batch_summary.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/io/csv.h"

namespace acrl {
namespace {

RunRow row(const std::string& condition, int run, double mae, int feedback) {
  RunRow r;
  r.condition = condition;
  r.run = run;
  r.seed = 1 + static_cast<std::uint64_t>(run);
  r.mae = mae;
  r.maeFirst1000 = mae * 2;
  r.emgError = 0.01 * run;
  r.feedbackCount = feedback;
  r.convergenceStep = run == 0 ? -1 : 800 * run;
  r.seconds = 0.5;
  r.file = "runs/" + condition + "-seed" + std::to_string(r.seed) + ".csv";
  return r;
}

// simC: MAE {0.4, 0.1, 0.3, 0.2}, no feedback; simCF: MAE {3, 1, 2}, feedback {10, 30, 20};
// interleaved so that grouping is by condition, not by position.
std::vector<RunRow> handRows() {
  return {row("simC", 0, 0.4, 0),   row("simCF", 0, 3.0, 10), row("simC", 1, 0.1, 0),
          row("simCF", 1, 1.0, 30), row("simC", 2, 0.3, 0),   row("simC", 3, 0.2, 0),
          row("simCF", 2, 2.0, 20)};
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

TEST(SummarizeRuns, OneSummaryPerConditionInFirstAppearanceOrder) {
  const auto summaries = summarizeRuns(handRows());
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0].condition, "simC");
  EXPECT_EQ(summaries[0].runs, 4);
  EXPECT_EQ(summaries[1].condition, "simCF");
  EXPECT_EQ(summaries[1].runs, 3);
}

TEST(SummarizeRuns, MaeQuartilesPerCondition) {
  // simC sorted 0.1 0.2 0.3 0.4: q1 = 0.1 + 0.75 * 0.1, median 0.25, q3 = 0.3 + 0.25 * 0.1
  const auto summaries = summarizeRuns(handRows());
  const Summary& m = summaries[0].mae;
  EXPECT_DOUBLE_EQ(m.median, 0.25);
  EXPECT_DOUBLE_EQ(m.q1, 0.175);
  EXPECT_DOUBLE_EQ(m.q3, 0.325);
  EXPECT_DOUBLE_EQ(m.min, 0.1);
  EXPECT_DOUBLE_EQ(m.max, 0.4);
  EXPECT_DOUBLE_EQ(m.mean, 0.25);
}

TEST(SummarizeRuns, OddConditionMedianIsMiddleRun) {
  const auto summaries = summarizeRuns(handRows());
  const Summary& m = summaries[1].mae;
  EXPECT_DOUBLE_EQ(m.median, 2.0);
  EXPECT_DOUBLE_EQ(m.q1, 1.5);
  EXPECT_DOUBLE_EQ(m.q3, 2.5);
}

TEST(SummarizeRuns, FeedbackCountSummaryPerCondition) {
  const auto summaries = summarizeRuns(handRows());
  EXPECT_DOUBLE_EQ(summaries[0].feedbackCount.max, 0.0);
  EXPECT_DOUBLE_EQ(summaries[1].feedbackCount.median, 20.0);
  EXPECT_DOUBLE_EQ(summaries[1].feedbackCount.min, 10.0);
  EXPECT_DOUBLE_EQ(summaries[1].feedbackCount.max, 30.0);
}

TEST(SummarizeRuns, NoRowsGiveNoSummaries) { EXPECT_TRUE(summarizeRuns({}).empty()); }

TEST(RunsCsv, RoundTripsEveryField) {
  std::vector<RunRow> rows = handRows();
  rows[0].mae = 0.1 + 0.2;
  rows[1].maeFirst1000 = 1e-12;
  rows[2].seed = 9007199254740992ULL;  // 2^53
  rows[3].file = "runs/odd, \"name\".csv";
  rows[4].convergenceStep = 123456789012LL;
  rows[1].rewardCount = 7;
  rows[1].punishCount = 3;
  rows[3].refusedCount = 41;

  const std::vector<RunRow> back = parseRunsCsv(runsCsv(rows), "runs.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(back[i].condition, rows[i].condition);
    EXPECT_EQ(back[i].run, rows[i].run);
    EXPECT_EQ(back[i].seed, rows[i].seed);
    EXPECT_EQ(back[i].mae, rows[i].mae);
    EXPECT_EQ(back[i].maeFirst1000, rows[i].maeFirst1000);
    EXPECT_EQ(back[i].emgError, rows[i].emgError);
    EXPECT_EQ(back[i].feedbackCount, rows[i].feedbackCount);
    EXPECT_EQ(back[i].convergenceStep, rows[i].convergenceStep);
    EXPECT_EQ(back[i].seconds, rows[i].seconds);
    EXPECT_EQ(back[i].file, rows[i].file);
    EXPECT_EQ(back[i].rewardCount, rows[i].rewardCount);
    EXPECT_EQ(back[i].punishCount, rows[i].punishCount);
    EXPECT_EQ(back[i].refusedCount, rows[i].refusedCount);
  }
}

TEST(RunsCsv, IsOneHeaderAndOneRecordPerRun) {
  const CsvTable table = parseCsv(runsCsv(handRows()), "runs.csv");
  EXPECT_EQ(table.rows.size(), 7u);
  const std::size_t condition = table.column("condition", "runs.csv");
  const std::size_t mae = table.column("mae_rad", "runs.csv");
  EXPECT_EQ(table.rows[1][condition], "simCF");
  EXPECT_EQ(table.rows[1][mae], "3");
}

TEST(RunsCsv, ParseAcceptsLfLineEnds) {
  const std::string lf = replaceAll(runsCsv(handRows()), "\r\n", "\n");
  EXPECT_EQ(parseRunsCsv(lf, "runs.csv").size(), 7u);
}

TEST(RunsCsv, ParseOfEmptyTextIsBatchError) {
  EXPECT_THROW(parseRunsCsv("", "runs.csv"), BatchError);
}

TEST(RunsCsv, ParseOfMissingColumnIsBatchErrorNamingIt) {
  const std::string text = replaceAll(runsCsv(handRows()), "mae_rad,", "mae,");
  try {
    parseRunsCsv(text, "shard/runs.csv");
    FAIL() << "expected BatchError";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("mae_rad"), std::string::npos) << e.what();
  }
}

TEST(RunsCsv, ParseOfShortRecordIsBatchErrorNamingTheLine) {
  const std::string text = runsCsv({row("simC", 0, 0.5, 0)}) + "simC,1,2\r\n";
  try {
    parseRunsCsv(text, "shard/runs.csv");
    FAIL() << "expected BatchError";
  } catch (const BatchError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shard/runs.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
  }
}

TEST(RunsCsv, ParseOfUnknownConditionIsBatchError) {
  const std::string text = replaceAll(runsCsv({row("simC", 0, 0.5, 0)}), "\r\nsimC,", "\r\nsimX,");
  EXPECT_THROW(parseRunsCsv(text, "runs.csv"), BatchError);
}

TEST(RunsCsv, ParseOfNonNumericMetricIsBatchError) {
  const std::string text = replaceAll(runsCsv({row("simC", 0, 0.375, 0)}), ",0.375,", ",abc,");
  EXPECT_THROW(parseRunsCsv(text, "runs.csv"), BatchError);
}

TEST(RunsCsv, ParseOfNegativeRunIsBatchError) {
  const std::string text =
      replaceAll(runsCsv({row("simC", 0, 0.5, 0)}), "\r\nsimC,0,", "\r\nsimC,-1,");
  EXPECT_THROW(parseRunsCsv(text, "runs.csv"), BatchError);
}

TEST(SummaryJson, HasConditionsParametersAndSecondsMembers) {
  Parameters params;
  params.steps = 900;
  const JsonValue json = summaryJson(summarizeRuns(handRows()), params, 1.5, JsonValue::object());
  ASSERT_TRUE(json.at("conditions").isObject());
  EXPECT_EQ(json.at("conditions").asObject().size(), 2u);
  EXPECT_EQ(json.at("parameters").at("steps").asNumber(), 900.0);
  EXPECT_EQ(json.at("seconds").asNumber(), 1.5);
}

TEST(SummaryJson, ConditionHoldsRunsMaeAndFeedbackSummaries) {
  const JsonValue json =
      summaryJson(summarizeRuns(handRows()), Parameters{}, 0.0, JsonValue::object());
  const JsonValue& simC = json.at("conditions").at("simC");
  EXPECT_EQ(simC.at("runs").asNumber(), 4.0);
  const JsonValue& mae = simC.at("mae");
  EXPECT_DOUBLE_EQ(mae.at("median").asNumber(), 0.25);
  EXPECT_DOUBLE_EQ(mae.at("q1").asNumber(), 0.175);
  EXPECT_DOUBLE_EQ(mae.at("q3").asNumber(), 0.325);
  EXPECT_DOUBLE_EQ(mae.at("min").asNumber(), 0.1);
  EXPECT_DOUBLE_EQ(mae.at("max").asNumber(), 0.4);
  const JsonValue& feedback = json.at("conditions").at("simCF").at("feedback_count");
  EXPECT_DOUBLE_EQ(feedback.at("median").asNumber(), 20.0);
  EXPECT_DOUBLE_EQ(feedback.at("min").asNumber(), 10.0);
  EXPECT_DOUBLE_EQ(feedback.at("max").asNumber(), 30.0);
}

TEST(SummaryJson, MergesExtraMembersAtTopLevel) {
  JsonValue extra = JsonValue::object();
  extra["seed"] = 5;
  extra["shard"] = "2/3";
  const JsonValue json = summaryJson(summarizeRuns(handRows()), Parameters{}, 0.0, extra);
  EXPECT_EQ(json.at("seed").asNumber(), 5.0);
  EXPECT_EQ(json.at("shard").asString(), "2/3");
  EXPECT_TRUE(json.contains("conditions"));
  EXPECT_FALSE(extra.contains("conditions"));  // the caller's object is not modified
}

RunRow divergedRow(const std::string& condition, int run, std::int64_t step) {
  RunRow r = row(condition, run, 0.25, 0);
  r.status = "diverged";
  r.divergedStep = step;
  r.divergedValue = "delta";
  return r;
}

TEST(SummarizeRuns, DivergedRunsAreCountedAndLeftOut) {
  std::vector<RunRow> rows = handRows();
  rows.push_back(divergedRow("simC", 4, 17));
  const std::vector<ConditionSummary> s = summarizeRuns(rows);
  EXPECT_EQ(s[0].runs, 4);
  EXPECT_EQ(s[0].diverged, 1);
  EXPECT_DOUBLE_EQ(s[0].mae.median, 0.25);  // of 0.1..0.4, the diverged 0.25 aside
  EXPECT_EQ(s[1].diverged, 0);
}

TEST(RunsCsv, TheStatusAndTheDivergedStepRoundTrip) {
  const std::vector<RunRow> rows = {row("simC", 0, 0.4, 0), divergedRow("simCF", 1, 123)};
  const std::vector<RunRow> back = parseRunsCsv(runsCsv(rows), "runs.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].status, "complete");
  EXPECT_EQ(back[0].divergedStep, -1);
  EXPECT_EQ(back[1].status, "diverged");
  EXPECT_EQ(back[1].divergedStep, 123);
  EXPECT_EQ(back[1].divergedValue, "delta");
  EXPECT_EQ(divergedRunLines(back),
            std::vector<std::string>{
                "sim(C+F) run 1 (seed 2) diverged at step 123 (delta is not finite)"});
}

TEST(RunsCsv, ARunsCsvWrittenBeforeRunsHadAStatusHoldsCompleteRuns) {
  const std::string old =
      "condition,run,seed,mae_rad,mae_first1000_rad,emg_error,feedback_count,convergence_step,"
      "seconds,file\nsimC,0,1,0.5,0.6,0.01,0,-1,0.2,runs/simC-seed1.csv\n";
  const std::vector<RunRow> rows = parseRunsCsv(old, "runs.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].status, "complete");
}

TEST(RunsCsv, AnUnknownStatusOrADivergedRunWithoutItsStepIsRefused) {
  std::vector<RunRow> rows = {divergedRow("simC", 0, 5)};
  const std::string text = runsCsv(rows);
  EXPECT_THROW(parseRunsCsv(replaceAll(text, ",diverged,5,", ",exploded,5,"), "runs.csv"),
               BatchError);
  EXPECT_THROW(parseRunsCsv(replaceAll(text, ",diverged,5,", ",diverged,,"), "runs.csv"),
               BatchError);
}

TEST(SummaryJson, ListsTheDivergedRunsAndNullsAConditionWithNoCompleteRun) {
  const std::vector<RunRow> rows = {divergedRow("simC", 0, 9), row("simCF", 0, 1.0, 3)};
  const JsonValue j =
      summaryJson(summarizeRuns(rows), Parameters{}, 1.0, JsonValue::object(), rows);
  ASSERT_EQ(j.at("diverged_runs").asArray().size(), 1u);
  EXPECT_EQ(j.at("diverged_runs").asArray()[0].at("step").asNumber(), 9);
  EXPECT_TRUE(j.at("conditions").at("simC").at("mae").isNull());
  EXPECT_EQ(j.at("conditions").at("simC").at("diverged").asNumber(), 1);
  EXPECT_FALSE(j.at("conditions").at("simCF").at("mae").isNull());
}

}  // namespace
}  // namespace acrl

namespace acrl {
namespace {

// sim(C+F) under feedbackBudget: runs that refused {0, 12, 5} presses beyond it
std::vector<RunRow> budgetRows() {
  std::vector<RunRow> rows = {row("simCF", 0, 1.0, 50), row("simCF", 1, 2.0, 50),
                              row("simCF", 2, 3.0, 50), row("simC", 0, 0.5, 0)};
  rows[1].refusedCount = 12;
  rows[2].refusedCount = 5;
  return rows;
}

TEST(SummarizeRuns, RefusedPressesAreSummarisedPerCondition) {
  const auto summaries = summarizeRuns(budgetRows());
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0].refusedCount.median, 5);
  EXPECT_EQ(summaries[0].refusedCount.max, 12);
  EXPECT_EQ(summaries[0].refusedCount.min, 0);
  EXPECT_EQ(summaries[0].feedbackCount.max, 50);
  EXPECT_EQ(summaries[1].refusedCount.max, 0);
}

TEST(SummaryCsv, CarriesTheRefusedPressesBesideTheFeedbackCount) {
  const CsvTable t = parseCsv(summaryCsv(summarizeRuns(budgetRows())), "summary.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("refused_median", "")], "5");
  EXPECT_EQ(t.rows[0][t.column("refused_max", "")], "12");
  EXPECT_EQ(t.rows[0][t.column("feedback_median", "")], "50");
  const JsonValue j = summaryJson(summarizeRuns(budgetRows()), Parameters{}, 1.0, JsonValue());
  EXPECT_EQ(j.at("conditions").at("simCF").at("refused_count").at("median").asNumber(), 5);
}

TEST(RunsCsv, ARunsCsvWrittenBeforePressesWereCountedApartRefusedNone) {
  const std::string old =
      "condition,run,seed,mae_rad,mae_first1000_rad,emg_error,feedback_count,convergence_step,"
      "seconds,file,status,diverged_step,diverged_value\n"
      "simCF,0,1,0.5,0.6,0.01,40,-1,0.2,runs/simCF-seed1.csv,complete,,\n";
  const std::vector<RunRow> rows = parseRunsCsv(old, "runs.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].feedbackCount, 40);
  EXPECT_EQ(rows[0].refusedCount, 0);
  EXPECT_EQ(rows[0].rewardCount, 0);
}

TEST(RunsCsv, ANegativeRefusedCountIsRefused) {
  const std::string text = runsCsv(budgetRows());
  EXPECT_THROW(parseRunsCsv(replaceAll(text, ",,0,0,12", ",,0,0,-12"), "runs.csv"), BatchError);
  EXPECT_NO_THROW(parseRunsCsv(text, "runs.csv"));
}

}  // namespace
}  // namespace acrl
