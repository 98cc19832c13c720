// Schema version 2: studies, participants with counterbalanced orders and planned runs,
// resuming, withdrawal, parameter versions, and the migration from version 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QSqlDatabase>
#include <QSqlQuery>
#include <filesystem>
#include <set>

#include "core/store/run_results.h"
#include "core/store/schema.h"
#include "core/store/study_database.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "core/study/run.h"
#include "tests/store/store_test_folder.h"

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

class StudyWorkflowTest : public StoreTestFolder {
 protected:
  void SetUp() override {
    StoreTestFolder::SetUp();
    m_path = (m_dir / "study.sqlite").string();
  }

  RunInfo live() const {
    RunInfo info;
    info.softwareVersion = "test";
    info.arm = "kinematic";
    info.emgSource = "simulated";
    info.feedbackSource = "participant";
    info.stepsPlanned = 10400;
    return info;
  }

  std::string m_path;
  const std::string m_params = Parameters().toJson().dump();
};

TEST_F(StudyWorkflowTest, EnrolmentPlansTheThreeConditionsInTheRandomizersOrder) {
  StudyDatabase db(m_path);
  const std::int64_t study = db.createStudy("Pilot", 2017, m_params, "consent:default");
  ConditionRandomizer reference(2017);
  std::set<std::string> codes;
  for (int i = 0; i < 12; ++i) {
    const ParticipantRow p = db.enrolParticipant(study, "second session in the morning");
    EXPECT_EQ(p.enrolIndex, i);
    EXPECT_EQ(p.conditionOrder, reference.assign(i)) << i;  // the same sequence as the randomizer's
    EXPECT_TRUE(codes.insert(p.code).second) << "code reused: " << p.code;
  }
  const std::vector<RunRow> runs = db.runs(study);
  ASSERT_EQ(runs.size(), 36u);
  const ParticipantRow first = db.participants(study).at(0);
  for (int position = 0; position < 3; ++position) {
    const RunRow& r = runs[static_cast<std::size_t>(position)];
    EXPECT_EQ(r.status, store::RunStatus::kPlanned);
    EXPECT_EQ(r.info.orderPosition, position);
    EXPECT_EQ(r.participantCode, first.code);
    EXPECT_EQ(r.info.condition, conditionOrders()[first.conditionOrder][position]);
    EXPECT_TRUE(r.startedUtc.empty());
  }
}

TEST_F(StudyWorkflowTest, AnInterruptedParticipantResumesAtTheNextUnfinishedCondition) {
  StudyDatabase db(m_path);
  const std::int64_t study = db.createStudy("Pilot", 1, m_params, "consent:default");
  const ParticipantRow p = db.enrolParticipant(study);
  EXPECT_EQ(db.nextPosition(p.id), 0);
  const std::int64_t first = db.startParticipantRun(p.id, 0, live());
  db.finishRun(first, store::RunStatus::kComplete);
  EXPECT_EQ(db.nextPosition(p.id), 1);
  const std::int64_t second = db.startParticipantRun(p.id, 1, live());
  EXPECT_EQ(db.participant(p.id).status, "active");
  // the application dies during the second condition
  EXPECT_EQ(db.markInterruptedRuns(), 1);
  EXPECT_EQ(db.nextPosition(p.id), 1);
  const std::int64_t again = db.startParticipantRun(p.id, 1, live());
  EXPECT_NE(again, second);  // a new run; the interrupted one is kept as it was
  const auto runs = db.runs(study);
  const auto interrupted =
      std::find_if(runs.begin(), runs.end(), [&](const RunRow& r) { return r.id == second; });
  ASSERT_NE(interrupted, runs.end());
  EXPECT_EQ(interrupted->status, RunStatus::kInterrupted);
  const auto retry =
      std::find_if(runs.begin(), runs.end(), [&](const RunRow& r) { return r.id == again; });
  EXPECT_EQ(retry->info.condition, interrupted->info.condition);
  EXPECT_EQ(retry->info.seed, interrupted->info.seed);
  db.finishRun(again, store::RunStatus::kComplete);
  db.finishRun(db.startParticipantRun(p.id, 2, live()), store::RunStatus::kComplete);
  EXPECT_EQ(db.nextPosition(p.id), -1);
}

