#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/session/live_metrics.h"
#include "core/session/press_queue.h"
#include "core/session/session_log.h"
#include "core/session/session_runner.h"
#include "core/store/database_writer.h"
#include "core/store/study_database.h"

namespace acrl {
class ControlSource;
}

namespace acrl {
namespace ui {

/// What a live session is made of.
struct SessionSetup {
  Parameters params;
  const Condition* condition = nullptr;
  std::uint64_t seed = 1;
  /// The participant's control signal, for conditions with human control (C, C+F); the
  /// session takes it over. Conditions that simulate the control signal ignore it.
  std::unique_ptr<ControlSource> control;
  std::string emgSourceName;   ///< recorded with the run: "simulated", "myo", "file:NAME"
  std::string deviceFirmware;  ///< with a Myo
  int deviceBatteryPercent = -1;
  std::string calibrationJson;  ///< with a calibrated EMG pipeline
  std::string softwareVersion;
  /// A run of a study participant: the planned run at `orderPosition` of their order is the
  /// one started (see StudyDatabase::startParticipantRun). 0: a run outside any study.
  std::int64_t participantId = 0;
  int orderPosition = -1;
  store::RunKind kind = store::RunKind::kSession;  ///< session or practice
  std::int64_t studyId = 0;                        ///< for a practice run of a study
};

/// What a run that has ended still holds in memory because the study database could not take
/// it (a full disk): its final commit failed, and nothing of it is dropped until the
/// experimenter decides (SessionController::retrySaving, saveRunElsewhere, discardUnsaved).
struct UnsavedRun {
  std::int64_t runId = 0;
  std::int64_t steps = 0, presses = 0, emgSamples = 0, notes = 0;
  std::int64_t stepsTaken = 0;  ///< the run's steps in all, saved or not
  std::string error;            ///< why the database refused them
};

/// Glue between the session core and the windows: builds the runner, the database writer and
/// the session log for one run, forwards presses, and hands the GUI the new records in
/// batches, at most 30 times a second, through `batch`. Each batch is exactly the records
/// since the previous one. Every pause and resume of the runner goes on the run's record as a
/// run note with its step and reason. The controller holds no learning logic.
///
/// When a run ends and the study database cannot take what is left of it (a full disk), the
/// controller keeps it all (unsaved()) and starts no other run until it is saved, saved to
/// another file, or discarded knowingly; the run's status then says which.
///
/// Thread contract: GUI thread only. The runner and the writer run on threads of their own.
class SessionController : public QObject {
  Q_OBJECT

 public:
  /// `database` is the application's connection (GUI thread); the writer opens its own.
  explicit SessionController(store::StudyDatabase& database, QObject* parent = nullptr);
  ~SessionController() override;

  /// Prepares a new run (recorded as 'running' once started). Returns false and sets `error`
  /// if the session cannot be built (invalid parameters, no control source), or if the previous
  /// run is still unsaved (after one more try to save it).
  bool prepare(SessionSetup setup, QString* error);
  bool hasSession() const { return m_runner != nullptr; }

  /// Records the run in the database and starts it. False, with `error` set, if the database
  /// refuses the run (nothing starts then).
  bool start(QString* error = nullptr);
  void pause();
  /// False while the control source is still at fault (the reason is in status()).
  bool resume();
  void stop();

