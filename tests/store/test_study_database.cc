// The study database: schema and migrations, round trips, interrupted runs, bad files, and a
// writer process killed with SIGKILL mid-run.
#include "core/store/study_database.h"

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
#include "core/store/schema.h"

#include <QSqlDatabase>
#include <QSqlQuery>

extern char** environ;

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

class StudyDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() /
            ("acrl-store-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string file(const std::string& name) const { return (m_dir / name).string(); }
  fs::path m_dir;
};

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
  db.finishRun(id, "complete");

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
  EXPECT_EQ(run.status, "complete");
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
  db.finishRun(done, "aborted", "participant asked to stop");
  db.createRun(someRun());
  EXPECT_EQ(db.markInterruptedRuns(), 1);
  const auto runs = db.runs();
  EXPECT_EQ(runs[0].status, "aborted");
  EXPECT_EQ(runs[0].statusReason, "participant asked to stop");
  EXPECT_EQ(runs[1].status, "interrupted");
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
  ASSERT_TRUE(writer.finish("complete")) << writer.status().lastError;
  EXPECT_EQ(writer.status().stepsCommitted, 100);
  StudyDatabase db(path);
  const auto steps = db.steps(id);
  ASSERT_EQ(steps.size(), 100u);
  for (int t = 0; t < 100; ++t) EXPECT_EQ(steps[t].step, t);
  EXPECT_EQ(db.presses(id).size(), 1u);
  EXPECT_EQ(db.emg(id).size(), 2u);
  EXPECT_EQ(db.runs().at(0).status, "complete");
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
  EXPECT_EQ(db.runs().at(0).status, "interrupted");
  const auto steps = db.steps(runId);
  for (std::size_t t = 0; t < steps.size(); ++t)
    ASSERT_EQ(steps[t].step, static_cast<std::int64_t>(t));
  // steps were taken every 30 ms; those older than one second before the kill are committed
  const double committedS = static_cast<double>(steps.size()) * 0.030;
  EXPECT_GE(committedS, killedAfterS - 1.0)
      << steps.size() << " steps after " << killedAfterS << " s";
}

}  // namespace
}  // namespace acrl::store
