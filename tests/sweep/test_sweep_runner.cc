// sweep run and sweep status: results match simulateRun, a killed sweep resumes, claims of dead
// processes are taken over and live ones left alone, a failed task is recorded and rerun.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/human/population.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/study/run.h"
#include "core/study/simulated_participant.h"
#include "core/sweep/claim_refresher.h"
#include "core/sweep/sweep_claim.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_status.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

Parameters shortRuns() {
  Parameters p;
  p.set("steps", "300");
  p.set("maeTailSteps", "100");
  return p;
}

// 2 smear values x simC, simCF x 3 runs: 12 tasks
SweepPlan writePlan(const fs::path& dir) {
  const Parameters base = shortRuns();
  const SweepPlan plan =
      makeSweepPlan(base, {parseGridAxis("smear=0.1,0.9", base)}, {"simC", "simCF"}, 3, 5, false);
  writeSweepPlan(plan, dir, false);
  return plan;
}

SweepTaskResult resultOf(const fs::path& dir, int task) {
  const fs::path file = sweepTaskFile(dir, task);
  return sweepTaskResultFromJson(parseJson(readTextFile(file)), file.string());
}

// the pid of a process that has exited (and been reaped): a claim of it is stale
long deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

void writeClaim(const fs::path& file, long pid) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::ofstream(file) << pid << " " << host << "\n";
}

TEST(SweepRunner, EachTaskGetsTheMetricsOfItsOwnRun) {
  const test::TempDir dir("sweep-runner");
  const SweepPlan plan = writePlan(dir.path());
  const SweepRunSummary s = runSweep({dir.path(), 2, std::nullopt});
  EXPECT_EQ(s.tasks, 12);
  EXPECT_EQ(s.ran, 12);
  EXPECT_EQ(s.failed + s.alreadyDone + s.busy, 0);
  for (int n : {1, 8, 12}) {
    const SweepTask& t = plan.tasks[static_cast<std::size_t>(n - 1)];
    Parameters p = shortRuns();
    p.set("smear", t.values.at("smear"));
    const RunResult direct = simulateRun(p, *findCondition(t.condition), t.seed);
    const SweepTaskResult r = resultOf(dir.path(), n);
    EXPECT_TRUE(r.matches(t));
    EXPECT_EQ(r.status, "complete");
    EXPECT_EQ(r.maeRad, direct.metrics.mae) << n;
    EXPECT_EQ(r.emgError, direct.metrics.emgError) << n;
    EXPECT_EQ(r.feedbackCount, direct.metrics.feedbackCount) << n;
    EXPECT_EQ(r.rewards, direct.metrics.rewardCount) << n;
    EXPECT_EQ(r.punishments, direct.metrics.punishCount) << n;
    EXPECT_EQ(r.convergenceStep, direct.metrics.convergenceStep) << n;
  }
  EXPECT_GT(resultOf(dir.path(), 12).feedbackCount, 0);  // simCF is given feedback
  EXPECT_FALSE(fs::exists(dir.path() / "steps"));        // summaries only
  const SweepStatus status = sweepStatus(dir.path());
  EXPECT_TRUE(status.allDone());
  EXPECT_EQ(status.done, 12);
}

TEST(SweepRunner, AKilledSweepResumesWithTheTasksItLacks) {
  const test::TempDir dir("sweep-runner");
  writePlan(dir.path());
  runSweep({dir.path(), 1, TaskRange{1, 12}});
  const std::string before = readTextFile(sweepTaskFile(dir.path(), 5));
  // as a kill leaves it: results missing or empty, a stale claim, a half-written temporary file
  fs::remove(sweepTaskFile(dir.path(), 3));
  fs::remove(sweepTaskFile(dir.path(), 5));
  fs::remove(sweepTaskFile(dir.path(), 9));
  writeClaim(sweepClaimFile(dir.path(), 5), deadPid());
  std::ofstream(sweepTaskFile(dir.path(), 7)).flush();  // emptied by a power cut
  std::ofstream(sweepTaskFile(dir.path(), 9).string() + ".partial-1") << "{\"task\": 9, \"mae";
  const SweepStatus lacking = sweepStatus(dir.path());
  EXPECT_EQ(lacking.done, 8);
  EXPECT_EQ(lacking.missing, 4);  // the stale claim's task counts as missing, not running
  EXPECT_EQ(lacking.running, 0);
  EXPECT_EQ(lacking.missingTasks, (std::vector<int>{3, 5, 7, 9}));

  const SweepRunSummary s = runSweep({dir.path(), 2, std::nullopt});
  EXPECT_EQ(s.ran, 4);
  EXPECT_EQ(s.alreadyDone, 8);
  EXPECT_FALSE(fs::exists(sweepClaimFile(dir.path(), 5)));
  const JsonValue a = parseJson(before), b = parseJson(readTextFile(sweepTaskFile(dir.path(), 5)));
  EXPECT_EQ(a.at("mae_rad").asNumber(), b.at("mae_rad").asNumber());  // the same run again
  EXPECT_TRUE(sweepStatus(dir.path()).allDone());
}

