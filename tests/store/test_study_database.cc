// The study database: schema and migrations, round trips, interrupted runs, bad files, and a
// writer process killed with SIGKILL mid-run.
#include "core/store/study_database.h"
#include "tests/store/store_test_folder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/session/session_log.h"
#include "core/store/database_writer.h"
#include "core/store/run_results.h"
#include "core/store/schema.h"
#include "core/study/parameters.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

extern char** environ;

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

class StudyDatabaseTest : public StoreTestFolder {};

RunInfo someRun() {
  RunInfo info;
  info.condition = "CF";
  info.seed = 42;
  info.parametersJson = "{\"steps\": 10400}";
  info.softwareVersion = "0.1.0";
  info.arm = "kinematic";
  info.emgSource = "myo";
  info.feedbackSource = "participant";
  info.deviceFirmware = "1.5.1970";
  info.deviceBatteryPercent = 87;
  info.stepsPlanned = 10400;
  return info;
}

StepRecord recordAt(std::int64_t t) {
  StepRecord r;
  r.step = t;
  r.timeS = t * 0.03;
  r.targetRad = 0.35 + t * 1e-3;
  r.learnerRad = -0.125;
  r.errorRad = 1.0 / 3.0;
  r.emg = 0.5;
  r.pressCount = static_cast<int>(t % 3);
  r.presses = 1.5;
  r.delta = -2e-17;
  return r;
}

TEST_F(StudyDatabaseTest, ANewFileHasTheLatestSchemaInWalMode) {
  StudyDatabase db(file("study.sqlite"));
  EXPECT_EQ(db.schemaVersion(), latestSchemaVersion());
  EXPECT_TRUE(db.runs().empty());
  db.createRun(someRun());
  // WAL mode leaves its -wal file beside the database while a connection is open
  EXPECT_TRUE(fs::exists(file("study.sqlite-wal")));
}

TEST_F(StudyDatabaseTest, ReopeningKeepsDataAndDoesNotMigrateAgain) {
  {
    StudyDatabase db(file("study.sqlite"));
    db.createRun(someRun());
  }
  StudyDatabase db(file("study.sqlite"));
  EXPECT_EQ(db.runs().size(), 1u);
}

TEST_F(StudyDatabaseTest, RunStepsPressesAndEmgRoundTrip) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t id = db.createRun(someRun());
  std::vector<StepRecord> steps;
  for (int t = 0; t < 50; ++t) steps.push_back(recordAt(t));
  const std::vector<PressEvent> presses = {{1.0, 0.031, 1, false}, {-0.5, 0.2, 7, true}};
  std::vector<EmgRow> emg(3);
  emg[0] = {0, {1, -2, 3, -4, 5, -6, 127, -128}};
  emg[1] = {1, {0, 0, 0, 0, 0, 0, 0, 1}};
  emg[2] = {5, {9, 9, 9, 9, 9, 9, 9, 9}};  // a gap at 2..4
  db.append(id, steps, presses, emg);
  db.addCalibration(id, "{\"rest\": 0.1}");
  db.finishRun(id, store::RunStatus::kComplete);

  const std::vector<StepRecord> back = db.steps(id);
  ASSERT_EQ(back.size(), 50u);
  for (int t = 0; t < 50; ++t)
    EXPECT_EQ(stepRecordValues(back[t]), stepRecordValues(steps[t])) << t;
  const auto pressesBack = db.presses(id);
  ASSERT_EQ(pressesBack.size(), 2u);
  EXPECT_EQ(pressesBack[1].value, -0.5);
  EXPECT_EQ(pressesBack[1].appliedStep, 7);
  EXPECT_TRUE(pressesBack[1].simulated);
  EXPECT_DOUBLE_EQ(pressesBack[0].pressTimeS, 0.031);
  const auto emgBack = db.emg(id);
  ASSERT_EQ(emgBack.size(), 3u);
  EXPECT_EQ(emgBack[0].channels, emg[0].channels);
  EXPECT_EQ(emgBack[2].sampleIndex, 5);
  EXPECT_EQ(db.calibrations(id), std::vector<std::string>{"{\"rest\": 0.1}"});

  const RunRow run = db.runs().at(0);
  EXPECT_EQ(run.status, store::RunStatus::kComplete);
  EXPECT_EQ(run.stepsLogged, 50);
  EXPECT_EQ(run.info.deviceBatteryPercent, 87);
  EXPECT_EQ(run.info.deviceFirmware, "1.5.1970");
  EXPECT_EQ(run.info.seed, 42u);
  EXPECT_FALSE(run.endedUtc.empty());
}

