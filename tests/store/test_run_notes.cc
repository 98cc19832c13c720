// Run notes and calibrations: a note written with its step and time reads back as written, the
// live writer stores pushed notes with the time they were made, and the export's notes.csv and
// calibrations.csv hold what a hand-built database holds, participants by their code only.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/session/session_log.h"
#include "core/store/consent_store.h"
#include "core/store/database_writer.h"
#include "core/store/study_database.h"
#include "core/store/study_export.h"
#include "core/study/parameters.h"
#include "tests/store/store_test_folder.h"

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

class RunNotesTest : public StoreTestFolder {};

RunInfo liveRun(const Parameters& params) {
  RunInfo info;
  info.condition = "CF";
  info.seed = 3;
  info.parametersJson = params.toJson().dump();
  info.softwareVersion = "test";
  info.arm = "kinematic";
  info.emgSource = "myo";
  info.feedbackSource = "participant";
  info.stepsPlanned = 100;
  return info;
}

std::vector<StepRecord> stepsUpTo(int n) {
  std::vector<StepRecord> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)].step = i;
  return out;
}

// ISO 8601 UTC with milliseconds, as utcNow() writes it: "2026-12-12T22:47:04.123Z"
bool isUtcStamp(const std::string& t) {
  return t.size() == 24 && t[4] == '-' && t[10] == 'T' && t[13] == ':' && t[19] == '.' &&
         t.back() == 'Z';
}

TEST_F(RunNotesTest, ANoteReadsBackWithItsStepAndTime) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t run = db.createRun(liveRun(Parameters{}));
  const std::string before = utcNow();
  db.addNote(run, "participant sneezed", 4200);
  const std::string after = utcNow();
  // and one made earlier, written later (the writer's tick): its own time is kept
  db.append(run, {}, {}, {}, {{"2026-12-12T22:47:04.123Z", 17, "loose electrode, \"ch3\""}});

  const std::vector<RunNote> notes = db.notes(run);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0].note, "participant sneezed");
  EXPECT_EQ(notes[0].step, 4200);
  EXPECT_TRUE(isUtcStamp(notes[0].createdUtc)) << notes[0].createdUtc;
  // ISO 8601 of one length orders as text does
  EXPECT_LE(before, notes[0].createdUtc);
  EXPECT_LE(notes[0].createdUtc, after);
  EXPECT_EQ(notes[1].note, "loose electrode, \"ch3\"");
  EXPECT_EQ(notes[1].step, 17);
  EXPECT_EQ(notes[1].createdUtc, "2026-12-12T22:47:04.123Z");
}

TEST_F(RunNotesTest, ANoteWithoutATimeIsStampedWhenWritten) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t run = db.createRun(liveRun(Parameters{}));
  const std::string before = utcNow();
  db.append(run, {}, {}, {}, {{"", -1, "on the whole run"}});
  const std::vector<RunNote> notes = db.notes(run);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].step, -1);
  EXPECT_TRUE(isUtcStamp(notes[0].createdUtc)) << notes[0].createdUtc;
  EXPECT_LE(before, notes[0].createdUtc);
}

TEST_F(RunNotesTest, TheWriterStoresAPushedNoteWithTheTimeItWasMade) {
  const std::string path = file("study.sqlite");
  std::int64_t run = 0;
  {
    StudyDatabase db(path);
    run = db.createRun(liveRun(Parameters{}));
  }
  SessionLog log(100);
  // a long interval: the note waits for a tick, and its time is when it was pushed
  DatabaseWriter writer(path, run, log, std::chrono::milliseconds(400));
  for (int t = 0; t < 30; ++t) log.append(stepsUpTo(30)[static_cast<std::size_t>(t)], {});
  const std::string before = utcNow();
  writer.pushNote({"", 30, "participant sneezed"});
  const std::string after = utcNow();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(writer.status().notesCommitted, 0);  // not before the tick
  ASSERT_TRUE(writer.finish(RunStatus::kComplete)) << writer.status().lastError;
  EXPECT_EQ(writer.status().notesCommitted, 1);
  EXPECT_EQ(writer.status().notesUnsaved, 0);

  StudyDatabase db(path);
  const std::vector<RunNote> notes = db.notes(run);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].note, "participant sneezed");
  EXPECT_EQ(notes[0].step, 30);
  EXPECT_LE(before, notes[0].createdUtc);
  EXPECT_LE(notes[0].createdUtc, after);
  EXPECT_EQ(db.steps(run).size(), 30u);
}

