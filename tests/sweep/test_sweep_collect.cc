// sweep collect: every task's result or a refusal, and the points' medians and quartiles as
// computed by hand (quartiles of type 7, as R's quantile()).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/csv.h"
#include "core/io/text_file.h"
#include "core/sweep/sweep_collect.h"
#include "core/sweep/sweep_runner.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

// plan: smear 0.1, 0.9 x simC x 4 runs; task results written by hand with these MAEs
SweepPlan writeFakeSweep(const fs::path& dir, const std::vector<double>& mae,
                         const std::vector<std::string>& status) {
  const SweepPlan plan = makeSweepPlan(Parameters(), {parseGridAxis("smear=0.1,0.9", Parameters())},
                                       {"simC"}, 4, 1, false);
  writeSweepPlan(plan, dir, false);
  fs::create_directories(dir / "tasks");
  for (const SweepTask& t : plan.tasks) {
    SweepTaskResult r = SweepTaskResult::of(t);
    r.maeRad = mae[static_cast<std::size_t>(t.number - 1)];
    r.status = status[static_cast<std::size_t>(t.number - 1)];
    r.feedbackCount = 10 * t.number;
    r.convergenceStep = t.number == 1 ? 500 : -1;
    writeTextFileAtomic(sweepTaskFile(dir, t.number), sweepTaskResultJson(r).dump(0));
  }
  return plan;
}

const std::vector<double> kMae = {1, 2, 3, 4, 0.4, 0.1, 9, 0.3};
const std::vector<std::string> kStatus = {"complete", "complete", "complete", "complete",
                                          "complete", "complete", "diverged", "complete"};

TEST(SweepCollect, PointsHoldTheMediansAndQuartilesOfTheirCompleteRuns) {
  const test::TempDir dir("sweep-collect");
  writeFakeSweep(dir.path(), kMae, kStatus);
  const SweepResults results = collectSweep(dir.path());
  ASSERT_EQ(results.results.size(), 8u);
  const std::vector<SweepPointSummary> points = summarizeSweepPoints(results);
  ASSERT_EQ(points.size(), 2u);
  // 1, 2, 3, 4: median 2.5; q1 at rank 0.75: 1.75; q3 at rank 2.25: 3.25
  EXPECT_EQ(points[0].values, std::vector<std::string>{"0.1"});
  EXPECT_EQ(points[0].mae.n, 4);
  EXPECT_DOUBLE_EQ(points[0].mae.median, 2.5);
  EXPECT_DOUBLE_EQ(points[0].mae.q1, 1.75);
  EXPECT_DOUBLE_EQ(points[0].mae.q3, 3.25);
  EXPECT_DOUBLE_EQ(points[0].feedbackCount.median, 25.0);  // 10, 20, 30, 40
  EXPECT_EQ(points[0].converged, 1);
  EXPECT_DOUBLE_EQ(points[0].convergenceStep.median, 500.0);
  // 0.4, 0.1, 0.3 (the diverged run left out): median 0.3, q1 0.2, q3 0.35
  EXPECT_EQ(points[1].mae.n, 3);
  EXPECT_EQ(points[1].diverged, 1);
  EXPECT_NEAR(points[1].mae.median, 0.3, 1e-15);
  EXPECT_NEAR(points[1].mae.q1, 0.2, 1e-15);
  EXPECT_NEAR(points[1].mae.q3, 0.35, 1e-15);

  const CsvTable table = parseCsv(sweepPointsCsv(results, points), "points.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][table.column("smear", "")], "0.1");
  EXPECT_EQ(table.rows[0][table.column("mae_rad_median", "")], "2.5");
  EXPECT_EQ(table.rows[0][table.column("mae_rad_q1", "")], "1.75");
  EXPECT_EQ(table.rows[1][table.column("n", "")], "3");
  EXPECT_EQ(table.rows[1][table.column("diverged", "")], "1");
  EXPECT_EQ(table.rows[1][table.column("convergence_step_median", "")], "");  // none settled

  const CsvTable runs = parseCsv(sweepRunsCsv(results), "runs.csv");
  ASSERT_EQ(runs.rows.size(), 8u);
  EXPECT_EQ(runs.rows[6][runs.column("status", "")], "diverged");
  EXPECT_EQ(runs.rows[6][runs.column("smear", "")], "0.9");
  EXPECT_EQ(runs.rows[6][runs.column("run", "")], "2");
  EXPECT_EQ(runs.rows[6][runs.column("seed", "")], "3");

  const std::vector<SweepCurve> curves = sweepCurves(results);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_DOUBLE_EQ(curves[0].median[0], 2.5);
  EXPECT_NEAR(curves[0].median[1], 0.3, 1e-15);
  EXPECT_EQ(curves[0].n, (std::vector<int>{4, 3}));
  EXPECT_TRUE(sweepHeatMaps(results).empty());  // one swept key: no pair
}

std::string refusal(const fs::path& dir) {
  try {
    collectSweep(dir);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(collected)";
}

TEST(SweepCollect, MissingFailedAndForeignResultsAreRefused) {
  const test::TempDir dir("sweep-collect");
  writeFakeSweep(dir.path(), kMae, kStatus);
  fs::remove(sweepTaskFile(dir.path(), 3));
  fs::remove(sweepTaskFile(dir.path(), 6));
  writeTextFileAtomic(sweepFailedFile(dir.path(), 6),
                      "{\"status\": \"failed\", \"message\": \"x\"}");
  const std::string missing = refusal(dir.path());
  EXPECT_NE(missing.find("1 task(s) missing (3)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("1 failed (6)"), std::string::npos) << missing;

  const test::TempDir other("sweep-collect");
  writeFakeSweep(other.path(), kMae, kStatus);
  // task 2's file holding task 5's result: a result of another task
  fs::copy_file(sweepTaskFile(other.path(), 5), sweepTaskFile(other.path(), 2),
                fs::copy_options::overwrite_existing);
  EXPECT_NE(refusal(other.path()).find("another task"), std::string::npos);
}

TEST(SweepCollect, APairOfSweptKeysGetsAHeatMapOfMedians) {
  const test::TempDir dir("sweep-collect");
  const SweepPlan plan = makeSweepPlan(Parameters(),
                                       {parseGridAxis("smear=0.1,0.9", Parameters()),
                                        parseGridAxis("thresholdRad=0.03,0.05,0.08", Parameters())},
                                       {"simC"}, 1, 1, false);
  writeSweepPlan(plan, dir.path(), false);
  fs::create_directories(dir.path() / "tasks");
  for (const SweepTask& t : plan.tasks) {
    SweepTaskResult r = SweepTaskResult::of(t);
    r.maeRad = 0.01 * t.point;
    writeTextFileAtomic(sweepTaskFile(dir.path(), t.number), sweepTaskResultJson(r).dump(0));
  }
  const std::vector<SweepHeatMap> maps = sweepHeatMaps(collectSweep(dir.path()));
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_EQ(maps[0].keyX, "smear");
  EXPECT_EQ(maps[0].keyY, "thresholdRad");
  // point = 3 x (smear index) + thresholdRad index + 1
  EXPECT_DOUBLE_EQ(maps[0].median[0][0], 0.01);
  EXPECT_DOUBLE_EQ(maps[0].median[0][2], 0.03);
  EXPECT_DOUBLE_EQ(maps[0].median[1][1], 0.05);
}

}  // namespace
}  // namespace acrl