TEST_F(StudyWorkflowTest, WithdrawalRemovesEveryRowOfThatParticipantAndOnlyTheirs) {
  StudyDatabase db(m_path);
  const std::int64_t study = db.createStudy("Pilot", 3, m_params, "consent:default");
  const ParticipantRow leaving = db.enrolParticipant(study, "note");
  const ParticipantRow staying = db.enrolParticipant(study);
  StepRecord r;
  for (const ParticipantRow* p : {&leaving, &staying}) {
    const std::int64_t id = db.startParticipantRun(p->id, 0, live());
    db.append(id, {r}, {{1.0, 0.1, 0, false, 0.12}}, {{0, {}}});
    db.addCalibration(id, "{}");
    db.addNote(id, "restless");
    db.setParticipantComments(p->id, "fun");
  }
  db.withdrawParticipant(leaving.id);

  QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "raw-withdraw");
  raw.setDatabaseName(QString::fromStdString(m_path));
  ASSERT_TRUE(raw.open());
  for (const char* table : {"steps", "presses", "emg_samples", "calibrations", "run_notes"}) {
    QSqlQuery q(raw);
    ASSERT_TRUE(q.exec(QString("SELECT COUNT(*), SUM(run_id IN (SELECT id FROM runs WHERE "
                               "participant_id = %1)) FROM %2")
                           .arg(staying.id)
                           .arg(table)));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toInt(), 1) << table << ": only the staying participant's row is left";
    EXPECT_EQ(q.value(1).toInt(), 1) << table;
  }
  raw.close();
  raw = QSqlDatabase();
  QSqlDatabase::removeDatabase("raw-withdraw");

  for (const RunRow& run : db.runs(study)) EXPECT_NE(run.info.participantId, leaving.id);
  const ParticipantRow gone = db.participant(leaving.id);
  EXPECT_EQ(gone.status, "withdrawn");
  EXPECT_TRUE(gone.note.empty());
  EXPECT_TRUE(gone.comments.empty());
  EXPECT_EQ(db.participant(staying.id).comments, "fun");
  // the withdrawn participant's order goes back to the pool, their code is never reused
  const ParticipantRow next = db.enrolParticipant(study);
  ConditionRandomizer reference(3);
  std::array<std::int64_t, 6> usage{};
  ++usage[static_cast<std::size_t>(staying.conditionOrder)];
  reference.setUsage(usage);
  EXPECT_EQ(next.conditionOrder, reference.assign(2));
  EXPECT_NE(next.code, leaving.code);
}

TEST_F(StudyWorkflowTest, ParametersAreVersionedOnceTheFirstParticipantStarts) {
  StudyDatabase db(m_path);
  const std::int64_t study = db.createStudy("Pilot", 1, m_params, "consent:default");
  Parameters changed;
  changed.feedback.smear = 0.5;
  EXPECT_EQ(db.setStudyParameters(study, changed.toJson().dump()), 1);  // not locked: replaced
  const ParticipantRow p = db.enrolParticipant(study);
  db.startParticipantRun(p.id, 0, live());
  EXPECT_FALSE(db.study(study).lockedUtc.empty());
  changed.feedback.smear = 0.9;
  EXPECT_EQ(db.setStudyParameters(study, changed.toJson().dump()), 2);
  EXPECT_EQ(db.study(study).parametersVersion, 2);
  EXPECT_EQ(db.runs(study).at(0).info.parametersVersion, 1);  // the run keeps its version
}

