#include "core/store/schema.h"

#include "core/study/step_record.h"

namespace acrl::store {
namespace {

// steps holds one column per StepRecord field, named as in the per-step CSV.
std::string stepsTable() {
  std::string sql =
      "CREATE TABLE steps (run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE";
  for (const std::string& column : stepRecordColumns())
    sql += ", " + column +
           (column == "step" || column == "press_count" ? " INTEGER NOT NULL" : " REAL");
  return sql + ", PRIMARY KEY (run_id, step)) WITHOUT ROWID";
}

std::string emgTable() {
  std::string sql =
      "CREATE TABLE emg_samples (run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE, "
      "sample_index INTEGER NOT NULL";
  for (int c = 0; c < 8; ++c) sql += ", ch" + std::to_string(c) + " INTEGER NOT NULL";
  return sql + ", PRIMARY KEY (run_id, sample_index)) WITHOUT ROWID";
}

}  // namespace

const std::vector<Migration>& migrations() {
  static const std::vector<Migration> all = {
      {1,
       {
           // One live or recorded session of one condition. status: planned, running,
           // complete, aborted (with status_reason) or interrupted (found running on open).
           "CREATE TABLE runs ("
           " id INTEGER PRIMARY KEY,"
           " condition TEXT NOT NULL,"
           " seed INTEGER NOT NULL,"
           " parameters TEXT NOT NULL,"  // Parameters as JSON
           " software_version TEXT NOT NULL,"
           " arm TEXT NOT NULL,"
           " emg_source TEXT NOT NULL,"
           " feedback_source TEXT NOT NULL,"
           " device_firmware TEXT,"
           " device_battery_percent INTEGER,"
           " steps_planned INTEGER NOT NULL,"
           " started_utc TEXT NOT NULL,"
           " ended_utc TEXT,"
           " status TEXT NOT NULL CHECK (status IN"
           "   ('planned', 'running', 'complete', 'aborted', 'interrupted')),"
           " status_reason TEXT)",
           stepsTable(),
           "CREATE TABLE presses ("
           " id INTEGER PRIMARY KEY,"
           " run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,"
           " press_time_s REAL NOT NULL,"  // since the session started, steady clock
           " value REAL NOT NULL,"
           " applied_step INTEGER NOT NULL,"
           " applied_time_s REAL NOT NULL,"  // when that step took it
           " simulated INTEGER NOT NULL)",
           "CREATE INDEX presses_by_run ON presses (run_id, applied_step)",
           emgTable(),
           "CREATE TABLE calibrations ("
           " id INTEGER PRIMARY KEY,"
           " run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,"
           " created_utc TEXT NOT NULL,"
           " calibration TEXT NOT NULL)",  // EMG calibration as JSON
           "CREATE TABLE run_notes ("
           " id INTEGER PRIMARY KEY,"
           " run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,"
           " created_utc TEXT NOT NULL,"
           " note TEXT NOT NULL)",
       }},
  };
  return all;
}

int latestSchemaVersion() { return migrations().back().version; }

}  // namespace acrl::store