TEST_F(StudyDatabaseTest, ADuplicateStepRollsBackTheWholeBatch) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t id = db.createRun(someRun());
  db.append(id, {recordAt(0)}, {}, {});
  EXPECT_THROW(db.append(id, {recordAt(1), recordAt(0)}, {{1.0, 0.0, 1, false}}, {}), StoreError);
  EXPECT_EQ(db.steps(id).size(), 1u);
  EXPECT_TRUE(db.presses(id).empty());
}

TEST_F(StudyDatabaseTest, RunsLeftRunningAreMarkedInterrupted) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t done = db.createRun(someRun());
  db.finishRun(done, store::RunStatus::kAborted, "participant asked to stop");
  db.createRun(someRun());
  EXPECT_EQ(db.markInterruptedRuns(), 1);
  const auto runs = db.runs();
  EXPECT_EQ(runs[0].status, store::RunStatus::kAborted);
  EXPECT_EQ(runs[0].statusReason, "participant asked to stop");
  EXPECT_EQ(runs[1].status, store::RunStatus::kInterrupted);
  EXPECT_EQ(db.markInterruptedRuns(), 0);
}

TEST_F(StudyDatabaseTest, AFileThatIsNotADatabaseIsRefusedAndLeftAlone) {
  const std::string path = file("notes.sqlite");
  std::ofstream(path) << "these are my notes, not a database\n";
  try {
    StudyDatabase db(path);
    FAIL() << "opened a text file as a database";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "these are my notes, not a database");
}

TEST_F(StudyDatabaseTest, ANewerSchemaIsRefused) {
  { StudyDatabase db(file("study.sqlite")); }
  {
    // as if a later version of the application had written the file
    QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "raw");
    raw.setDatabaseName(QString::fromStdString(file("study.sqlite")));
    ASSERT_TRUE(raw.open());
    QSqlQuery(raw).exec("PRAGMA user_version = 99");
    raw.close();
  }
  QSqlDatabase::removeDatabase("raw");
  try {
    StudyDatabase db(file("study.sqlite"));
    FAIL() << "opened a database from a newer version";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer version"), std::string::npos) << e.what();
  }
}