TEST_F(StudyWorkflowTest, MigratingAVersionOneDatabaseKeepsItsData) {
  {
    // a database as version 1 of the application left it
    QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "raw-v1");
    raw.setDatabaseName(QString::fromStdString(m_path));
    ASSERT_TRUE(raw.open());
    QSqlQuery q(raw);
    for (const std::string& sql : migrations().at(0).statements)
      ASSERT_TRUE(q.exec(QString::fromStdString(sql)));
    ASSERT_TRUE(q.exec(
        "INSERT INTO runs (condition, seed, parameters, software_version, arm, emg_source, "
        "feedback_source, steps_planned, started_utc, status) VALUES ('simCF', 7, '{}', '0.1.0', "
        "'kinematic', 'simulated', 'simulated trainer', 10400, '2026-12-01T10:00:00Z', "
        "'complete')"));
    ASSERT_TRUE(
        q.exec("INSERT INTO steps (run_id, step, time_s, press_count) VALUES (1, 0, 0.0, 0), (1, "
               "1, 0.03, 1)"));
    ASSERT_TRUE(
        q.exec("INSERT INTO presses (run_id, press_time_s, value, applied_step, applied_time_s, "
               "simulated) "
               "VALUES (1, 0.03, 1.0, 1, 0.03, 1)"));
    ASSERT_TRUE(q.exec("PRAGMA user_version = 1"));
    raw.close();
  }
  QSqlDatabase::removeDatabase("raw-v1");

  StudyDatabase db(m_path);
  EXPECT_EQ(db.schemaVersion(), latestSchemaVersion());
  // the version-1 file was kept beside it, as it was
  {
    QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "raw-backup");
    raw.setDatabaseName(QString::fromStdString(m_path + ".schema1.bak"));
    ASSERT_TRUE(fs::exists(m_path + ".schema1.bak"));
    ASSERT_TRUE(raw.open());
    QSqlQuery q(raw);
    ASSERT_TRUE(q.exec("PRAGMA user_version") && q.next());
    EXPECT_EQ(q.value(0).toInt(), 1);
    ASSERT_TRUE(q.exec("SELECT COUNT(*) FROM steps") && q.next());
    EXPECT_EQ(q.value(0).toInt(), 2);
    raw.close();
  }
  QSqlDatabase::removeDatabase("raw-backup");
  const auto runs = db.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, store::RunStatus::kComplete);
  EXPECT_EQ(runs[0].info.seed, 7u);
  EXPECT_EQ(runs[0].info.kind, store::RunKind::kSession);
  EXPECT_EQ(runs[0].info.participantId, 0);
  EXPECT_EQ(runs[0].startedUtc, "2026-12-01T10:00:00Z");
  EXPECT_EQ(db.steps(1).size(), 2u);
  EXPECT_EQ(db.presses(1).size(), 1u);
  // and the migrated file takes studies
  EXPECT_GT(db.createStudy("After the upgrade", 1, m_params, "consent:default"), 0);
}

// A simulated run whose agent diverges is stored as a result, 'diverged' at that step, not as
// a complete run: alphaV = 100 makes the critic's weights overflow within the first thousand
// steps (the batch's test of the same setting), so the run stops early.
TEST_F(StudyWorkflowTest, ASimulatedRunThatDivergesIsStoredDivergedAtItsStep) {
  StudyDatabase db(m_path);
  const std::int64_t study = db.createStudy("Diverging", 3, m_params, "consent:default");
  Parameters params;
  params.steps = 1000;
  params.set("alphaV", "100");
  const RunResult result = simulateRun(params, *findCondition("simCF"), 3);
  ASSERT_TRUE(result.divergence.happened());
  const std::int64_t id = storeSimulatedRun(db, db.study(study), "simCF", 3, result, "test");
  const RunRow run = db.run(id);
  EXPECT_EQ(run.status, store::RunStatus::kDiverged);
  EXPECT_EQ(run.statusReason, result.divergence.text());
  EXPECT_EQ(run.stepsLogged, result.divergence.step + 1);  // the diverged step is the last
  const std::vector<RunNote> notes = db.notes(id);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].step, result.divergence.step);
}

}  // namespace
}  // namespace acrl::store
