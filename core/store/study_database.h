#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/session/press_queue.h"
#include "core/store/run_status.h"
#include "core/store/store_error.h"
#include "core/study/metrics.h"
#include "core/study/step_record.h"

namespace acrl::store {

class DatabaseLock;

/// What is known of a run when it starts.
struct RunInfo {
  std::string condition;  ///< condition code: C, CF, F, simCF, simC
  std::uint64_t seed = 0;
  std::string parametersJson;  ///< the Parameters, as JSON
  std::string softwareVersion;
  std::string arm;        ///< "kinematic" or "simbody"
  std::string emgSource;  ///< "simulated", "myo", "file:NAME", ...
  std::string feedbackSource;
  std::string deviceFirmware;  ///< empty without a Myo
  int deviceBatteryPercent = -1;
  std::int64_t stepsPlanned = 0;
  std::int64_t studyId = 0;        ///< 0: outside any study (a demo or pilot session)
  std::int64_t participantId = 0;  ///< 0: no participant (simulated runs, demos)
  int orderPosition = -1;          ///< 0..2 in the participant's order; -1 outside it
  int parametersVersion = 0;       ///< the study's parameters version; 0 outside a study
  RunKind kind = RunKind::kSession;
};

/// A study as stored.
struct StudyRow {
  std::int64_t id = 0;
  std::string name;
  std::uint64_t seed = 0;
  std::string consentForm;  ///< the consent form's resource name or file path
  std::string createdUtc;
  std::string lockedUtc;       ///< empty until the first participant starts
  int parametersVersion = 1;   ///< the current (latest) version
  std::string parametersJson;  ///< the current version's parameters
};

/// A participant as stored: a pseudonymous code, never a name.
struct ParticipantRow {
  std::int64_t id = 0;
  std::int64_t studyId = 0;
  std::string code;             ///< e.g. "P-7KXR"
  std::int64_t enrolIndex = 0;  ///< 0, 1, ... in the order of enrolment
  int conditionOrder = 0;       ///< index into conditionOrders()
  std::string note;             ///< free text without identity
  std::string comments;         ///< the participant's closing comments
  std::string status;           ///< enrolled, active, complete, aborted, withdrawn
  std::string enrolledUtc;
};

/// The measures of a run that the review's run list shows (core/study/metrics.h), stored with
/// the run when it ends (schema version 4), so that opening a study reads no steps for them.
struct StoredMetrics {
  double mae = 0.0;       ///< over the last maeTailSteps steps, rad
  double emgError = 0.0;  ///< mean |EMG - ideal EMG|
  int feedbackCount = 0;
  std::int64_t convergenceStep = -1;  ///< -1: never settled

  static StoredMetrics of(const RunMetrics& m) {
    return {m.mae, m.emgError, m.feedbackCount, m.convergenceStep};
  }
  bool operator==(const StoredMetrics& o) const {
    return mae == o.mae && emgError == o.emgError && feedbackCount == o.feedbackCount &&
           convergenceStep == o.convergenceStep;
  }
};

/// A run as stored.
struct RunRow {
  std::int64_t id = 0;
  RunInfo info;
  std::string startedUtc, endedUtc;
  RunStatus status = RunStatus::kPlanned;
  std::string statusReason;
  std::int64_t stepsLogged = 0;  ///< -1: not counted (runs(studyId, StepCounts::kStored))
  std::string participantCode;   ///< empty outside a study
  /// Stored when the run ended; none for a run still running, interrupted, ended by an older
  /// version of the application, or without steps: computeRunMetrics() gives them.
  std::optional<StoredMetrics> metrics;
};

/// The parameters a run ran with (RunInfo::parametersJson); the defaults for a run outside a
/// study whose record cannot be read.
Parameters runParameters(const RunInfo& info);

/// One raw 200 Hz Myo sample.
struct EmgRow {
  std::int64_t sampleIndex = 0;
  std::array<std::int8_t, 8> channels{};
};

/// A note on a run: a pause, a resume, a refused press, an experimenter's remark.
struct RunNote {
  std::string createdUtc;  ///< when it was made; empty: stamped when it is written
  std::int64_t step = -1;  ///< the step it refers to; -1 for none
  std::string note;
};

/// An EMG calibration stored with a run (EmgCalibration::toJson, core/emg).
struct RunCalibration {
  std::string createdUtc;
  std::string calibrationJson;
};

/// The study database: one SQLite file, through QtSql, in WAL mode so that a reader (the
/// review window) never blocks the writer and a killed process loses only what it had not
/// committed. Holds no participant identity: consent records live in their own file.
///
/// Thread contract: each instance owns one connection and must be used only on the thread
/// that created it. Open one instance per thread on the same file.
class StudyDatabase {
 public:
  /// Writing holds the database for this process (DatabaseLock); reading never writes to it.
  enum class OpenFor { kWriting, kReading };

