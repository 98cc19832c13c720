// core/analysis on a study database whose numbers the test chose (synthetic_study.h) and on a
// small batch folder. Expected values are worked out by hand from those numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "core/analysis/figure_data.h"
#include "core/analysis/report_files.h"
#include "core/analysis/study_loader.h"
#include "core/analysis/study_statistics.h"
#include "core/batch/batch_runner.h"
#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/study/conditions.h"
#include "tests/analysis/synthetic_study.h"
#include "tests/io/temp_dir.h"

namespace acrl::analysis {
namespace {

namespace fs = std::filesystem;

class AnalysisTest : public ::testing::Test {
 protected:
  AnalysisTest() : m_db((m_dir / "study.sqlite").string()) {
    m_study = test::createSyntheticStudy(m_db);
    m_data = loadStudy(m_db, m_study.studyId);
  }

  const ConditionMeasure& row(Measure measure, const std::string& condition) {
    m_statistics = studyStatistics(m_data).measures;
    for (const MeasureStatistics& s : m_statistics)
      if (s.measure == measure)
        for (const ConditionMeasure& c : s.table)
          if (c.condition == condition) return c;
    throw std::runtime_error("no row for " + condition);
  }

  test::TempDir m_dir{"acrl-analysis"};
  store::StudyDatabase m_db;
  test::SyntheticStudy m_study;
  StudyData m_data;
  std::vector<MeasureStatistics> m_statistics;
};

TEST_F(AnalysisTest, AnalysesTheCompleteSessionsAndTheSimulatedRuns) {
  // P0-P2: three sessions each; P3: C only; two simulated runs
  EXPECT_EQ(m_data.runs.size(), 12u);
  EXPECT_EQ(m_data.name, "Synthetic");
  EXPECT_EQ(m_data.participants, m_study.codes);
  std::multiset<std::string> conditions;
  for (const AnalysedRun& r : m_data.runs) {
    conditions.insert(r.condition);
    EXPECT_EQ(r.steps, 1600);
    EXPECT_EQ(r.participant.empty(), r.condition == "simC") << r.condition;
  }
  EXPECT_EQ(conditions.count("C"), 4u);
  EXPECT_EQ(conditions.count("CF"), 3u);
  EXPECT_EQ(conditions.count("F"), 3u);
  EXPECT_EQ(conditions.count("simC"), 2u);
  EXPECT_EQ(conditionsPresent(m_data), (std::vector<std::string>{"C", "CF", "F", "simC"}));
}

TEST_F(AnalysisTest, EachRunCarriesTheArmItRecorded) {
  for (const AnalysedRun& r : m_data.runs)
    EXPECT_EQ(r.arm, isHumanCondition(r.condition) ? "simbody" : "kinematic") << r.source;
}

TEST_F(AnalysisTest, ArmsLineCountsEachArmsRunsAndConditions) {
  // 10 sessions (C x4, CF x3, F x3) on the simbody arm, 2 simC runs on the kinematic one
  EXPECT_EQ(armsLine(m_data),
            "Arms: simbody in 10 runs (C, C+F, F); kinematic in 2 runs (sim(C)).");
  StudyData one = m_data;
  for (AnalysedRun& r : one.runs) r.arm = "simbody";
  EXPECT_EQ(armsLine(one), "Arm: simbody (the simulated Nao) in all 12 runs.");
}

TEST_F(AnalysisTest, ListsTheAbortedPlannedAndPracticeRunsAsExcludedWithTheirReasons) {
  ASSERT_EQ(m_data.excluded.size(), 3u);
  std::set<std::string> statuses;
  for (const ExcludedRun& e : m_data.excluded) {
    statuses.insert(e.status);
    if (e.status == "aborted") {
      EXPECT_EQ(e.condition, "CF");
      EXPECT_EQ(e.participant, m_study.codes[3]);
      EXPECT_NE(e.reason.find("participant felt unwell"), std::string::npos) << e.reason;
    }
    if (e.status == "planned") {
      EXPECT_EQ(e.condition, "F");
    }
    if (e.status == "complete") {
      EXPECT_EQ(e.reason, "practice run");
    }
  }
  EXPECT_EQ(statuses, (std::set<std::string>{"aborted", "planned", "complete"}));
}

TEST_F(AnalysisTest, MaeMediansAndQuartilesAreTheHandComputedOnes) {
  // C: 0.1875 0.25 0.3125 0.75; type 7: median (0.25 + 0.3125) / 2, Q1 at rank 0.75, Q3 at 2.25
  const ConditionMeasure& c = row(Measure::kMae, "C");
  EXPECT_EQ(c.summary.n, 4);
  EXPECT_DOUBLE_EQ(c.summary.median, 0.28125);
  EXPECT_DOUBLE_EQ(c.summary.q1, 0.1875 + 0.75 * 0.0625);
  EXPECT_DOUBLE_EQ(c.summary.q3, 0.3125 + 0.25 * 0.4375);
  // CF: 0.0625 0.125 0.25 -> median 0.125, Q1 halfway 0.0625..0.125, Q3 halfway 0.125..0.25
  const ConditionMeasure& cf = row(Measure::kMae, "CF");
  EXPECT_EQ(cf.summary.n, 3);
  EXPECT_DOUBLE_EQ(cf.summary.median, 0.125);
  EXPECT_DOUBLE_EQ(cf.summary.q1, 0.09375);
  EXPECT_DOUBLE_EQ(cf.summary.q3, 0.1875);
  EXPECT_DOUBLE_EQ(row(Measure::kMae, "F").summary.median, 0.4375);
  EXPECT_DOUBLE_EQ(row(Measure::kMae, "simC").summary.median, (0.5 + 0.625) / 2);
  EXPECT_EQ(row(Measure::kMae, "simC").summary.n, 2);
}

TEST_F(AnalysisTest, FeedbackCountAndEmgErrorMediansAreTheHandComputedOnes) {
  EXPECT_DOUBLE_EQ(row(Measure::kFeedbackCount, "C").summary.median, 0.0);
  EXPECT_DOUBLE_EQ(row(Measure::kFeedbackCount, "CF").summary.median, 30.0);  // 20 30 40
  EXPECT_DOUBLE_EQ(row(Measure::kFeedbackCount, "F").summary.median, 50.0);   // 10 50 60
  // EMG error = (low + high) / 2 per run. C: 0.1875 0.0625 0.25 0.5; CF: 0.09375 0.375 0.25
  EXPECT_DOUBLE_EQ(row(Measure::kEmgError, "C").summary.median, (0.1875 + 0.25) / 2);
  EXPECT_DOUBLE_EQ(row(Measure::kEmgError, "CF").summary.median, 0.25);
  EXPECT_DOUBLE_EQ(row(Measure::kEmgError, "F").summary.median, 0.0);
}

TEST_F(AnalysisTest, FriedmanAndWilcoxonUseTheThreeParticipantsWithEveryConditionComplete) {
  const std::vector<MeasureStatistics> stats = studyStatistics(m_data).measures;
  const MeasureStatistics& mae = stats.at(0);
  ASSERT_EQ(mae.measure, Measure::kMae);
  EXPECT_EQ(mae.completeParticipants,
            (std::vector<std::string>{m_study.codes[0], m_study.codes[1], m_study.codes[2]}));
  ASSERT_TRUE(mae.tested) << mae.note;
  // every participant orders CF < C < F: rank sums 6, 3, 9; Q = 12/36 * 126 - 36 = 6; W = 1
  EXPECT_EQ(mae.friedman.n, 3);
  EXPECT_DOUBLE_EQ(mae.friedman.statistic, 6.0);
  EXPECT_DOUBLE_EQ(mae.friedman.kendallW, 1.0);
  EXPECT_NEAR(mae.friedman.p, std::exp(-3.0), 1e-12);  // chi-square(2) tail at 6
  ASSERT_EQ(mae.pairwise.size(), 3u);
  EXPECT_EQ(mae.pairwise[0].first, "C");
  EXPECT_EQ(mae.pairwise[0].second, "CF");
  // C - CF = 0.125, 0.125, 0.0625: all positive, so W- = 0 and the rank-biserial is 1
  EXPECT_DOUBLE_EQ(mae.pairwise[0].wilcoxon.rankBiserial, 1.0);
  for (const PairwiseComparison& c : mae.pairwise) EXPECT_GE(c.pHolm, c.wilcoxon.p);
}

TEST(AnalysisStatisticsTest, TooFewCompleteParticipantsIsReportedNotThrown) {
  test::TempDir dir("acrl-analysis");
  store::StudyDatabase db((dir / "one.sqlite").string());
  const std::int64_t study =
      db.createStudy("One", 1, test::syntheticParameters().toJson().dump(), "consent:default");
  const std::string code = test::enrol(db, study);
  for (const char* c : {"C", "CF", "F"})
    test::addSession(db, study, code, {c, 0.5, 0.25, 0, 0, {}});
  const StudyStatistics stats = studyStatistics(loadStudy(db, study));
  ASSERT_EQ(stats.measures.size(), 5u);
  for (const MeasureStatistics& s : stats.measures) {
    EXPECT_FALSE(s.tested);
    EXPECT_NE(s.note.find("at least 2 participants"), std::string::npos) << s.note;
    EXPECT_NE(s.note.find("has 1"), std::string::npos) << s.note;
  }
  EXPECT_NE(stats.measures[2].note.find("with C+F and F complete"), std::string::npos)
      << stats.measures[2].note;
  // one participant: no correlation either
  ASSERT_EQ(stats.correlation.conditions.size(), 2u);
  EXPECT_FALSE(stats.correlation.conditions[0].tested);
  EXPECT_NE(stats.correlation.conditions[0].note.find("at least 3 participants"),
            std::string::npos);
  EXPECT_NE(statisticsCsv(stats).find("at least 2 participants"), std::string::npos);
}

TEST_F(AnalysisTest, MaeOverTimeIsTheMeanAndSdOfEachWindowOverTheRuns) {
  const MaeOverTime fig = maeOverTime(m_data);
  EXPECT_EQ(fig.windowSteps, 800);
  EXPECT_DOUBLE_EQ(fig.thresholdRad, 0.05);
  ASSERT_EQ(fig.series.size(), 4u);
  const MaeSeries& c = fig.series[0];
  EXPECT_EQ(c.condition, "C");
  ASSERT_EQ(c.mean.size(), 2u);
  EXPECT_EQ(c.runs, (std::vector<int>{4, 4}));
  const std::vector<double> first = {0.5, 0.25, 0.75, 1.0};  // the C runs' first windows
  double mean = 0.0, ss = 0.0;
  for (double v : first) mean += v / 4;
  for (double v : first) ss += (v - mean) * (v - mean);
  EXPECT_DOUBLE_EQ(c.mean[0], 0.625);
  EXPECT_DOUBLE_EQ(c.sd[0], std::sqrt(ss / 3));
  EXPECT_DOUBLE_EQ(c.mean[1], (0.25 + 0.1875 + 0.3125 + 0.75) / 4);
}

TEST_F(AnalysisTest, EmgWindowIsTheMedianAndIqrOverTheParticipantsOfEachControlCondition) {
  const EmgWindow fig = emgWindow(m_data);
  ASSERT_EQ(fig.ideal.size(), 800u);
  EXPECT_EQ(fig.ideal[399], 0.0);
  EXPECT_EQ(fig.ideal[400], 1.0);
  ASSERT_EQ(fig.bands.size(), 2u);  // C and C+F; F's control signal is simulated
  const EmgBand& c = fig.bands[0];
  EXPECT_EQ(c.condition, "C");
  EXPECT_EQ(c.curves, 4);  // P3's C run counts
  ASSERT_EQ(c.median.size(), 800u);
  // k < 400: emg = emgLow: 0.0625 0.125 0.25 0.5; type 7 quartiles at ranks 0.75 and 2.25
  EXPECT_DOUBLE_EQ(c.median[10], 0.1875);
  EXPECT_DOUBLE_EQ(c.q1[10], 0.0625 + 0.75 * 0.0625);
  EXPECT_DOUBLE_EQ(c.q3[10], 0.25 + 0.25 * 0.25);
  // k >= 400: emg = 1 - emgHigh: 0.5 0.625 0.875 0.9375
  EXPECT_DOUBLE_EQ(c.median[500], 0.75);
  EXPECT_DOUBLE_EQ(c.q1[500], 0.5 + 0.75 * 0.125);
  EXPECT_DOUBLE_EQ(c.q3[500], 0.875 + 0.25 * 0.0625);
  // C+F over three: emgLow 0.125 0.25 0.5 -> median 0.25, Q1 0.1875, Q3 0.375
  const EmgBand& cf = fig.bands[1];
  EXPECT_EQ(cf.condition, "CF");
  EXPECT_EQ(cf.curves, 3);
  EXPECT_DOUBLE_EQ(cf.median[0], 0.25);
  EXPECT_DOUBLE_EQ(cf.q1[0], 0.1875);
  EXPECT_DOUBLE_EQ(cf.q3[0], 0.375);
}

TEST_F(AnalysisTest, FeedbackTimingShowsOneLateWindowOfTheMedianMaeCfRun) {
  const FeedbackTiming fig = feedbackTiming(m_data, 20);
  ASSERT_EQ(fig.series.size(), 2u);  // CF and F; C has no feedback
  EXPECT_EQ(fig.series[0].condition, "CF");
  EXPECT_EQ(fig.series[0].runs, 3);
  EXPECT_DOUBLE_EQ(fig.series[0].windows, 6.0);  // three runs of two windows
  // a naive recount of the CF presses (synthetic_study.h) by 20-step bin of the window
  std::vector<int> expected(40, 0);
  for (auto [count, every, first] :
       {std::tuple{30, 37, 5}, {10, 37, 811}, {20, 41, 5}, {30, 50, 5}})
    for (std::int64_t s : test::pressesEvery(count, every, first)) ++expected[(s % 800) / 20];
  EXPECT_EQ(fig.series[0].counts, expected);
  // C+F MAE: P1 0.0625, P0 0.125, P2 0.25: P0's run, the median; its last whole window is the
  // second of two, steps 800-1599
  EXPECT_EQ(fig.exampleCondition, "CF");
  EXPECT_EQ(fig.exampleLabel, m_study.codes[0]);
  EXPECT_EQ(fig.exampleWindow, 2);
  EXPECT_EQ(fig.exampleWindows, 2);
  EXPECT_NE(fig.exampleRunId, 0);
  // rewards 5 + 37 i in [800, 1600): i = 22..29, k = 19 56 93 130 167 204 241 278
  // punishments 811 + 37 i, i = 0..9: k = 11 48 85 122 159 196 233 270 307 344
  EXPECT_EQ(fig.exampleRewards, 8);
  EXPECT_EQ(fig.examplePunishments, 10);
  std::vector<int> rewards(40, 0), punishments(40, 0);
  for (int k : {19, 56, 93, 130, 167, 204, 241, 278}) ++rewards[k / 20];
  for (int k : {11, 48, 85, 122, 159, 196, 233, 270, 307, 344}) ++punishments[k / 20];
  EXPECT_EQ(fig.exampleRewardCounts, rewards);
  EXPECT_EQ(fig.examplePunishCounts, punishments);
  EXPECT_EQ(fig.exampleRewardCounts[0], 1);
  EXPECT_EQ(fig.examplePunishCounts[17], 1);
  // the window's own target: steps 800.. begin with the ramp down from the high set point
  ASSERT_EQ(fig.targetRad.size(), 800u);
  EXPECT_DOUBLE_EQ(fig.targetRad[0], 1.22);
  EXPECT_DOUBLE_EQ(fig.targetRad[300], 0.35);
  EXPECT_DOUBLE_EQ(fig.targetRad[799], 1.22);
}

TEST_F(AnalysisTest, PressesAreCountedApartAndPerStepWhileTheTargetMovesAndRests) {
  // the target moves on steps 401-450, 801-850 and 1201-1250 (a 50-step ramp whose first step
  // still holds the set point): 150 steps; the other 1449 after step 0 rest
  const AnalysedRun* p0cf = nullptr;
  const AnalysedRun* c = nullptr;
  for (const AnalysedRun& r : m_data.runs) {
    if (r.participant == m_study.codes[0] && r.condition == "CF") p0cf = &r;
    if (r.participant == m_study.codes[0] && r.condition == "C") c = &r;
  }
  ASSERT_TRUE(p0cf && c);
  EXPECT_EQ(p0cf->rewards, 30);
  EXPECT_EQ(p0cf->punishments, 10);
  EXPECT_EQ(p0cf->refused, 2);
  EXPECT_EQ(p0cf->pressSteps.size(), 40u);
  // moving: rewards 412, 449, 819 and punishments 811, 848; the other 35 at rest
  ASSERT_TRUE(p0cf->pressesMovingPerStep && p0cf->pressesRestPerStep);
  EXPECT_DOUBLE_EQ(*p0cf->pressesMovingPerStep, 5.0 / 150.0);
  EXPECT_DOUBLE_EQ(*p0cf->pressesRestPerStep, 35.0 / 1449.0);
  // C has no feedback: no rates
  EXPECT_FALSE(c->pressesMovingPerStep.has_value());
  EXPECT_FALSE(c->pressesRestPerStep.has_value());
}

TEST_F(AnalysisTest, PerRunCsvHasTheHandCountedColumns) {
  const CsvTable t = parseCsv(perRunCsv(m_data), "per_run.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  const auto cell = [&](std::size_t row, const char* column) {
    return t.rows[row][t.column(column, "per_run.csv")];
  };
  std::size_t p0cf = 0, p2f = 0, p1c = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (cell(i, "participant") == m_study.codes[0] && cell(i, "condition") == "CF") p0cf = i;
    if (cell(i, "participant") == m_study.codes[2] && cell(i, "condition") == "F") p2f = i;
    if (cell(i, "participant") == m_study.codes[1] && cell(i, "condition") == "C") p1c = i;
  }
  EXPECT_EQ(cell(p0cf, "feedback_count"), "40");
  EXPECT_EQ(cell(p0cf, "rewards"), "30");
  EXPECT_EQ(cell(p0cf, "punishments"), "10");
  EXPECT_EQ(cell(p0cf, "refused"), "2");
  EXPECT_DOUBLE_EQ(*parseDouble(cell(p0cf, "presses_moving_per_step")), 5.0 / 150.0);
  EXPECT_DOUBLE_EQ(*parseDouble(cell(p0cf, "presses_rest_per_step")), 35.0 / 1449.0);
  // P2's F: rewards 5 + 31 i (40), punishments 20 + 31 i (10, up to step 299); moving: the
  // rewards 408, 439, 811, 842 and 1214, 5 of the 50
  EXPECT_EQ(cell(p2f, "rewards"), "40");
  EXPECT_EQ(cell(p2f, "punishments"), "10");
  EXPECT_EQ(cell(p2f, "refused"), "0");
  EXPECT_DOUBLE_EQ(*parseDouble(cell(p2f, "presses_moving_per_step")), 5.0 / 150.0);
  EXPECT_DOUBLE_EQ(*parseDouble(cell(p2f, "presses_rest_per_step")), 45.0 / 1449.0);
  // C: no feedback, empty rates
  EXPECT_EQ(cell(p1c, "rewards"), "0");
  EXPECT_EQ(cell(p1c, "presses_moving_per_step"), "");
  EXPECT_EQ(cell(p1c, "presses_rest_per_step"), "");
  // the reaction delay in the runs the participant controls: the synthetic EMG steps with the
  // ideal at every change (400, 800, 1200), so 0; F's control is simulated: empty
  EXPECT_EQ(cell(p1c, "reaction_delay_steps"), "0");
  EXPECT_EQ(cell(p0cf, "reaction_delay_steps"), "0");
  EXPECT_EQ(cell(p2f, "reaction_delay_steps"), "");
  // P3's C run sits at 0.5 whatever the ideal (emgLow = emgHigh = 0.5): no change answered
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (cell(i, "participant") == m_study.codes[3]) {
      EXPECT_EQ(cell(i, "reaction_delay_steps"), "");
    }
  }
}

