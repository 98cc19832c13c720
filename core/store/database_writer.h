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

/// How the writer is doing, for the status bar.
struct WriterStatus {
  std::int64_t stepsCommitted = 0;
  std::int64_t pressesCommitted = 0;
  std::int64_t emgCommitted = 0;
  std::string lastError;  ///< empty while every commit succeeds
};

/// Writes a live run's records to the study database from a thread of its own, committing
/// whatever arrived every `interval` (at most one second), so the control loop never waits
/// on the disk. A failed commit (a full disk, a locked file) keeps the batch and retries it on
/// the next tick; nothing is dropped, and the error is reported in status().
///
/// Thread contract: construct, pushEmg(), status() and finish() from any thread; pushEmg()
/// holds a mutex for one append. The writer's thread owns its own database connection.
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

  /// Flushes everything, marks the run 'complete' or 'aborted' (with `reason`), and stops.
  /// Returns false, with status().lastError set, if the final commit failed.
  bool finish(const std::string& status, const std::string& reason = {});

  WriterStatus status() const;

 private:
  void loop();
  bool flush(StudyDatabase& db);  // writer thread only

  const std::string m_path;
  const std::int64_t m_runId;
  SessionLog& m_log;
  const int m_reader;
  const std::chrono::milliseconds m_interval;

  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::vector<EmgRow> m_emgPending;          // guarded by m_mutex
  bool m_stopping = false;                   // guarded by m_mutex
  std::string m_finalStatus, m_finalReason;  // guarded by m_mutex
  WriterStatus m_status;                     // guarded by m_mutex
  bool m_finished = false;                   // guarded by m_mutex

  // writer thread only: a batch read from the log but not yet committed
  SessionBatch m_batch;
  std::vector<EmgRow> m_emgBatch;
  std::thread m_thread;
};

}  // namespace acrl::store