TEST(SweepRunner, ATaskClaimedByALiveProcessIsLeftToIt) {
  const test::TempDir dir("sweep-runner");
  writePlan(dir.path());
  fs::create_directories(dir.path() / "tasks");
  writeClaim(sweepClaimFile(dir.path(), 4), static_cast<long>(::getpid()));
  const SweepRunSummary s = runSweep({dir.path(), 1, TaskRange{3, 6}});
  EXPECT_EQ(s.tasks, 4);
  EXPECT_EQ(s.ran, 3);
  EXPECT_EQ(s.busy, 1);
  EXPECT_FALSE(fs::exists(sweepTaskFile(dir.path(), 4)));
  const SweepStatus status = sweepStatus(dir.path());
  EXPECT_EQ(status.done, 3);
  EXPECT_EQ(status.running, 1);
  EXPECT_EQ(status.missing, 8);
  EXPECT_FALSE(status.allDone());
}

TEST(SweepRunner, OnlyOneOfTwoClaimsOfOneTaskSucceeds) {
  const test::TempDir dir("sweep-runner");
  const fs::path file = dir.path() / "000001.claim";
  std::optional<TaskClaim> first = TaskClaim::acquire(file);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(readTextFile(file), TaskClaim::ownText());
  EXPECT_FALSE(TaskClaim::acquire(file).has_value());
  first.reset();
  EXPECT_FALSE(fs::exists(file));  // released
  writeClaim(file, deadPid());
  EXPECT_TRUE(readClaim(file)->stale);
  EXPECT_TRUE(TaskClaim::acquire(file).has_value());  // taken over
}

TEST(SweepRunner, AFailedTaskIsRecordedReportedAndRunAgain) {
  const test::TempDir dir("sweep-runner");
  writePlan(dir.path());
  // a plan edited by hand: task 2's smear outside [0, 1] makes its run refuse to start
  const fs::path planFile = dir.path() / "plan.json";
  std::string text = readTextFile(planFile);
  const std::size_t at = text.find("\"smear\": \"0.1\"", text.find("\"task\": 2,"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"smear\": \"1.5\"");
  writeTextFileAtomic(planFile, text);

  const SweepRunSummary s = runSweep({dir.path(), 2, std::nullopt});
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.ran, 11);
  EXPECT_FALSE(fs::exists(sweepTaskFile(dir.path(), 2)));
  ASSERT_TRUE(fs::exists(sweepFailedFile(dir.path(), 2)));
  const SweepStatus status = sweepStatus(dir.path());
  EXPECT_EQ(status.failed, 1);
  EXPECT_EQ(status.failedTasks, std::vector<int>{2});
  ASSERT_EQ(status.failedMessages.size(), 1u);
  EXPECT_NE(status.failedMessages[0].find("smear"), std::string::npos) << status.failedMessages[0];

  text.replace(at, 14, "\"smear\": \"0.1\"");  // fixed: the next run tries it again
  writeTextFileAtomic(planFile, text);
  const SweepRunSummary again = runSweep({dir.path(), 1, std::nullopt});
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.alreadyDone, 11);
  EXPECT_FALSE(fs::exists(sweepFailedFile(dir.path(), 2)));
  EXPECT_TRUE(sweepStatus(dir.path()).allDone());
}