TEST_F(StudyDatabaseTest, TheWriterCommitsWhatTheSessionLogs) {
  const std::string path = file("study.sqlite");
  std::int64_t id = 0;
  {
    StudyDatabase db(path);
    id = db.createRun(someRun());
  }
  SessionLog log(100);
  DatabaseWriter writer(path, id, log, std::chrono::milliseconds(20));
  for (int t = 0; t < 100; ++t) {
    log.append(recordAt(t), t == 10 ? std::vector<PressEvent>{{1.0, 0.3, 10, false}}
                                    : std::vector<PressEvent>{});
    if (t % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  writer.pushEmg({{0, {}}, {1, {}}});
  ASSERT_TRUE(writer.finish(store::RunStatus::kComplete)) << writer.status().lastError;
  EXPECT_EQ(writer.status().stepsCommitted, 100);
  StudyDatabase db(path);
  const auto steps = db.steps(id);
  ASSERT_EQ(steps.size(), 100u);
  for (int t = 0; t < 100; ++t) EXPECT_EQ(steps[t].step, t);
  EXPECT_EQ(db.presses(id).size(), 1u);
  EXPECT_EQ(db.emg(id).size(), 2u);
  EXPECT_EQ(db.runs().at(0).status, store::RunStatus::kComplete);
}

TEST_F(StudyDatabaseTest, AKilledRunLosesAtMostTheLastSecondAndReadsInterrupted) {
  const std::string path = file("study.sqlite");
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  const std::string helper = ACRL_CRASH_WRITER;
  char* argv[] = {const_cast<char*>(helper.c_str()), const_cast<char*>(path.c_str()), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  FILE* from = ::fdopen(out[0], "r");
  long long runId = 0;
  ASSERT_EQ(std::fscanf(from, "started %lld", &runId), 1);
  const auto started = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  ::kill(pid, SIGKILL);
  const double killedAfterS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::fclose(from);
  ASSERT_TRUE(WIFSIGNALED(status));

  StudyDatabase db(path);
  EXPECT_EQ(db.markInterruptedRuns(), 1);
  EXPECT_EQ(db.runs().at(0).status, store::RunStatus::kInterrupted);
  const auto steps = db.steps(runId);
  for (std::size_t t = 0; t < steps.size(); ++t)
    ASSERT_EQ(steps[t].step, static_cast<std::int64_t>(t));
  // steps were taken every 30 ms; those older than one second before the kill are committed
  const double committedS = static_cast<double>(steps.size()) * 0.030;
  EXPECT_GE(committedS, killedAfterS - 1.0)
      << steps.size() << " steps after " << killedAfterS << " s";
}

// ---- the run list's metrics, stored when a run ends (schema 4) ----

// 300 steps whose |error| is 1 for the first 200 and 1/4 after (the sign alternating), whose
// |EMG - ideal| is 1/8, and with a press every 50 steps: 6 presses.
std::vector<StepRecord> knownSteps() {
  std::vector<StepRecord> steps;
  for (int t = 0; t < 300; ++t) {
    StepRecord r = recordAt(t);
    r.errorRad = (t < 200 ? 1.0 : 0.25) * (t % 2 ? -1.0 : 1.0);
    r.emg = 0.5;
    r.idealEmg = 0.375;
    r.pressCount = t % 50 == 0 ? 1 : 0;
    steps.push_back(r);
  }
  return steps;
}

Parameters tail100() {
  Parameters p;
  p.maeTailSteps = 100;
  return p;
}

TEST_F(StudyDatabaseTest, AnEndedRunStoresTheMetricsOfItsSteps) {
  StudyDatabase db(file("study.sqlite"));
  RunInfo info = someRun();
  info.parametersJson = tail100().toJson().dump();
  const std::int64_t id = db.createRun(info);
  db.append(id, knownSteps(), {}, {});
  EXPECT_FALSE(db.run(id).metrics);  // still running
  db.finishRun(id, RunStatus::kComplete);
  const std::optional<StoredMetrics> stored = db.run(id).metrics;
  ASSERT_TRUE(stored);
  // by hand: the last 100 steps' |error| is 1/4, every step's |EMG - ideal| 1/8, 6 presses
  EXPECT_DOUBLE_EQ(stored->mae, 0.25);
  EXPECT_DOUBLE_EQ(stored->emgError, 0.125);
  EXPECT_EQ(stored->feedbackCount, 6);
  // and all of them as core/study/metrics computes them from the steps
  EXPECT_EQ(*stored, StoredMetrics::of(computeMetrics(knownSteps(), tail100())));
  EXPECT_EQ(db.computeRunMetrics(id), stored);
  EXPECT_EQ(db.run(id).stepsLogged, 300);
}

TEST_F(StudyDatabaseTest, ASimulatedRunStoresTheMetricsOfItsRecords) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t study = db.createStudy("s", 1, tail100().toJson().dump(), "builtin");
  RunResult result;
  result.records = knownSteps();
  const std::int64_t id = storeSimulatedRun(db, db.study(study), "simCF", 3, result, "test");
  ASSERT_TRUE(db.run(id).metrics);
  EXPECT_EQ(*db.run(id).metrics, StoredMetrics::of(computeMetrics(knownSteps(), tail100())));
  EXPECT_EQ(db.run(id).info.kind, RunKind::kSimulated);
}

TEST_F(StudyDatabaseTest, ARunWithoutStepsOrLeftRunningHasNoMetrics) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t empty = db.createRun(someRun());
  db.finishRun(empty, RunStatus::kAborted, "no steps");
  const std::int64_t left = db.createRun(someRun());
  db.append(left, knownSteps(), {}, {});
  db.markInterruptedRuns();
  EXPECT_FALSE(db.run(empty).metrics);
  EXPECT_EQ(db.run(empty).stepsLogged, 0);
  EXPECT_FALSE(db.run(left).metrics);
  EXPECT_EQ(db.run(left).stepsLogged, 300);  // counted: it never ended
  ASSERT_TRUE(db.computeRunMetrics(left));
  db.setRunMetrics(left, *db.computeRunMetrics(left));
  EXPECT_EQ(db.run(left).metrics, db.computeRunMetrics(left));
}

// The review's run list reads only what was stored: a run that never ended has no stored count
// (-1) until the background counts it (stepCount), an ended one has its own.
TEST_F(StudyDatabaseTest, StoredStepCountsAreReadWithoutCountingTheOthers) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t ended = db.createRun(someRun());
  db.append(ended, knownSteps(), {}, {});
  db.finishRun(ended, RunStatus::kComplete, "");
  const std::int64_t left = db.createRun(someRun());
  db.append(left, knownSteps(), {}, {});
  db.markInterruptedRuns();
  const std::vector<RunRow> stored = db.runs(0, StudyDatabase::StepCounts::kStored);
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].stepsLogged, 300);
  EXPECT_EQ(stored[1].stepsLogged, -1);
  EXPECT_EQ(db.stepCount(left), 300);
  EXPECT_EQ(db.runs()[1].stepsLogged, 300);  // the default counts
}