  /// A press of `value` from either window, made at `steadyNs` (steady_clock's time since its
  /// epoch). Accepted only while the run is running in a condition with human feedback: it
  /// then counts on the next step. Otherwise it is dropped, never kept for later, and the
  /// outcome says why; a press refused while a run is live (paused, a condition without
  /// feedback, or the run's feedback budget spent: kRefusedBudget) goes on the run's record as
  /// a run note (refusedPressNote(): "press refused while paused: value +1, press_time_s
  /// 77.000").
  PressOutcome press(double value, qint64 steadyNs);
  /// How many more presses the run's feedback budget (Parameters::feedbackBudget) allows; -1
  /// when it has none, its condition takes no feedback, or no run is prepared.
  std::int64_t pressesLeft() const;
  /// The experimenter's note on the live run ("participant sneezed"), stored with the step the
  /// run is at and the time now (docs/design.md section 9), through the run's database writer
  /// like every run note, so that neither this thread nor the step thread waits on the disk.
  /// nullopt (nothing stored) when no run is live or `text` is blank; else the note as stored.
  std::optional<store::RunNote> addExperimenterNote(const std::string& text);
  /// Raw Myo samples, stored with the running run when its control signal is the participant's
  /// (dropped when no run is being written, or the run simulates its control signal).
  void pushEmg(const std::vector<store::EmgRow>& samples);

  SessionStatus status() const;
  const LiveMetrics& metrics() const { return m_metrics; }
  const Parameters& params() const { return m_params; }
  const Condition* condition() const { return m_condition; }
  std::int64_t runId() const { return m_runId; }
  /// What the current run's writer has committed; after the run ended, what it committed in
  /// all (the run's steps, presses and EMG in the database).
  store::WriterStatus writerStatus() const;
  StepTimingSummary timing() const;
  std::string controlName() const;

  /// The ended run's data that the database has not taken; nullopt when everything is saved
  /// (or no run ended yet). While a run is live, writerStatus() tells how it is going.
  std::optional<UnsavedRun> unsaved() const;
  /// Tries again to write what is unsaved and the run's final status. True once all is in.
  bool retrySaving();
  /// Writes the whole run (its info, every step, press, EMG sample and note) to a new study
  /// database at `path`, then marks the run here 'aborted' with a reason that says where it
  /// went. Returns the run's id in the new file; `statusWritten` says whether this database
  /// took the status (if not, its next opening marks the run interrupted). Throws
  /// StoreError when the new file cannot be written (nothing is dropped then).
  std::int64_t saveRunElsewhere(const std::string& path, bool* statusWritten);
  /// Drops what is unsaved and marks the run 'aborted' with a reason naming what was lost.
  /// False when even the status cannot be written (the next opening marks it interrupted).
  bool discardUnsaved();

 signals:
  /// New records and presses, in step order, none repeated or skipped.
  void batch(const std::vector<acrl::StepRecord>& records,
             const std::vector<acrl::PressEvent>& presses);
  /// The session's state changed (started, paused, resumed, finished, ...).
  void stateChanged(acrl::SessionState state);

 private:
  void poll();
  void end();
  // a note on the run, handed to its writer; returns it with its time
  store::RunNote addNote(std::string note, std::int64_t step);
  bool runLive() const;
  void settled();                // the ended run is in the database (or given up): the writer goes
  std::string lostText() const;  // "850 of 1000 steps, 3 presses and 5100 EMG samples"

  store::StudyDatabase& m_database;
  Parameters m_params;
  const Condition* m_condition = nullptr;
  std::unique_ptr<ControlSource> m_control;
  std::unique_ptr<PressQueue> m_presses;
  std::unique_ptr<SessionLog> m_log;
  std::unique_ptr<SessionRunner> m_runner;
  std::unique_ptr<store::DatabaseWriter> m_writer;
  store::WriterStatus m_endedWriterStatus;  // the last run's, once its writer has finished
  store::RunInfo m_runInfo;
  std::string m_calibrationJson;
  std::int64_t m_runId = 0;
  std::int64_t m_participantId = 0;
  int m_orderPosition = -1;
  int m_guiReader = -1;
  std::vector<store::RunNote> m_allNotes;  // every note of the run, for a copy elsewhere
  store::RunStatus m_finalStatus = store::RunStatus::kAborted;  // how the ended run is marked
  std::string m_finalReason;
  bool m_unsaved = false;  // the ended run's writer holds what the database refused
  LiveMetrics m_metrics;
  SessionState m_lastState = SessionState::kReady;
  QTimer m_timer;
};

}  // namespace ui
}  // namespace acrl