TEST(SweepRunner, ARangeOutsideThePlanAndAFolderWithoutOneAreRefused) {
  const test::TempDir dir("sweep-runner");
  EXPECT_THROW(runSweep({dir.path(), 1, std::nullopt}), SweepError);
  writePlan(dir.path());
  EXPECT_THROW(runSweep({dir.path(), 1, TaskRange{10, 13}}), SweepError);
  EXPECT_FALSE(TaskRange::parse("3-2"));
  EXPECT_FALSE(TaskRange::parse("0-2"));
  EXPECT_FALSE(TaskRange::parse("a"));
  EXPECT_EQ(TaskRange::parse("4")->last, 4);
  EXPECT_EQ(TaskRange::parse("2-9")->first, 2);
  EXPECT_THROW(writeSweepPlan(sweepPlanFromJson(parseJson(readTextFile(dir.path() / "plan.json")),
                                                "plan.json"),
                              dir.path(), false),
               SweepError);  // plan.json exists, no force
}

TEST(SweepRunner, APopulationsRunIsItsParticipantsRunOfTheCondition) {
  const test::TempDir dir("sweep-runner");
  const Parameters base = shortRuns();
  const SweepPlan plan =
      makeSweepPlan(base, {parseGridAxis("population=paper2017", base)}, {"C", "CF"}, 2, 4, false);
  writeSweepPlan(plan, dir.path(), false);
  EXPECT_EQ(runSweep({dir.path(), 2, std::nullopt}).ran, 4);
  // task 4: C+F, run 1 (seed 5), by the second participant drawn from paper2017 with seed 4
  const SimulatedParticipant second =
      simulatedParticipants(human::loadPopulation("paper2017"), 2, 4)[1];
  const RunResult direct = simulateParticipantRun(base, *findCondition("CF"), second, 5);
  const SweepTaskResult r = resultOf(dir.path(), 4);
  EXPECT_EQ(r.status, "complete");
  EXPECT_EQ(r.values.at("population"), "paper2017");
  EXPECT_EQ(r.maeRad, direct.metrics.mae);
  EXPECT_EQ(r.emgError, direct.metrics.emgError);
  EXPECT_EQ(r.feedbackCount, direct.metrics.feedbackCount);
  EXPECT_GT(r.feedbackCount, 0);  // a simulated trainer pressed
  // and not the first participant's run, nor the simulated condition's
  EXPECT_NE(
      r.feedbackCount,
      simulateParticipantRun(base, *findCondition("CF"),
                             simulatedParticipants(human::loadPopulation("paper2017"), 2, 4)[0], 5)
          .metrics.feedbackCount);
}

TEST(SweepRunner, AnotherNodesClaimIsHeldWhileFreshAndTakenOverWhenItLapses) {
  const test::TempDir dir("sweep-runner");
  const fs::path file = dir.path() / "000001.claim";
  std::ofstream(file) << "4242 another-node.cluster 880_3\n";
  const std::optional<ClaimOwner> fresh = readClaim(file);
  ASSERT_TRUE(fresh);
  EXPECT_EQ(fresh->host, "another-node.cluster");
  EXPECT_EQ(fresh->job, "880_3");
  EXPECT_FALSE(fresh->stale);  // its node may still be running it
  EXPECT_FALSE(TaskClaim::acquire(file).has_value());
  // not refreshed for longer than the lease: its job was killed there
  fs::last_write_time(file,
                      fs::file_time_type::clock::now() - kClaimLease - std::chrono::minutes(1));
  EXPECT_TRUE(readClaim(file)->stale);
  EXPECT_TRUE(TaskClaim::acquire(file).has_value());
}

TEST(SweepRunner, AClaimNamesItsSlurmJobAndIsRefreshedWhileHeld) {
  const test::TempDir dir("sweep-runner");
  ::setenv("SLURM_ARRAY_JOB_ID", "77", 1);
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  const std::string own = TaskClaim::ownText();
  ::unsetenv("SLURM_ARRAY_JOB_ID");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(own.substr(own.size() - 6), " 77_5\n");
  EXPECT_EQ(TaskClaim::ownText().find("77_5"), std::string::npos);

  const fs::path file = dir.path() / "000002.claim";
  const std::optional<TaskClaim> claim = TaskClaim::acquire(file);
  ASSERT_TRUE(claim);
  const auto longAgo = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(file, longAgo);
  {
    ClaimRefresher refresher(std::chrono::milliseconds(5));
    refresher.hold(*claim);
    for (int i = 0; i < 400 && fs::last_write_time(file) == longAgo; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    refresher.release(*claim);
  }
  EXPECT_GT(fs::last_write_time(file), longAgo + std::chrono::minutes(59));
}

}  // namespace
}  // namespace acrl