TEST_F(RunNotesTest, ACalibrationReadsBackWithItsTime) {
  StudyDatabase db(file("study.sqlite"));
  const std::int64_t run = db.createRun(liveRun(Parameters{}));
  const std::string before = utcNow();
  db.addCalibration(run, "{\"rest\": 0.1}");
  const std::vector<RunCalibration> rows = db.calibrationRows(run);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].calibrationJson, "{\"rest\": 0.1}");
  EXPECT_TRUE(isUtcStamp(rows[0].createdUtc)) << rows[0].createdUtc;
  EXPECT_LE(before, rows[0].createdUtc);
}

// ---- the export ----

// A parsed export file, its rows addressable by column name.
struct Table {
  CsvTable csv;
  const std::string& at(std::size_t row, const std::string& column) const {
    return csv.rows.at(row).at(csv.column(column, "test"));
  }
};

const char* const kName = "Philippa Quillsworth";
const char* const kCalibration =
    "{\n  \"method\": \"contrast\",\n  \"weights\": [0.5, 0.25, 0, 0, 0, 0, 0, 0.25],\n"
    "  \"rest\": 0.125,\n  \"flex\": 0.75\n}";

class NotesExportTest : public StoreTestFolder {
 protected:
  void SetUp() override {
    StoreTestFolder::SetUp();
    m_db = std::make_unique<StudyDatabase>(file("study.sqlite"));
    Parameters study;
    study.stepMs = 25.0;  // a note at step 4200 is 105 s into the run
    m_study = m_db->createStudy("Notes study", 11, study.toJson().dump(), "consent:default");
    m_participant = m_db->enrolParticipant(m_study);
    {
      ConsentStore consent(file("consent.sqlite"));
      ConsentRecord record;
      record.participantCode = m_participant.code;
      record.fullName = kName;
      record.formVersion = "1.0";
      record.itemsAgreed = {"I agree."};
      record.experimenterConfirmed = true;
      consent.record(record);
    }
    m_run = m_db->startParticipantRun(m_participant.id, 0, liveRun(study));
    m_condition = m_db->run(m_run).info.condition;
    m_db->addCalibration(m_run, kCalibration);
    m_db->append(m_run, stepsUpTo(10), {}, {},
                 {{"2026-12-12T10:00:00.000Z", 4200, "participant sneezed"},
                  {"2026-12-12T10:00:01.500Z", -1, "a note on the whole run"}});
    m_db->finishRun(m_run, RunStatus::kAborted, "stopped");

    Parameters outside;
    outside.stepMs = 40.0;
    RunInfo demo = liveRun(outside);
    demo.condition = "simCF";
    m_outside = m_db->createRun(demo);  // no study, no participant
    m_db->addNote(m_outside, "demo: resumed", 50);
    m_db->finishRun(m_outside, RunStatus::kAborted, "stopped");

    RunInfo damaged = demo;
    damaged.parametersJson = "{not json";
    m_damaged = m_db->createRun(damaged);
    m_db->addNote(m_damaged, "kept all the same", 7);
  }

  fs::path out() const { return m_dir / "export"; }
  Table read(const std::string& name) const { return Table{readCsvFile(out() / name)}; }

  std::unique_ptr<StudyDatabase> m_db;
  std::int64_t m_study = 0, m_run = 0, m_outside = 0, m_damaged = 0;
  ParticipantRow m_participant;
  std::string m_condition;
};

