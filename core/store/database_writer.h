#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/session/session_log.h"
#include "core/store/study_database.h"

namespace acrl::store {

/// How the writer is doing, for the status bar and for quitting.
struct WriterStatus {
  std::int64_t stepsCommitted = 0;
  std::int64_t pressesCommitted = 0;
  std::int64_t emgCommitted = 0;
  std::int64_t notesCommitted = 0;
  /// Held in memory after a failed commit, waiting for one that succeeds (as of the last try).
  std::int64_t stepsUnsaved = 0;
  std::int64_t pressesUnsaved = 0;
  std::int64_t emgUnsaved = 0;
  std::int64_t notesUnsaved = 0;
  std::string lastError;  ///< empty while every commit succeeds
  bool finished = false;  ///< the run's final status is in the database
};

/// Everything of one live run, as the application holds it: for saving the run to another
/// study database when its own cannot be written.
struct RunCopy {
  RunInfo info;
  std::string calibrationJson;
  std::vector<StepRecord> steps;
  std::vector<PressEvent> presses;
  std::vector<EmgRow> emg;
  std::vector<RunNote> notes;  ///< their time, step and text (none: the copy's time)
  RunStatus status = RunStatus::kAborted;
  std::string statusReason;
};

/// Writes `run` as a run of the study database at `path` (created; a file already there is
/// refused, so nothing of someone else's is touched), outside any study or participant (the
/// notes say where it came from). Returns its id there. Throws StoreError.
std::int64_t saveRunCopy(const std::string& path, const RunCopy& run);

/// Writes a live run's records to the study database from a thread of its own, committing
/// whatever arrived every `interval` (at most one second), so the control loop never waits
/// on the disk. A failed commit (a full disk, a locked file) keeps the batch and retries it on
/// the next tick; nothing is dropped, and the error and what is held are in status(). A
/// finish() that cannot commit keeps everything too: finish() again retries, discard() gives
/// it up knowingly, and allEmg() (with the session log) lets the run be saved elsewhere.
///
/// Run notes (a pause, a refused press, the experimenter's remark) go the same way, in the same
/// transaction as the steps of their tick, with the time they were made.
///
/// Thread contract: construct, pushEmg(), pushNote(), status() and finish() from any thread;
/// pushEmg() and pushNote() hold a mutex for one append. The writer's thread owns its own database
/// connection.
class DatabaseWriter {
 public:
  DatabaseWriter(std::string path, std::int64_t runId, SessionLog& log,
                 std::chrono::milliseconds interval = std::chrono::milliseconds(250));
  /// Flushes what is left and ends the thread; the run stays 'running' unless finish() was
  /// called, so a crash and a forgotten finish() read the same way: interrupted.
  ~DatabaseWriter();
  DatabaseWriter(const DatabaseWriter&) = delete;
  DatabaseWriter& operator=(const DatabaseWriter&) = delete;

  /// Raw Myo samples to store with the run.
  void pushEmg(const std::vector<EmgRow>& samples);
  /// A note on the run, stored on the next tick; one without a createdUtc is stamped now.
  void pushNote(RunNote note);

  /// Flushes everything, marks the run complete, aborted or diverged (with `reason` and the
  /// metrics of what was stored, computed here on the writer's thread), and stops. Returns false,
  /// with status().lastError set, if a commit failed: what was not saved is still held, and calling
  /// finish() again (once the disk has room) tries again.
  bool finish(RunStatus status, const std::string& reason = {});
  /// Drops what is held unsaved and marks the run with `status` and `reason` (which should
  /// say what was lost). False, with status().lastError set, if even that cannot be written.
  bool discard(RunStatus status, const std::string& reason);

  WriterStatus status() const;
  /// Every raw sample pushed for the run, saved or not.
  std::vector<EmgRow> allEmg() const;

 private:
  void loop();
  bool flush(StudyDatabase& db);         // writer thread only
  void dropHeld();                       // writer thread only
  bool end(StudyDatabase* db, bool ok);  // writer thread only: the final status, if `ok`
  bool stopAndJoin(RunStatus status, const std::string& reason, bool discarding);

  const std::string m_path;
  const std::int64_t m_runId;
  SessionLog& m_log;
  const int m_reader;
  const std::chrono::milliseconds m_interval;

  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::vector<EmgRow> m_emgPending;        // guarded by m_mutex
  std::vector<EmgRow> m_emgAll;            // guarded by m_mutex
  std::vector<RunNote> m_notesPending;     // guarded by m_mutex
  bool m_stopping = false;                 // guarded by m_mutex
  bool m_discarding = false;               // guarded by m_mutex
  std::optional<RunStatus> m_finalStatus;  // guarded by m_mutex
  std::string m_finalReason;               // guarded by m_mutex
  WriterStatus m_status;                   // guarded by m_mutex

  // writer thread only: a batch read from the log but not yet committed
  SessionBatch m_batch;
  std::vector<EmgRow> m_emgBatch;
  std::vector<RunNote> m_notesBatch;
  std::thread m_thread;
};

}  // namespace acrl::store
