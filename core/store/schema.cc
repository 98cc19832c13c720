#include "core/store/schema.h"

namespace acrl::store {
namespace {

// steps holds one column per StepRecord field, named as in the per-step CSV. Version 1 created
// the first sixteen; later versions add theirs with ALTER TABLE, so this list stays frozen.
std::string stepsTableV1() {
  static const char* const columns[] = {
      "step",        "time_s",       "target_rad",   "learner_rad", "error_rad",  "emg",
      "ideal_emg",   "action",       "mu",           "sigma",       "reward_mdp", "presses",
      "press_count", "reward_human", "reward_total", "delta"};
  std::string sql =
      "CREATE TABLE steps (run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE";
  for (const std::string column : columns)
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

// What runs has recorded of a run's software, arm, sources and device since version 1.
constexpr const char* kRunSourceColumns =
    " software_version TEXT NOT NULL, arm TEXT NOT NULL, emg_source TEXT NOT NULL,"
    " feedback_source TEXT NOT NULL, device_firmware TEXT, device_battery_percent INTEGER,"
    " steps_planned INTEGER NOT NULL,";

// The runs table from schema version 2 on; version 3 adds the status 'diverged'.
std::string runsTable(const std::string& name, int version) {
  return "CREATE TABLE " + name +
         " ("
         " id INTEGER PRIMARY KEY,"
         " study_id INTEGER REFERENCES studies(id) ON DELETE CASCADE,"
         " participant_id INTEGER REFERENCES participants(id) ON DELETE CASCADE,"
         " order_position INTEGER,"  // 0..2 in the participant's order; NULL outside it
         " kind TEXT NOT NULL DEFAULT 'session' CHECK (kind IN ('session', 'practice', "
         "'simulated')),"
         " condition TEXT NOT NULL,"
         " seed INTEGER NOT NULL,"
         " parameters TEXT NOT NULL,"
         " parameters_version INTEGER,"  // the study's parameters version; NULL outside a study
         + kRunSourceColumns +
         " started_utc TEXT,"  // NULL while planned
         " ended_utc TEXT,"
         " status TEXT NOT NULL CHECK (status IN"
         "   ('planned', 'running', 'complete', 'aborted', 'interrupted'" +
         std::string(version >= 3 ? ", 'diverged'" : "") +
         ")),"
         " status_reason TEXT)";
}

// The columns runs has had since version 2, for the copy when it is rebuilt.
const char* const kRunsColumnsV2 =
    "id, study_id, participant_id, order_position, kind, condition, seed, parameters,"
    " parameters_version, software_version, arm, emg_source, feedback_source, device_firmware,"
    " device_battery_percent, steps_planned, started_utc, ended_utc, status, status_reason";

// The number of REWARD presses among a steps row's press_count, for rows written before
// version 5 kept them apart: every press was worth the run's rewardValue or punishValue
// (rewardsFromPressSum() in core/study/step_record). `steps` and `runs` name the two tables.
std::string rewardsFromPressSum(const std::string& steps, const std::string& runs) {
  const auto button = [&runs](const char* key, const char* otherwise) {
    return "COALESCE(CASE WHEN json_valid(" + runs + ".parameters) THEN json_extract(" + runs +
           ".parameters, '$." + key + "') END, " + otherwise + ")";
  };
  const std::string rv = button("rewardValue", "1.0");
  const std::string pv = button("punishValue", "-0.5");
  return "COALESCE(CASE WHEN " + steps + ".press_count <= 0 OR " + rv + " = " + pv +
         " THEN 0 ELSE MAX(0, MIN(" + steps + ".press_count, CAST(ROUND((" + steps + ".presses - " +
         steps + ".press_count * " + pv + ") / (" + rv + " - " + pv + ")) AS INTEGER))) END, 0)";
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
               + std::string(kRunSourceColumns) +
               " started_utc TEXT NOT NULL,"
               " ended_utc TEXT,"
               " status TEXT NOT NULL CHECK (status IN"
               "   ('planned', 'running', 'complete', 'aborted', 'interrupted')),"
               " status_reason TEXT)",
           stepsTableV1(),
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
      {2,
       {
           // A study: its name, seed, consent form and parameters. Parameters are locked once
           // the first participant starts; a change after that is a new version.
           "CREATE TABLE studies ("
           " id INTEGER PRIMARY KEY,"
           " name TEXT NOT NULL UNIQUE,"
           " seed INTEGER NOT NULL,"
           " consent_form TEXT NOT NULL,"  // the form's resource name or file path
           " created_utc TEXT NOT NULL,"
           " locked_utc TEXT)",
           "CREATE TABLE study_parameters ("
           " study_id INTEGER NOT NULL REFERENCES studies(id) ON DELETE CASCADE,"
           " version INTEGER NOT NULL,"
           " parameters TEXT NOT NULL,"
           " created_utc TEXT NOT NULL,"
           " PRIMARY KEY (study_id, version)) WITHOUT ROWID",
           // A participant is a pseudonymous code: no name, no initials. condition_order
           // indexes the six orders of C, C+F and F (core/study/randomizer.h).
           "CREATE TABLE participants ("
           " id INTEGER PRIMARY KEY,"
           " study_id INTEGER NOT NULL REFERENCES studies(id) ON DELETE CASCADE,"
           " code TEXT NOT NULL UNIQUE,"
           " enrol_index INTEGER NOT NULL,"
           " condition_order INTEGER NOT NULL CHECK (condition_order BETWEEN 0 AND 5),"
           " note TEXT,"      // must hold no identity; the UI says so
           " comments TEXT,"  // the participant's closing comments
           " status TEXT NOT NULL CHECK (status IN"
           "   ('enrolled', 'active', 'complete', 'aborted', 'withdrawn')),"
           " enrolled_utc TEXT NOT NULL,"
           " UNIQUE (study_id, enrol_index))",
           // runs gain their study, participant and place in the order, and a planned run
           // has no start time yet: the table is rebuilt (SQLite cannot relax NOT NULL in
           // place). Runs of v1 become sessions outside any study.
           runsTable("runs_v2", 2),
           "INSERT INTO runs_v2 (id, condition, seed, parameters, software_version, arm, "
           "emg_source,"
           " feedback_source, device_firmware, device_battery_percent, steps_planned, started_utc,"
           " ended_utc, status, status_reason) SELECT id, condition, seed, parameters,"
           " software_version, arm, emg_source, feedback_source, device_firmware,"
           " device_battery_percent, steps_planned, started_utc, ended_utc, status, status_reason"
           " FROM runs",
           "DROP TABLE runs",
           "ALTER TABLE runs_v2 RENAME TO runs",
           "CREATE INDEX runs_by_participant ON runs (participant_id, order_position)",
       }},
      {3,
       {
           // A run whose agent produced a non-finite value ends 'diverged' at that step
           // (status_reason names it): runs is rebuilt, as in version 2, for the new CHECK.
           runsTable("runs_v3", 3),
           std::string("INSERT INTO runs_v3 (") + kRunsColumnsV2 + ") SELECT " + kRunsColumnsV2 +
               " FROM runs",
           "DROP TABLE runs",
           "ALTER TABLE runs_v3 RENAME TO runs",
           "CREATE INDEX runs_by_participant ON runs (participant_id, order_position)",
           // 1 where the step ran on EMG older than the live session's limit
           "ALTER TABLE steps ADD COLUMN emg_stale INTEGER NOT NULL DEFAULT 0",
           // the step a note refers to (a pause, a resume, a refused press), NULL for none
           "ALTER TABLE run_notes ADD COLUMN step INTEGER",
       }},
      {4,
       {
           // The run list's measures (StoredMetrics), written when a run ends, so that a review
           // reads no steps for them. NULL while a run is live, for an interrupted one, and for
           // every run ended before this version: the review computes those in the background.
           "ALTER TABLE runs ADD COLUMN steps_logged INTEGER",
           "ALTER TABLE runs ADD COLUMN mae_rad REAL", "ALTER TABLE runs ADD COLUMN emg_error REAL",
           "ALTER TABLE runs ADD COLUMN feedback_count INTEGER",
           "ALTER TABLE runs ADD COLUMN convergence_step INTEGER",  // -1: never settled
       }},
      {5,
       {
           // Each step's presses apart: REWARD, PUNISH, and refused (the feedback budget was
           // spent). The steps of earlier versions get theirs from the summed press values.
           "ALTER TABLE steps ADD COLUMN reward_count INTEGER NOT NULL DEFAULT 0",
           "ALTER TABLE steps ADD COLUMN punish_count INTEGER NOT NULL DEFAULT 0",
           "ALTER TABLE steps ADD COLUMN refused_count INTEGER NOT NULL DEFAULT 0",
           "UPDATE steps SET reward_count = COALESCE((SELECT " +
               rewardsFromPressSum("steps", "runs") +
               " FROM runs WHERE runs.id = steps.run_id), 0) WHERE press_count > 0",
           "UPDATE steps SET punish_count = press_count - reward_count WHERE press_count > 0",
       }},
  };
  return all;
}

int latestSchemaVersion() { return migrations().back().version; }

std::vector<std::string> readInPlaceAsLatest(int version) {
  if (version < 3 || version >= latestSchemaVersion() || latestSchemaVersion() != 5) return {};
  // TEMP views shadow main's tables for every unqualified name on the connection
  std::vector<std::string> views;
  // version 4 added the run list's measures, NULL in the runs of version 3 (computed by the
  // review)
  if (version < 4)
    views.push_back(
        "CREATE TEMP VIEW runs AS SELECT *, NULL AS steps_logged, NULL AS mae_rad, NULL AS "
        "emg_error, NULL AS feedback_count, NULL AS convergence_step FROM main.runs");
  // version 5 counts REWARD and PUNISH presses apart: derived from the summed values
  const std::string rewards = rewardsFromPressSum("s", "r");
  views.push_back("CREATE TEMP VIEW steps AS SELECT s.*, " + rewards + " AS reward_count, " +
                  "s.press_count - " + rewards +
                  " AS punish_count, 0 AS refused_count FROM main.steps s JOIN main.runs r ON "
                  "r.id = s.run_id");
  return views;
}

const std::set<std::string>& studyTables() {
  static const std::set<std::string> tables = {
      "runs",      "steps",   "presses",          "emg_samples", "calibrations",
      "run_notes", "studies", "study_parameters", "participants"};
  return tables;
}

}  // namespace acrl::store
