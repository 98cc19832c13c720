// The power analysis (core/power): the report's tests on hand-made studies, the seeds, the
// determinism over threads, and the null check: with the tested conditions made the same, the
// rejection rate stays within the binomial 99 % band around alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/human/population.h"
#include "core/power/power_curve.h"
#include "core/power/power_design.h"
#include "core/power/power_task.h"
#include "core/power/replication.h"

namespace acrl::power {
namespace {

PowerDesign feedbackDesign(std::int64_t steps) {
  PowerDesign d;
  d.population = human::loadPopulation("paper2017");
  d.params.steps = steps;
  d.params.maeTailSteps = static_cast<int>(steps / 2);
  d.measure = PowerMeasure::kFeedbackCount;
  d.test = PowerTest::kWilcoxon;
  d.pair = {{"CF", "F"}};
  return d;
}

StudySample sampleOf(std::vector<std::string> conditions, std::vector<std::vector<double>> v) {
  StudySample s;
  s.conditions = std::move(conditions);
  s.values = std::move(v);
  s.enrolled = static_cast<int>(s.values.front().size());
  return s;
}

// Five participants, every C+F value above F: N = 5, T = 0, exact p = 2 / 2^5 = 0.0625.
TEST(PowerTest, WilcoxonOnAHandMadeStudy) {
  PowerDesign d = feedbackDesign(1000);
  const StudySample s = sampleOf({"CF", "F"}, {{10, 20, 30, 40, 50}, {1, 2, 3, 4, 5}});
  ReplicationTest t = testStudy(d, s);
  EXPECT_TRUE(t.tested);
  EXPECT_EQ(t.n, 5);
  EXPECT_DOUBLE_EQ(t.statistic, 0.0);
  EXPECT_NEAR(t.p, 0.0625, 1e-12);
  EXPECT_FALSE(t.rejected);  // 0.0625 > 0.05
  d.alpha = 0.1;
  EXPECT_TRUE(testStudy(d, s).rejected);
}

// Four participants ranking C < C+F < F alike: R = 4, 8, 12, Q = 0.25 · 224 − 48 = 8, and the
// exact p is the chance that all four share one of the 6 orders: 6 / 6^4 = 1 / 216.
TEST(PowerTest, FriedmanOnAHandMadeStudyUsesTheExactP) {
  PowerDesign d = feedbackDesign(1000);
  d.measure = PowerMeasure::kMae;
  d.test = PowerTest::kFriedman;
  const StudySample s = sampleOf({"C", "CF", "F"}, {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}});
  const ReplicationTest t = testStudy(d, s);
  EXPECT_NEAR(t.statistic, 8.0, 1e-12);
  EXPECT_NEAR(t.p, 1.0 / 216.0, 1e-12);
  EXPECT_TRUE(t.rejected);
}

// A Wilcoxon pair of MAE is Holm-adjusted over the report's three pairs: here each pair has
// exact p 1/16 · 2 = 0.125 (4 participants, all one way), so Holm multiplies the smallest by 3.
TEST(PowerTest, MaePairTakesTheReportsHolmAdjustment) {
  PowerDesign d = feedbackDesign(1000);
  d.measure = PowerMeasure::kMae;
  d.pair = {{"C", "F"}};
  const StudySample s = sampleOf({"C", "CF", "F"}, {{1, 2, 3, 4}, {5, 7, 9, 11}, {20, 30, 40, 50}});
  const ReplicationTest t = testStudy(d, s);
  EXPECT_NEAR(t.p, std::min(1.0, 3 * 0.125), 1e-12);
}

TEST(PowerTest, OneCompleteParticipantIsNotTested) {
  const ReplicationTest t = testStudy(feedbackDesign(1000), sampleOf({"CF", "F"}, {{3}, {1}}));
  EXPECT_FALSE(t.tested);
  EXPECT_FALSE(t.rejected);
}

TEST(PowerDesignTest, RefusesWhatTheReportDoesNotTest) {
  PowerDesign d = feedbackDesign(1000);
  d.test = PowerTest::kFriedman;
  EXPECT_THROW(checkDesign(d), std::invalid_argument);  // Friedman on a feedback count
  d.test = PowerTest::kWilcoxon;
  d.pair = {{"C", "F"}};
  EXPECT_THROW(checkDesign(d), std::invalid_argument);  // C has no feedback
  d.measure = PowerMeasure::kMae;
  EXPECT_NO_THROW(checkDesign(d));
  d.pair = {{"F", "F"}};
  EXPECT_THROW(checkDesign(d), std::invalid_argument);
  d.pair = {{"CF", "X"}};
  EXPECT_THROW(checkDesign(d), std::invalid_argument);
  d.pair = {{"CF", "F"}};
  d.alpha = 1.0;
  EXPECT_THROW(checkDesign(d), std::invalid_argument);
  EXPECT_THROW(powerMeasureFromKey("punishments"), std::invalid_argument);
  EXPECT_THROW(powerTestFromKey("t"), std::invalid_argument);
}

TEST(PowerDesignTest, SimulatesOnlyTheConditionsTheTestReads) {
  PowerDesign d = feedbackDesign(1000);
  EXPECT_EQ(simulatedConditions(d), (std::vector<std::string>{"CF", "F"}));
  d.measure = PowerMeasure::kEmgError;
  EXPECT_EQ(simulatedConditions(d), (std::vector<std::string>{"C", "CF", "F"}));
  EXPECT_EQ(nullConditions(d), (std::vector<std::string>{"CF", "F"}));
  EXPECT_EQ(referenceCondition(d), "F");
  d.test = PowerTest::kFriedman;
  EXPECT_EQ(nullConditions(d), (std::vector<std::string>{"C", "CF", "F"}));
}

TEST(ReplicationSeedTest, DependsOnCountAndIndexAndFitsDemoStudy) {
  const std::uint64_t s = replicationSeed(7, 9, 0);
  EXPECT_EQ(s, replicationSeed(7, 9, 0));
  EXPECT_NE(s, replicationSeed(7, 9, 1));
  EXPECT_NE(s, replicationSeed(7, 13, 0));
  EXPECT_NE(s, replicationSeed(8, 9, 0));
  for (int i = 0; i < 100; ++i) EXPECT_LT(replicationSeed(7, 9, i), std::uint64_t{1} << 52);
}

TEST(PowerPointTest, CountsRejectionsWithTheirWilsonInterval) {
  std::vector<ReplicationResult> results(10);
  for (int i = 0; i < 5; ++i) results[static_cast<std::size_t>(i)].test.rejected = true;
  const PowerPoint p = powerPoint(9, results);
  EXPECT_EQ(p.participants, 9);
  EXPECT_EQ(p.replications, 10);
  EXPECT_EQ(p.rejections, 5);
  EXPECT_DOUBLE_EQ(p.power, 0.5);
  EXPECT_NEAR(p.wilsonLow, 0.2366, 1e-4);
  EXPECT_NEAR(p.wilsonHigh, 0.7634, 1e-4);
  EXPECT_EQ(participantsForPower({{6, 10, 3, 0.3, 0, 1}, {9, 10, 8, 0.8, 0, 1}}, 0.8), 9);
  EXPECT_EQ(participantsForPower({{6, 10, 3, 0.3, 0, 1}}, 0.8), 0);
}

TEST(PowerCsvTest, HasItsHeaderAndARowAPoint) {
  const std::string csv = powerCsv({{6, 10, 5, 0.5, 0.25, 0.75}});
  EXPECT_EQ(csv,
            "participants,replications,rejections,power,wilson_low,wilson_high\r\n"
            "6,10,5,0.5,0.25,0.75\r\n");
}

// the same seed, the same replications, whatever the threads
TEST(AnalysePowerTest, IsDeterministicForASeedWhateverTheJobs) {
  const PowerDesign d = feedbackDesign(300);
  const PowerAnalysis one = analysePower(d, {4, 5}, 6, 11, 1);
  const PowerAnalysis two = analysePower(d, {4, 5}, 6, 11, 2);
  ASSERT_EQ(one.replications.size(), 12u);
  EXPECT_EQ(replicationsCsv(one.replications), replicationsCsv(two.replications));
  EXPECT_EQ(powerCsv(one.points), powerCsv(two.points));
  EXPECT_NE(replicationsCsv(one.replications),
            replicationsCsv(analysePower(d, {4, 5}, 6, 12, 2).replications));
  EXPECT_EQ(one.replications[7].participants, 5);
  EXPECT_EQ(one.replications[7].index, 1);
  EXPECT_EQ(one.replications[7].seed, replicationSeed(11, 5, 1));
}

// Under --null the C+F run is an F run with the C+F run's own seed: the two samples are
// exchangeable within each participant, and the rejection rate must lie in the binomial 99 %
// band around alpha, alpha ± 2.576 √(alpha (1 − alpha) / R). With 13 participants the
// feedback counts' ties send Wilcoxon to its normal approximation, whose size is near alpha.
TEST(AnalysePowerTest, NullRejectionRateStaysInTheBinomialBandAroundAlpha) {
  PowerDesign d = feedbackDesign(300);
  d.null = true;
  const int replications = 800;
  const PowerAnalysis a = analysePower(d, {13}, replications, 2017, 2);
  const double band = 2.5758 * std::sqrt(d.alpha * (1 - d.alpha) / replications);
  EXPECT_GE(a.points[0].power, d.alpha - band);
  EXPECT_LE(a.points[0].power, d.alpha + band);
  // and without --null the same design tells C+F from F at once (the paper's finding)
  d.null = false;
  EXPECT_GT(analysePower(d, {13}, 20, 2017, 2).points[0].power, 0.5);
}

// a design and a replication's result survive the trip through JSON (a task plan's and a task
// result file's) exactly, and a malformed member is named
TEST(PowerTaskTest, DesignAndResultRoundTripThroughJson) {
  PowerDesign d = feedbackDesign(1234);
  d.measure = PowerMeasure::kMae;
  d.pair = {{"C", "CF"}};
  d.alpha = 0.01;
  d.null = true;
  const PowerDesign back = powerDesignFromJson(parseJson(powerDesignJson(d).dump()), "plan");
  EXPECT_EQ(back.population, d.population);
  EXPECT_EQ(back.params, d.params);
  EXPECT_EQ(back.params.steps, 1234);
  EXPECT_EQ(back.measure, PowerMeasure::kMae);
  EXPECT_EQ(back.test, PowerTest::kWilcoxon);
  EXPECT_EQ(back.pair, d.pair);
  EXPECT_DOUBLE_EQ(back.alpha, 0.01);
  EXPECT_TRUE(back.null);

  const ReplicationResult r = runReplication(feedbackDesign(300), 4, 3, 77);
  const ReplicationResult again =
      replicationResultFromJson(parseJson(replicationResultJson(r).dump()), "task");
  EXPECT_EQ(replicationsCsv({again}), replicationsCsv({r}));
  EXPECT_EQ(again.seed, replicationSeed(77, 4, 3));

  JsonValue bad = powerDesignJson(d);
  bad["alpha"] = "high";
  try {
    powerDesignFromJson(bad, "plan.json");
    FAIL() << "a text alpha was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plan.json: \"alpha\""), std::string::npos) << e.what();
  }
  bad = powerDesignJson(d);
  bad["measure"] = "feedback_count";  // with the pair C,CF: not a test the report makes
  EXPECT_THROW(powerDesignFromJson(bad, "plan.json"), std::invalid_argument);
}

}  // namespace
}  // namespace acrl::power