// The REWARD presses among a known step's presses in the schema-3 file: all of them on even
// steps, none on odd ones (whose presses are all PUNISH).
int schema3Rewards(const StepRecord& r) { return r.step % 2 == 0 ? r.pressCount : 0; }

// A file of schema 3 (as version 3 of the application wrote it): one complete run of
// knownSteps(), with the parameters tail100(); each step's summed press values are those of
// schema3Rewards() REWARD presses (+1) and the rest PUNISH (-0.5).
void makeSchema3File(const std::string& path) {
  std::vector<std::string> sql;
  for (const Migration& m : migrations())
    if (m.version <= 3) sql.insert(sql.end(), m.statements.begin(), m.statements.end());
  sql.push_back("PRAGMA user_version = 3");
  sql.push_back("PRAGMA application_id = " + std::to_string(kStudyApplicationId));
  sql.push_back(
      "INSERT INTO runs (id, kind, condition, seed, parameters, software_version, arm, "
      "emg_source, feedback_source, steps_planned, started_utc, ended_utc, status) VALUES (1, "
      "'session', 'CF', 1, '" +
      tail100().toJson().dump(0) +
      "', 'old', 'kinematic', 'simulated', 'none', 300, '2026-01-01T00:00:00Z', "
      "'2026-01-01T00:05:00Z', 'complete')");
  for (const StepRecord& r : knownSteps())
    sql.push_back(
        "INSERT INTO steps (run_id, step, press_count, presses, error_rad, emg, ideal_emg) "
        "VALUES (1, " +
        std::to_string(r.step) + ", " + std::to_string(r.pressCount) + ", " +
        std::to_string(schema3Rewards(r) * 1.0 + (r.pressCount - schema3Rewards(r)) * -0.5) + ", " +
        std::to_string(r.errorRad) + ", 0.5, 0.375)");
  {
    QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "schema3");
    raw.setDatabaseName(QString::fromStdString(path));
    ASSERT_TRUE(raw.open());
    ASSERT_TRUE(raw.transaction());  // one commit, not one per row
    {
      QSqlQuery query(raw);
      for (const std::string& statement : sql)
        ASSERT_TRUE(query.exec(QString::fromStdString(statement))) << statement;
    }
    ASSERT_TRUE(raw.commit()) << raw.lastError().text().toStdString();
    raw.close();
  }
  QSqlDatabase::removeDatabase("schema3");
}