TEST_F(NotesExportTest, NotesCsvHoldsEachNoteWithItsStepAndTimeInTheRun) {
  const ExportSummary summary = exportStudy(*m_db, 0, out(), false);
  EXPECT_EQ(summary.notes, 4);
  const Table notes = read("notes.csv");
  EXPECT_EQ(notes.csv.header,
            (std::vector<std::string>{"run_id", "participant", "condition", "step", "elapsed_s",
                                      "created_utc", "note"}));
  ASSERT_EQ(notes.csv.rows.size(), 4u);
  EXPECT_EQ(notes.at(0, "run_id"), std::to_string(m_run));
  EXPECT_EQ(notes.at(0, "participant"), m_participant.code);
  EXPECT_EQ(notes.at(0, "condition"), m_condition);
  EXPECT_EQ(notes.at(0, "step"), "4200");
  EXPECT_EQ(parseDouble(notes.at(0, "elapsed_s")).value_or(-1.0), 105.0);  // 4200 steps of 25 ms
  EXPECT_EQ(notes.at(0, "created_utc"), "2026-12-12T10:00:00.000Z");
  EXPECT_EQ(notes.at(0, "note"), "participant sneezed");
  // a note on the whole run has no step and no time in the run: empty fields
  EXPECT_EQ(notes.at(1, "step"), "");
  EXPECT_EQ(notes.at(1, "elapsed_s"), "");
  EXPECT_EQ(notes.at(1, "created_utc"), "2026-12-12T10:00:01.500Z");
  // a run outside any study: no participant; its own step length, 50 steps of 40 ms
  EXPECT_EQ(notes.at(2, "run_id"), std::to_string(m_outside));
  EXPECT_EQ(notes.at(2, "participant"), "");
  EXPECT_EQ(notes.at(2, "condition"), "simCF");
  EXPECT_EQ(parseDouble(notes.at(2, "elapsed_s")).value_or(-1.0), 2.0);
  EXPECT_EQ(notes.at(2, "note"), "demo: resumed");
  // a run whose parameters cannot be read: the note is there, its time in the run unknown
  EXPECT_EQ(notes.at(3, "run_id"), std::to_string(m_damaged));
  EXPECT_EQ(notes.at(3, "step"), "7");
  EXPECT_EQ(notes.at(3, "elapsed_s"), "");
  EXPECT_EQ(notes.at(3, "note"), "kept all the same");
}

TEST_F(NotesExportTest, CalibrationsCsvHoldsEachCalibrationOnOneLine) {
  const ExportSummary summary = exportStudy(*m_db, m_study, out(), false);
  EXPECT_EQ(summary.calibrations, 1);
  EXPECT_NE(std::find(summary.files.begin(), summary.files.end(), "calibrations.csv"),
            summary.files.end());
  const Table calibrations = read("calibrations.csv");
  EXPECT_EQ(calibrations.csv.header, (std::vector<std::string>{"run_id", "participant", "condition",
                                                               "created_utc", "calibration"}));
  ASSERT_EQ(calibrations.csv.rows.size(), 1u);
  EXPECT_EQ(calibrations.at(0, "run_id"), std::to_string(m_run));
  EXPECT_EQ(calibrations.at(0, "participant"), m_participant.code);
  EXPECT_EQ(calibrations.at(0, "condition"), m_condition);
  EXPECT_EQ(calibrations.at(0, "created_utc"), m_db->calibrationRows(m_run).at(0).createdUtc);
  const std::string json = calibrations.at(0, "calibration");
  EXPECT_EQ(json.find('\n'), std::string::npos) << json;  // one line, as a row
  EXPECT_EQ(parseJson(json).dump(), parseJson(kCalibration).dump());
  // the study's export leaves the run outside it out
  EXPECT_EQ(read("notes.csv").csv.rows.size(), 2u);
}

TEST_F(NotesExportTest, NeitherFileHoldsTheParticipantsName) {
  exportStudy(*m_db, 0, out(), false);
  std::string consent = readTextFile(file("consent.sqlite"));
  if (fs::exists(file("consent.sqlite-wal"))) consent += readTextFile(file("consent.sqlite-wal"));
  ASSERT_NE(consent.find("Quillsworth"), std::string::npos);  // the search finds it where it is
  for (const char* name : {"notes.csv", "calibrations.csv"}) {
    const std::string text = readTextFile(out() / name);
    EXPECT_NE(text.find(m_participant.code), std::string::npos) << name;
    for (const char* part : {"Philippa", "Quillsworth"})
      EXPECT_EQ(text.find(part), std::string::npos) << part << " in " << name;
  }
}

}  // namespace
}  // namespace acrl::store