  /// Opens `path` for writing: creates it (and its folder) if it is missing or empty, readable
  /// by its owner only, takes the one-writer lock, and brings the schema up to date; before
  /// upgrading a file of an older schema N it keeps a copy, `path.schemaN.bak`.
  ///
  /// Opened for reading (review, report, export), the file must exist; it is opened
  /// read-only (a read-only file, folder or medium will do), never locked and never migrated:
  /// an older schema is read from a migrated copy in the temporary folder, removed on close, or
  /// in place where it only lacks columns added since (readInPlaceAsLatest()).
  ///
  /// Either way, a file that is SQLite but not a study database (another application's, the
  /// consent store) or was written by a newer version of the application is refused before
  /// anything is written to it. Throws StoreError for those and for a file that is not SQLite
  /// or cannot be written; DatabaseInUseError when another process writes it;
  /// ReadOnlyStoreError when it is opened for writing where it cannot be written.
  explicit StudyDatabase(const std::string& path, OpenFor mode = OpenFor::kWriting);
  ~StudyDatabase();
  StudyDatabase(const StudyDatabase&) = delete;
  StudyDatabase& operator=(const StudyDatabase&) = delete;

  const std::string& path() const { return m_path; }
  /// The file the connection reads: path(), or the migrated copy of an older file opened for
  /// reading.
  const std::string& sqliteFile() const { return m_copy.empty() ? m_path : m_copy; }
  bool readOnly() const { return m_readOnly; }
  /// The file's schema version (an older file opened for reading keeps its own).
  int schemaVersion() const;

  /// Marks every run still 'running' as 'interrupted': called once when the application
  /// opens the database, since no run can be live before then. Returns how many it marked.
  int markInterruptedRuns();

  /// Starts a run (status 'running', started now); returns its id.
  std::int64_t createRun(const RunInfo& info);
  /// Appends steps, presses, raw EMG and notes of a run in one transaction. A note keeps its
  /// createdUtc (the time it was made), or is stamped now when that is empty.
  void append(std::int64_t runId, const std::vector<StepRecord>& steps,
              const std::vector<PressEvent>& presses, const std::vector<EmgRow>& emg,
              const std::vector<RunNote>& notes = {});
  void addCalibration(std::int64_t runId, const std::string& calibrationJson);
  /// Adds a note to a run, at `step` (-1: none).
  void addNote(std::int64_t runId, const std::string& note, std::int64_t step = -1);
  /// Ends a run: complete, aborted or diverged (with a reason), with its metrics: `metrics`
  /// when the caller has them, else computed from the run's stored steps (one read, on the
  /// caller's thread: the writer's, for a live session). A run without steps stores none.
  void finishRun(std::int64_t runId, RunStatus status, const std::string& reason = {},
                 std::optional<StoredMetrics> metrics = std::nullopt);
  /// The run's metrics, computed from its stored steps with its own parameters; nullopt for a
  /// run without steps. Reads every step of the run: call it off the GUI thread.
  std::optional<StoredMetrics> computeRunMetrics(std::int64_t runId) const;
  /// Stores metrics computed for a run that ended without them (an older file's).
  void setRunMetrics(std::int64_t runId, const StoredMetrics& metrics);

  // ---- studies and participants (schema version 2) ----

  /// Creates a study with parameters version 1. Throws StoreError for a name already taken.
  std::int64_t createStudy(const std::string& name, std::uint64_t seed,
                           const std::string& parametersJson, const std::string& consentForm);
  std::vector<StudyRow> studies() const;
  StudyRow study(std::int64_t studyId) const;
  /// Replaces the study's parameters; once the study is locked (its first participant has
  /// started), the change becomes a new version instead. Returns the version now current.
  int setStudyParameters(std::int64_t studyId, const std::string& parametersJson);