TEST_F(StudyDatabaseTest, Schema3MigratesKeepingItsRunsAndLeavesTheirMetricsToCompute) {
  const std::string path = file("v3.sqlite");
  makeSchema3File(path);
  const auto bytes = [&path] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes();
  {
    // read in place (it only lacks schema 4's columns), and left as it was
    const StudyDatabase reading(path, StudyDatabase::OpenFor::kReading);
    EXPECT_EQ(reading.schemaVersion(), 3);
    EXPECT_EQ(reading.sqliteFile(), path);
    EXPECT_EQ(reading.run(1).stepsLogged, 300);
    EXPECT_FALSE(reading.run(1).metrics);
    ASSERT_TRUE(reading.computeRunMetrics(1));
    EXPECT_DOUBLE_EQ(reading.computeRunMetrics(1)->mae, 0.25);
    // schema 5's counts apart, from the summed press values
    const std::vector<StepRecord> steps = reading.steps(1);
    ASSERT_EQ(steps.size(), knownSteps().size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      EXPECT_EQ(steps[i].rewardCount, schema3Rewards(knownSteps()[i])) << i;
      EXPECT_EQ(steps[i].punishCount, knownSteps()[i].pressCount - steps[i].rewardCount) << i;
      EXPECT_EQ(steps[i].refusedCount, 0);
    }
  }
  EXPECT_EQ(bytes(), before);
  StudyDatabase db(path);
  EXPECT_EQ(db.schemaVersion(), 5);
  {
    const std::vector<StepRecord> steps = db.steps(1);
    ASSERT_EQ(steps.size(), knownSteps().size());
    int pressesSeen = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      EXPECT_EQ(steps[i].rewardCount, schema3Rewards(knownSteps()[i])) << i;
      EXPECT_EQ(steps[i].punishCount, knownSteps()[i].pressCount - steps[i].rewardCount) << i;
      pressesSeen += steps[i].pressCount;
    }
    EXPECT_GT(pressesSeen, 0);  // the check above had presses to split
  }
  EXPECT_TRUE(fs::exists(path + ".schema3.bak"));
  const RunRow run = db.run(1);
  EXPECT_EQ(run.status, RunStatus::kComplete);
  EXPECT_EQ(run.info.condition, "CF");
  EXPECT_EQ(run.stepsLogged, 300);
  EXPECT_EQ(db.steps(1).size(), 300u);
  EXPECT_FALSE(run.metrics);  // NULL: the review computes them
  const std::optional<StoredMetrics> computed = db.computeRunMetrics(1);
  ASSERT_TRUE(computed);
  EXPECT_DOUBLE_EQ(computed->mae, 0.25);
  EXPECT_EQ(computed->feedbackCount, 6);
}

TEST(RunStatusTest, EveryStatusAndKindRoundTripsThroughItsName) {
  for (RunStatus s : {RunStatus::kPlanned, RunStatus::kRunning, RunStatus::kComplete,
                      RunStatus::kAborted, RunStatus::kInterrupted, RunStatus::kDiverged})
    EXPECT_EQ(runStatusFromName(runStatusName(s)), s);
  for (RunKind k : {RunKind::kSession, RunKind::kPractice, RunKind::kSimulated})
    EXPECT_EQ(runKindFromName(runKindName(k)), k);
  EXPECT_EQ(runStatusName(RunStatus::kComplete), std::string("complete"));
  EXPECT_FALSE(runStatusFromName("completed"));
}

}  // namespace
}  // namespace acrl::store
