#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/session/press_queue.h"
#include "core/study/step_record.h"

namespace acrl::store {

/// A database that cannot be opened, read or written; the message names the file and the cause.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
};

/// A run as stored.
struct RunRow {
  std::int64_t id = 0;
  RunInfo info;
  std::string startedUtc, endedUtc;
  std::string status;  ///< planned, running, complete, aborted, interrupted
  std::string statusReason;
  std::int64_t stepsLogged = 0;
};

/// One raw 200 Hz Myo sample.
struct EmgRow {
  std::int64_t sampleIndex = 0;
  std::array<std::int8_t, 8> channels{};
};

/// The study database: one SQLite file, through QtSql, in WAL mode so that a reader (the
/// review window) never blocks the writer and a killed process loses only what it had not
/// committed. Holds no participant identity: consent records live in their own file.
///
/// Thread contract: each instance owns one connection and must be used only on the thread
/// that created it. Open one instance per thread on the same file.
class StudyDatabase {
 public:
  /// Opens `path`, creating it (and its folder) if needed, and brings the schema up to date.
  /// Throws StoreError for a file that is not an SQLite database, cannot be written, or was
  /// written by a newer version of the application.
  explicit StudyDatabase(const std::string& path);
  ~StudyDatabase();
  StudyDatabase(const StudyDatabase&) = delete;
  StudyDatabase& operator=(const StudyDatabase&) = delete;

  const std::string& path() const { return m_path; }
  int schemaVersion() const;

  /// Marks every run still 'running' as 'interrupted': called once when the application
  /// opens the database, since no run can be live before then. Returns how many it marked.
  int markInterruptedRuns();

  /// Starts a run (status 'running', started now); returns its id.
  std::int64_t createRun(const RunInfo& info);
  /// Appends steps, presses and raw EMG of a run in one transaction.
  void append(std::int64_t runId, const std::vector<StepRecord>& steps,
              const std::vector<PressEvent>& presses, const std::vector<EmgRow>& emg);
  void addCalibration(std::int64_t runId, const std::string& calibrationJson);
  void addNote(std::int64_t runId, const std::string& note);
  /// Ends a run: status 'complete' or 'aborted' (with a reason).
  void finishRun(std::int64_t runId, const std::string& status, const std::string& reason = {});

  std::vector<RunRow> runs() const;
  std::vector<StepRecord> steps(std::int64_t runId) const;
  std::vector<PressEvent> presses(std::int64_t runId) const;
  std::vector<EmgRow> emg(std::int64_t runId) const;
  std::vector<std::string> calibrations(std::int64_t runId) const;

 private:
  void migrate();
  void exec(const std::string& sql) const;

  std::string m_path;
  std::string m_connection;  // QSqlDatabase connection name, unique per instance
};

/// Current UTC time as ISO 8601 with milliseconds, "2026-12-12T22:47:04.123Z".
std::string utcNow();

}  // namespace acrl::store