  /// Enrols a participant: a fresh pseudonymous code, the condition order from the study's
  /// randomizer (aborted and withdrawn participants' slots given back), and three planned runs,
  /// one per condition in that order. `note` must hold no identity.
  ParticipantRow enrolParticipant(std::int64_t studyId, const std::string& note = {});
  std::vector<ParticipantRow> participants(std::int64_t studyId) const;
  ParticipantRow participant(std::int64_t participantId) const;
  void setParticipantStatus(std::int64_t participantId, const std::string& status);
  void setParticipantComments(std::int64_t participantId, const std::string& comments);
  /// The first position (0..2) in the participant's order without a complete run; -1 when
  /// all three are complete. An interrupted participant resumes here.
  int nextPosition(std::int64_t participantId) const;
  /// Starts the run at `position` of the participant's order: the planned run if it is still
  /// planned, else a new run for that condition (after an interrupted or aborted one). `info`
  /// gives what is known at the start (arm, sources, device). Locks the study's parameters.
  std::int64_t startParticipantRun(std::int64_t participantId, int position, RunInfo info);
  /// Withdrawal: deletes every run of the participant, with its steps, presses, EMG,
  /// calibrations and notes, in one transaction; keeps the code, marked 'withdrawn', so that it
  /// is never given out again. Nothing stays recoverable: deleted content is overwritten
  /// (secure_delete), the write-ahead log is emptied, and the participant's rows are erased
  /// from the copies migrations left (`path.schemaN.bak`), or a copy that cannot be cleaned is
  /// removed. Returns what was done beyond the database itself, a sentence each.
  std::vector<std::string> withdrawParticipant(std::int64_t participantId);

  /// Every run, or a study's runs (planned ones included), in id order.
  /// kStored: a run whose step count was not stored when it ended (live, interrupted, or ended
  /// before schema 4) gets stepsLogged -1 instead of a count, which reads all its steps.
  enum class StepCounts { kCounted, kStored };
  std::vector<RunRow> runs(std::int64_t studyId = 0,
                           StepCounts counts = StepCounts::kCounted) const;
  /// The number of steps logged for run `runId`.
  std::int64_t stepCount(std::int64_t runId) const;
  /// A participant's runs (planned ones included), in id order.
  std::vector<RunRow> participantRuns(std::int64_t participantId) const {
    return selectRuns("r.participant_id", participantId);
  }
  /// One run. Throws StoreError for an id the file does not hold.
  RunRow run(std::int64_t runId) const;
  std::vector<StepRecord> steps(std::int64_t runId) const;
  std::vector<PressEvent> presses(std::int64_t runId) const;
  std::vector<EmgRow> emg(std::int64_t runId) const;
  std::vector<std::string> calibrations(std::int64_t runId) const;
  /// The run's calibrations with the time each was stored, oldest first.
  std::vector<RunCalibration> calibrationRows(std::int64_t runId) const;
  /// The run's notes, oldest first.
  std::vector<RunNote> notes(std::int64_t runId) const;

 private:
  void openForReading();
  void migrate();
  int connectionSchemaVersion() const;
  // runs whose `column` equals `value`, or every run for an empty column
  std::vector<RunRow> selectRuns(const char* column, std::int64_t value,
                                 StepCounts counts = StepCounts::kCounted) const;
  void backUpBeforeMigrating(int version);
  void exec(const std::string& sql) const;

  std::string m_path;
  bool m_readOnly = false;
  std::unique_ptr<DatabaseLock> m_lock;  // held while writing
  std::string m_copy;                    // the migrated copy of an older file being read
  int m_fileSchema = -1;                 // that file's own version
  std::string m_connection;              // QSqlDatabase connection name, unique per instance
};

/// Throws StoreError, naming `path`, unless it is an existing study database this build can
/// read (not another application's SQLite file, not the consent store, not newer). Reads it
/// through a read-only connection and writes nothing.
void checkStudyDatabaseFile(const std::string& path);

/// Current UTC time as ISO 8601 with milliseconds, "2026-12-12T22:47:04.123Z".
std::string utcNow();

}  // namespace acrl::store
