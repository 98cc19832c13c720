// A power analysis through the sweep machinery (core/sweep/power_sweep.h): its plan survives
// plan.json, `sweep run` of it gives the replications power::analysePower() gives in one
// process with the same seed, and collect turns them into the same power curve.
#include <gtest/gtest.h>

#include "core/human/population.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/power/power_curve.h"
#include "core/sweep/power_sweep.h"
#include "core/sweep/sweep_collect.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_status.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

power::PowerDesign shortDesign() {
  power::PowerDesign d;
  d.population = human::loadPopulation("paper2017");
  d.params.steps = 300;
  d.params.maeTailSteps = 150;
  return d;  // feedback count, Wilcoxon of C+F against F
}

TEST(PowerSweep, ThePlanHasATaskPerReplicationWithItsStudySeed) {
  const SweepPlan plan = makePowerSweepPlan(shortDesign(), {4, 6}, 3, 11);
  ASSERT_EQ(plan.tasks.size(), 6u);
  EXPECT_EQ(plan.kind, SweepKind::kPower);
  EXPECT_EQ(plan.pointCount(), 2);
  const SweepTask& t = plan.tasks[4];  // size 6, replication 1
  EXPECT_EQ(t.number, 5);
  EXPECT_EQ(t.point, 2);
  EXPECT_EQ(t.run, 1);
  EXPECT_EQ(t.values.at("participants"), "6");
  EXPECT_EQ(t.seed, power::replicationSeed(11, 6, 1));
  EXPECT_TRUE(t.condition.empty());

  const SweepPlan back = sweepPlanFromJson(parseJson(sweepPlanJson(plan).dump(1)), "plan.json");
  EXPECT_EQ(back.kind, SweepKind::kPower);
  EXPECT_EQ(powerParticipantsOf(back), (std::vector<int>{4, 6}));
  EXPECT_EQ(back.tasks[4].seed, t.seed);
  const power::PowerDesign d = powerDesignOf(back);
  EXPECT_EQ(d.population, shortDesign().population);
  EXPECT_EQ(d.params.steps, 300);
  EXPECT_EQ(d.measure, power::PowerMeasure::kFeedbackCount);
}

TEST(PowerSweep, RefusesWhatThePowerAnalysisRefuses) {
  EXPECT_THROW(makePowerSweepPlan(shortDesign(), {}, 3, 1), SweepError);
  EXPECT_THROW(makePowerSweepPlan(shortDesign(), {1, 4}, 3, 1), SweepError);
  EXPECT_THROW(makePowerSweepPlan(shortDesign(), {4, 4}, 3, 1), SweepError);
  EXPECT_THROW(makePowerSweepPlan(shortDesign(), {4}, 0, 1), SweepError);
  power::PowerDesign friedmanOnFeedback = shortDesign();
  friedmanOnFeedback.test = power::PowerTest::kFriedman;
  EXPECT_THROW(makePowerSweepPlan(friedmanOnFeedback, {4}, 3, 1), SweepError);
}

TEST(PowerSweep, RunAndCollectGiveTheReplicationsOfOneProcess) {
  const test::TempDir dir("power-sweep");
  const power::PowerDesign design = shortDesign();
  writeSweepPlan(makePowerSweepPlan(design, {4, 6}, 4, 11), dir.path(), false);
  // in two ranges, as two array tasks would run it
  EXPECT_EQ(runSweep({dir.path(), 2, TaskRange{1, 5}}).ran, 5);
  EXPECT_FALSE(sweepStatus(dir.path()).allDone());
  EXPECT_THROW(collectSweep(dir.path()), SweepError);  // not finished
  EXPECT_EQ(runSweep({dir.path(), 1, std::nullopt}).ran, 3);
  EXPECT_TRUE(sweepStatus(dir.path()).allDone());

  const power::PowerAnalysis swept = powerAnalysisOf(collectSweep(dir.path()));
  const power::PowerAnalysis direct = power::analysePower(design, {4, 6}, 4, 11, 1);
  ASSERT_EQ(swept.replications.size(), 8u);
  EXPECT_EQ(power::replicationsCsv(swept.replications),
            power::replicationsCsv(direct.replications));
  EXPECT_EQ(power::powerCsv(swept.points), power::powerCsv(direct.points));
  // a replication's result file holds its test, not a run's metrics
  const JsonValue r = parseJson(readTextFile(sweepTaskFile(dir.path(), 6)));
  EXPECT_TRUE(r.contains("rejected"));
  EXPECT_FALSE(r.contains("mae_rad"));
  EXPECT_EQ(r.at("n").asNumber(), direct.replications[5].test.n);
  EXPECT_EQ(r.at("p").asNumber(), direct.replications[5].test.p);
}

TEST(PowerSweep, AReplicationThatCannotRunFailsAndIsReported) {
  SweepTask t;
  t.number = 3;
  t.seed = 5;  // no "participants" value
  const SweepTaskResult r = runPowerTask(shortDesign(), t);
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.message.find("study size"), std::string::npos) << r.message;
  EXPECT_FALSE(r.test.has_value());
}

}  // namespace
}  // namespace acrl