TEST_F(AnalysisTest, FeedbackIsTestedCfAgainstFOnlyWithItsEffectSizes) {
  const StudyStatistics stats = studyStatistics(m_data);
  const MeasureStatistics& count = stats.measures.at(2);
  ASSERT_EQ(count.measure, Measure::kFeedbackCount);
  EXPECT_EQ(count.testedConditions, (std::vector<std::string>{"CF", "F"}));
  ASSERT_TRUE(count.tested) << count.note;
  EXPECT_FALSE(count.hasFriedman);
  ASSERT_EQ(count.pairwise.size(), 1u);
  EXPECT_EQ(count.pairwise[0].first, "CF");
  EXPECT_EQ(count.pairwise[0].second, "F");
  // CF - F: P0 40 - 60 = -20, P1 20 - 10 = +10, P2 30 - 50 = -20. Ranks of |d|: 10 -> 1,
  // 20 -> 2.5 twice: W+ = 1, W- = 5, T = 1. Tied: the normal approximation, mean 3, variance
  // 3·4·7/24 - (2³ - 2)/48 = 3.375, continuity-corrected offset -1.5
  const WilcoxonResult& w = count.pairwise[0].wilcoxon;
  EXPECT_DOUBLE_EQ(w.wPlus, 1.0);
  EXPECT_DOUBLE_EQ(w.wMinus, 5.0);
  EXPECT_EQ(w.method, PValueMethod::kNormalApproximation);
  const double z = -1.5 / std::sqrt(3.375);
  EXPECT_NEAR(w.z, z, 1e-12);
  EXPECT_NEAR(w.r, z / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(w.rankBiserial, -4.0 / 6.0, 1e-12);
  EXPECT_NEAR(w.p, std::erfc(1.5 / std::sqrt(3.375) / std::sqrt(2.0)), 1e-12);
  // rewards: CF 30 20 30, F 60 10 40: d = -30 +10 -10, ranks 3, 1.5, 1.5: W+ 1.5, W- 4.5
  const MeasureStatistics& rewards = stats.measures.at(3);
  ASSERT_EQ(rewards.measure, Measure::kRewards);
  EXPECT_DOUBLE_EQ(rewards.pairwise.at(0).wilcoxon.wPlus, 1.5);
  EXPECT_DOUBLE_EQ(rewards.pairwise.at(0).wilcoxon.rankBiserial, -0.5);
  // punishments: CF 10 0 0, F 0 0 10: d = +10, 0, -10: one zero dropped, W+ = W- = 1.5
  const MeasureStatistics& punishments = stats.measures.at(4);
  EXPECT_EQ(punishments.pairwise.at(0).wilcoxon.nNonZero, 2);
  EXPECT_DOUBLE_EQ(punishments.pairwise.at(0).wilcoxon.rankBiserial, 0.0);
  // statistics.csv: one Wilcoxon row per feedback measure, saying why C is left out
  const std::string csv = statisticsCsv(stats);
  EXPECT_EQ(csv.find("feedback_count,friedman"), std::string::npos) << csv;
  EXPECT_NE(csv.find("feedback_count,wilcoxon,CF|F,3,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("no feedback by design"), std::string::npos);
}

TEST_F(AnalysisTest, FeedbackAndMaeAreCorrelatedAcrossParticipantsByCondition) {
  const FeedbackAndPerformance fp = studyStatistics(m_data).correlation;
  ASSERT_EQ(fp.conditions.size(), 2u);
  // C+F: feedback 40 20 30 (ranks 3 1 2), MAE 0.125 0.0625 0.25 (ranks 2 1 3): centred
  // (1, -1, 0) and (0, -1, 1): ρ = 1 / 2. For n = 3 every pairing has |ρ| ≥ 1/2: p = 1
  const FeedbackMaeCorrelation& cf = fp.conditions[0];
  EXPECT_EQ(cf.condition, "CF");
  ASSERT_TRUE(cf.tested) << cf.note;
  ASSERT_EQ(cf.points.size(), 3u);
  EXPECT_EQ(cf.points[0].participant, 0);
  EXPECT_DOUBLE_EQ(cf.points[0].feedback, 40.0);
  EXPECT_DOUBLE_EQ(cf.points[0].mae, 0.125);
  EXPECT_NEAR(cf.spearman.rho, 0.5, 1e-12);
  EXPECT_NEAR(cf.spearman.p, 1.0, 1e-12);
  // F: feedback 60 10 50 and MAE 0.5 0.375 0.4375 both rank 3 1 2: ρ = 1; 2 of the 6
  // pairings reach |ρ| = 1: p = 1/3
  const FeedbackMaeCorrelation& f = fp.conditions[1];
  EXPECT_NEAR(f.spearman.rho, 1.0, 1e-12);
  EXPECT_NEAR(f.spearman.p, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(f.spearman.method, SpearmanPMethod::kExact);
  const std::string csv = statisticsCsv(studyStatistics(m_data));
  EXPECT_NE(csv.find("feedback_count_vs_mae_rad,spearman,F,3,1,1,"), std::string::npos) << csv;
}

TEST_F(AnalysisTest, FeedbackByConditionHoldsTheRewardsAndPunishmentsApart) {
  const FeedbackByCondition fig = feedbackByCondition(m_data);
  ASSERT_EQ(fig.rewards.conditions.size(), 4u);
  EXPECT_EQ(fig.rewards.measure, Measure::kRewards);
  EXPECT_EQ(fig.punishments.measure, Measure::kPunishments);
  // C+F rewards 30 20 30, punishments 10 0 0; F rewards 60 10 40, punishments 0 0 10
  EXPECT_DOUBLE_EQ(fig.rewards.conditions[1].box.median, 30.0);
  EXPECT_DOUBLE_EQ(fig.punishments.conditions[1].box.median, 0.0);
  EXPECT_DOUBLE_EQ(fig.punishments.conditions[1].points[0].value, 10.0);
  EXPECT_DOUBLE_EQ(fig.rewards.conditions[2].box.median, 40.0);
  EXPECT_DOUBLE_EQ(fig.punishments.conditions[2].box.q3, 5.0);
}

TEST(BoxStatsTest, WhiskersReachTheLastDatumWithinOneAndAHalfIqr) {
  // type 7: Q1 = 2, Q3 = 4, IQR 2, fences -1 and 7
  const BoxStats b = boxStats({4, 100, 1, 3, 2});
  EXPECT_EQ(b.n, 5);
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.lowerWhisker, 1.0);
  EXPECT_DOUBLE_EQ(b.upperWhisker, 4.0);
  EXPECT_EQ(b.outliers, std::vector<double>{100.0});
  EXPECT_THROW(boxStats({}), std::invalid_argument);
}

TEST_F(AnalysisTest, BoxFiguresCarryEachParticipantForTheLinesAcrossConditions) {
  const MeasureByCondition fig = measureByCondition(m_data, Measure::kFeedbackCount);
  ASSERT_EQ(fig.conditions.size(), 4u);
  EXPECT_EQ(fig.participants, m_study.codes);
  const ConditionBox& cf = fig.conditions[1];
  EXPECT_EQ(cf.condition, "CF");
  ASSERT_EQ(cf.points.size(), 3u);
  EXPECT_EQ(cf.points[0].participant, 0);
  EXPECT_DOUBLE_EQ(cf.points[0].value, 40.0);
  EXPECT_DOUBLE_EQ(cf.box.median, 30.0);
  for (const BoxPoint& p : fig.conditions[3].points) EXPECT_EQ(p.participant, -1);  // simC
}

// A tiny batch written by the batch runner itself.
BatchResult tinyBatch(const fs::path& out, bool writeSteps) {
  BatchOptions o;
  o.params.steps = 900;
  o.params.maeTailSteps = 400;
  o.conditions = {findCondition("simC"), findCondition("simCF")};
  o.runs = 2;
  o.outDir = out;
  o.writeSteps = writeSteps;
  return runBatch(o);
}

TEST(BatchFolderTest, RecomputedMetricsMatchTheBatchsOwn) {
  test::TempDir dir("acrl-analysis");
  const BatchResult batch = tinyBatch(dir / "b", true);
  const StudyData data = loadBatchFolder(dir / "b");
  ASSERT_EQ(data.runs.size(), 4u);
  EXPECT_TRUE(data.excluded.empty());
  EXPECT_TRUE(data.participants.empty());
  EXPECT_EQ(data.params.maeTailSteps, 400);
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    EXPECT_EQ(data.runs[i].condition, batch.rows[i].condition);
    EXPECT_EQ(data.runs[i].steps, 900);
    EXPECT_DOUBLE_EQ(data.runs[i].metrics.mae, batch.rows[i].mae);
    EXPECT_EQ(data.runs[i].metrics.feedbackCount, batch.rows[i].feedbackCount);
    EXPECT_EQ(data.runs[i].arm, "kinematic");  // batch's default
  }
}

TEST(BatchFolderTest, RunsWithoutStepCsvsAreExcluded) {
  test::TempDir dir("acrl-analysis");
  tinyBatch(dir / "b", false);
  const StudyData data = loadBatchFolder(dir / "b");
  EXPECT_TRUE(data.runs.empty());
  ASSERT_EQ(data.excluded.size(), 4u);
  EXPECT_NE(data.excluded[0].reason.find("--no-steps"), std::string::npos);
}

TEST(BatchFolderTest, AMissingFolderOrABrokenStepCsvIsAnErrorNamingIt) {
  test::TempDir dir("acrl-analysis");
  try {
    loadBatchFolder(dir / "nowhere");
    FAIL() << "no error";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere"), std::string::npos) << e.what();
  }
  tinyBatch(dir / "b", true);
  writeTextFileAtomic(dir / "b" / "runs" / "simC-seed2.csv", "step,error_rad\n1,x\n");
  try {
    loadBatchFolder(dir / "b");
    FAIL() << "no error";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("simC-seed2.csv"), std::string::npos) << e.what();
  }
}

TEST_F(AnalysisTest, ReportTablesHaveOneRowPerConditionAndTest) {
  const StudyStatistics stats = studyStatistics(m_data);
  const auto lines = [](const std::string& text) {
    return std::count(text.begin(), text.end(), '\n');
  };
  EXPECT_EQ(lines(conditionsSummaryCsv(stats)), 1 + 5 * 4);  // header, 5 measures x 4 conditions
  // header, (Friedman + 3 pairs) x 2, C+F vs F x 3 feedback measures, Spearman in C+F and F
  EXPECT_EQ(lines(statisticsCsv(stats)), 1 + 4 * 2 + 3 + 2);
  EXPECT_EQ(lines(perRunCsv(m_data)), 1 + 12);
  // the last column names each run's arm (CSV lines end in CRLF)
  const std::string perRun = perRunCsv(m_data);
  EXPECT_NE(perRun.find(",source,arm\r\n"), std::string::npos);
  std::size_t simbodyRows = 0, kinematicRows = 0;
  for (std::size_t at = perRun.find(",simbody\r\n"); at != std::string::npos;
       at = perRun.find(",simbody\r\n", at + 1))
    ++simbodyRows;
  for (std::size_t at = perRun.find(",kinematic\r\n"); at != std::string::npos;
       at = perRun.find(",kinematic\r\n", at + 1))
    ++kinematicRows;
  EXPECT_EQ(kinematicRows, 2u);
  EXPECT_EQ(simbodyRows, 10u);
  const std::string md = summaryMarkdown(m_data, stats, {{"MAE over time", {"fig1.png"}}});
  EXPECT_NE(md.find("3 runs excluded"), std::string::npos);
  EXPECT_NE(md.find("Arms: simbody in 10 runs"), std::string::npos);
  EXPECT_NE(md.find("participant felt unwell"), std::string::npos);
  EXPECT_NE(md.find("Kendall's W = 1.000"), std::string::npos);
  EXPECT_NE(md.find("(fig1.png)"), std::string::npos);
  EXPECT_NE(md.find("C is left out of the feedback tests"), std::string::npos);
  EXPECT_NE(md.find("| C+F vs F | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Feedback and performance"), std::string::npos);
  EXPECT_NE(md.find("| F | 3 | 1.000 | 0.333 (exact) |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Feedback while the target moves"), std::string::npos);
  EXPECT_NE(md.find("| C | 3 | 0.0 | 0.0 | 0.0 |"), std::string::npos) << md;  // P3: none
}

}  // namespace
}  // namespace acrl::analysis
