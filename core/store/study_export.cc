#include "core/store/study_export.h"

#include <QSqlError>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "core/io/atomic_file_writer.h"
#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/store/sqlite_connection.h"
#include "core/study/metrics.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"

namespace acrl::store {

namespace fs = std::filesystem;

namespace {

// rows are held back until this much text is ready, then written in one call
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

// One CSV file being written: each row goes through CsvWriter (RFC 4180 quoting), ends with '\n'
// instead of its CRLF, and streams into "NAME.partial", which commit() renames over NAME once
// complete; the whole of steps.csv or emg.csv is never held in memory.
class CsvFileOut {
 public:
  CsvFileOut(fs::path path, const std::vector<std::string>& header) : m_file(std::move(path)) {
    m_row.row(header);
    takeRow();
  }

  /// The record being built; endRow() writes it.
  CsvWriter& row() { return m_row; }
  void endRow() {
    m_row.endRow();
    takeRow();
    ++m_rows;
  }
  std::int64_t rows() const { return m_rows; }

  /// Writes what is left, flushes it to the disk and renames the file into place.
  void commit() {
    flush();
    m_file.commit();
  }

 private:
  void takeRow() {
    const std::string& text = m_row.text();  // ends with CsvWriter's "\r\n"
    m_buffer.append(text, 0, text.size() - 2);
    m_buffer += '\n';
    m_row.clear();
    if (m_buffer.size() >= kFlushBytes) flush();
  }
  void flush() {
    m_file.write(m_buffer);
    m_buffer.clear();
  }

  AtomicFileWriter m_file;
  CsvWriter m_row;
  std::string m_buffer;
  std::int64_t m_rows = 0;
};

// ---- fields: a missing value is an empty field, which pandas reads as NaN and R as NA ----

void empty(CsvWriter& w) { w.field(std::string_view()); }

void number(CsvWriter& w, double value) {
  if (std::isnan(value))
    empty(w);
  else if (std::isinf(value))
    w.field(value > 0 ? "Inf" : "-Inf");  // as both R and pandas read them
  else
    w.field(value);
}

void integerOr(CsvWriter& w, long long value, long long none) {
  if (value == none)
    empty(w);
  else
    w.field(value);
}

void text(CsvWriter& w, const std::string& value) { w.field(std::string_view(value)); }

void unsignedInteger(CsvWriter& w, std::uint64_t value) { text(w, std::to_string(value)); }

// ---- headers ----

std::vector<std::string> withRunColumns(std::vector<std::string> leading,
                                        const std::vector<std::string>& rest) {
  leading.insert(leading.end(), rest.begin(), rest.end());
  return leading;
}

const std::vector<std::string> kRunsHeader = {"run_id",
                                              "study",
                                              "participant",
                                              "kind",
                                              "condition",
                                              "order_position",
                                              "seed",
                                              "status",
                                              "status_reason",
                                              "started_utc",
                                              "ended_utc",
                                              "steps_planned",
                                              "steps_logged",
                                              "arm",
                                              "emg_source",
                                              "feedback_source",
                                              "device_firmware",
                                              "device_battery_percent",
                                              "parameters_version",
                                              "software_version"};

const std::vector<std::string> kSummaryHeader = {
    "run_id",          "participant",    "condition",        "order_position", "kind",
    "status",          "steps",          "mae_last5000_rad", "mae_tail_steps", "mae_first1000_rad",
    "emg_error",       "feedback_count", "presses_reward",   "presses_punish", "presses_refused",
    "convergence_step"};

const std::vector<std::string> kPressesColumns = {"value", "press_time_s", "applied_step",
                                                  "applied_time_s", "simulated"};

const std::vector<std::string> kEmgColumns = {"sample_index", "ch0", "ch1", "ch2", "ch3",
                                              "ch4",          "ch5", "ch6", "ch7"};

// every run note: the pauses and resumes with their reasons, refused presses, the experimenter's
// remarks; elapsed_s is the run's time at the note's step, as the main window's clock shows it
const std::vector<std::string> kNotesHeader = {"run_id",    "participant", "condition", "step",
                                               "elapsed_s", "created_utc", "note"};

// every EMG calibration stored with a run (EmgCalibration::toJson, on one line)
const std::vector<std::string> kCalibrationsHeader = {"run_id", "participant", "condition",
                                                      "created_utc", "calibration"};

const std::vector<std::string> kParticipantsHeader = {"participant",     "study",  "enrol_index",
                                                      "condition_order", "status", "enrolled_utc",
                                                      "comments",        "note"};

const std::vector<std::string> kStudiesHeader = {"study_id",    "name",       "seed",
                                                 "created_utc", "locked_utc", "parameters_version"};

const std::vector<std::string> kStudyParametersHeader = {"study", "version", "created_utc",
                                                         "parameters"};

// ---- the database side ----

struct ParameterVersion {
  std::int64_t studyId = 0;
  int version = 0;
  std::string createdUtc;
  std::string json;
};

// Every parameters version of the studies (StudyDatabase gives only the current one), read on a
// connection of its own to the same file.
std::vector<ParameterVersion> parameterVersions(const std::string& path, std::int64_t studyId) {
  const std::string connection = detail::openSqliteReadOnly(path, "acrl-export");
  std::vector<ParameterVersion> out;
  try {
    detail::Statement s(detail::database(connection), path,
                        QString("SELECT study_id, version, created_utc, parameters FROM "
                                "study_parameters ") +
                            (studyId > 0 ? "WHERE study_id = ? " : "") +
                            "ORDER BY study_id, version");
    if (studyId > 0) s.bind(QVariant::fromValue<qlonglong>(studyId));
    s.run();
    QSqlQuery& r = s.query();
    while (r.next())
      out.push_back({r.value("study_id").toLongLong(), r.value("version").toInt(),
                     detail::textOf(r, "created_utc"), detail::textOf(r, "parameters")});
  } catch (...) {
    detail::closeSqlite(connection);
    throw;
  }
  detail::closeSqlite(connection);
  return out;
}

// JSON on one line, so that a row of study_parameters.csv is a line too; text that does not
// parse is kept as it is
std::string oneLine(const std::string& json) {
  try {
    return parseJson(json).dump(0);
  } catch (const JsonError&) {
    return json;
  }
}

Parameters runParameters(const StudyDatabase& db, const RunRow& run) {
  try {
    return Parameters::fromJson(parseJson(run.info.parametersJson));
  } catch (const std::exception& e) {  // JsonError or ParameterError
    throw StoreError(db.path() + ": the parameters of run " + std::to_string(run.id) +
                     " do not parse: " + e.what());
  }
}

// The run's step length in seconds, for a note's time in the run; NaN (an empty elapsed_s) when
// its parameters cannot be read: a note is exported whatever its run's record holds.
double stepSeconds(const RunRow& run) {
  try {
    return Parameters::fromJson(parseJson(run.info.parametersJson)).stepMs / 1000.0;
  } catch (const std::exception&) {  // JsonError or ParameterError
    return std::nan("");
  }
}

// ---- the output folder ----

void clearExportFiles(const fs::path& outDir) {
  std::error_code ec;
  for (const std::string& name : exportFileNames()) {
    fs::remove(outDir / name, ec);
    fs::remove(outDir / (name + ".partial"), ec);
  }
  fs::create_directories(outDir, ec);
  if (ec) throw FileError("cannot create " + outDir.string() + ": " + ec.message());
}

// ---- the files ----

class Exporter {
 public:
  Exporter(const StudyDatabase& db, std::int64_t studyId, fs::path outDir)
      : m_db(db), m_studyId(studyId), m_outDir(std::move(outDir)) {}

  void studies(const std::vector<StudyRow>& studies) {
    CsvFileOut out(m_outDir / "studies.csv", kStudiesHeader);
    for (const StudyRow& s : studies) {
      m_studyNames[s.id] = s.name;
      out.row().field(static_cast<long long>(s.id));
      text(out.row(), s.name);
      unsignedInteger(out.row(), s.seed);
      text(out.row(), s.createdUtc);
      text(out.row(), s.lockedUtc);
      out.row().field(s.parametersVersion);
      out.endRow();
    }
    commit(out, "studies.csv");
    m_summary.studies = out.rows();

    CsvFileOut versions(m_outDir / "study_parameters.csv", kStudyParametersHeader);
    for (const ParameterVersion& v : parameterVersions(m_db.sqliteFile(), m_studyId)) {
      text(versions.row(), studyName(v.studyId));
      versions.row().field(v.version);
      text(versions.row(), v.createdUtc);
      text(versions.row(), oneLine(v.json));
      versions.endRow();
    }
    commit(versions, "study_parameters.csv");
  }

  void participants(const std::vector<StudyRow>& studies) {
    CsvFileOut out(m_outDir / "participants.csv", kParticipantsHeader);
    for (const StudyRow& s : studies) {
      for (const ParticipantRow& p : m_db.participants(s.id)) {
        CsvWriter& w = out.row();
        text(w, p.code);
        text(w, s.name);
        w.field(static_cast<long long>(p.enrolIndex));
        text(w, conditionOrderText(p.conditionOrder));
        text(w, p.status);
        text(w, p.enrolledUtc);
        text(w, p.comments);
        text(w, p.note);
        out.endRow();
      }
    }
    commit(out, "participants.csv");
    m_summary.participants = out.rows();
  }

  // One pass over the runs: each run's steps, presses and EMG are read once and streamed out.
  void runs(const std::function<void(double)>& progress) {
    const std::vector<RunRow> all = m_db.runs(m_studyId);
    CsvFileOut runsOut(m_outDir / "runs.csv", kRunsHeader);
    CsvFileOut summaryOut(m_outDir / "summary.csv", kSummaryHeader);
    CsvFileOut stepsOut(
        m_outDir / "steps.csv",
        withRunColumns({"run_id", "participant", "condition"}, stepRecordColumns()));
    CsvFileOut pressesOut(m_outDir / "presses.csv",
                          withRunColumns({"run_id", "participant", "condition"}, kPressesColumns));
    CsvFileOut notesOut(m_outDir / "notes.csv", kNotesHeader);
    CsvFileOut calibrationsOut(m_outDir / "calibrations.csv", kCalibrationsHeader);
    std::optional<CsvFileOut> emgOut;  // only once some raw EMG turns up

    for (std::size_t i = 0; i < all.size(); ++i) {
      const RunRow& run = all[i];
      const std::vector<StepRecord> steps = m_db.steps(run.id);
      const std::vector<PressEvent> presses = m_db.presses(run.id);
      const std::vector<EmgRow> emg = m_db.emg(run.id);

      for (const StepRecord& r : steps) {
        text(runKey(stepsOut.row(), run), run.info.condition);
        const auto values = stepRecordValues(r);
        for (const double v : values) number(stepsOut.row(), v);
        stepsOut.endRow();
      }
      int rewards = 0;
      int punishments = 0;
      for (const PressEvent& p : presses) {
        CsvWriter& w = runKey(pressesOut.row(), run);
        text(w, run.info.condition);
        number(w, p.value);
        number(w, p.pressTimeS);
        w.field(static_cast<long long>(p.appliedStep));
        number(w, p.appliedTimeS);
        w.field(p.simulated ? 1 : 0);
        pressesOut.endRow();
        rewards += p.value > 0 ? 1 : 0;
        punishments += p.value < 0 ? 1 : 0;
      }
      if (!emg.empty() && !emgOut)
        emgOut.emplace(m_outDir / "emg.csv",
                       withRunColumns({"run_id", "participant"}, kEmgColumns));
      for (const EmgRow& e : emg) {
        CsvWriter& w = runKey(emgOut->row(), run);
        w.field(static_cast<long long>(e.sampleIndex));
        for (const std::int8_t c : e.channels) w.field(static_cast<int>(c));
        emgOut->endRow();
      }
      const std::vector<RunNote> notes = m_db.notes(run.id);
      const double stepS = notes.empty() ? 0.0 : stepSeconds(run);
      for (const RunNote& n : notes) {
        CsvWriter& w = runKey(notesOut.row(), run);
        text(w, run.info.condition);
        integerOr(w, n.step, -1);
        number(w, n.step >= 0 ? static_cast<double>(n.step) * stepS : std::nan(""));
        text(w, n.createdUtc);
        text(w, n.note);
        notesOut.endRow();
      }
      for (const RunCalibration& c : m_db.calibrationRows(run.id)) {
        CsvWriter& w = runKey(calibrationsOut.row(), run);
        text(w, run.info.condition);
        text(w, c.createdUtc);
        text(w, oneLine(c.calibrationJson));
        calibrationsOut.endRow();
      }
      runRow(runsOut, run, static_cast<std::int64_t>(steps.size()));
      if (!steps.empty()) summaryRow(summaryOut, run, steps, rewards, punishments);
      if (progress)
        progress(0.1 + 0.9 * static_cast<double>(i + 1) / static_cast<double>(all.size()));
    }

    m_summary.steps = stepsOut.rows();
    m_summary.presses = pressesOut.rows();
    m_summary.runs = runsOut.rows();
    m_summary.runsWithSteps = summaryOut.rows();
    commit(stepsOut, "steps.csv");
    commit(pressesOut, "presses.csv");
    m_summary.notes = notesOut.rows();
    commit(notesOut, "notes.csv");
    m_summary.calibrations = calibrationsOut.rows();
    commit(calibrationsOut, "calibrations.csv");
    if (emgOut) {
      m_summary.emgSamples = emgOut->rows();
      commit(*emgOut, "emg.csv");
    }
    commit(summaryOut, "summary.csv");
    commit(runsOut, "runs.csv");
  }

  ExportSummary summary() const { return m_summary; }

 private:
  const std::string& studyName(std::int64_t id) const {
    static const std::string none;
    const auto it = m_studyNames.find(id);
    return it == m_studyNames.end() ? none : it->second;
  }

  // run_id and participant, the first two columns of every per-run file
  static CsvWriter& runKey(CsvWriter& w, const RunRow& run) {
    w.field(static_cast<long long>(run.id));
    text(w, run.participantCode);
    return w;
  }

  void runRow(CsvFileOut& out, const RunRow& run, std::int64_t stepsLogged) {
    const RunInfo& info = run.info;
    CsvWriter& w = out.row();
    w.field(static_cast<long long>(run.id));
    text(w, studyName(info.studyId));
    text(w, run.participantCode);
    text(w, runKindName(info.kind));
    text(w, info.condition);
    integerOr(w, info.orderPosition, -1);
    unsignedInteger(w, info.seed);
    text(w, runStatusName(run.status));
    text(w, run.statusReason);
    text(w, run.startedUtc);
    text(w, run.endedUtc);
    w.field(static_cast<long long>(info.stepsPlanned));
    w.field(static_cast<long long>(stepsLogged));  // the rows of steps.csv, read just now
    text(w, info.arm);
    text(w, info.emgSource);
    text(w, info.feedbackSource);
    text(w, info.deviceFirmware);
    integerOr(w, info.deviceBatteryPercent, -1);
    integerOr(w, info.parametersVersion, 0);
    text(w, info.softwareVersion);
    out.endRow();
  }

  void summaryRow(CsvFileOut& out, const RunRow& run, const std::vector<StepRecord>& steps,
                  int rewards, int punishments) {
    const Parameters params = runParameters(m_db, run);
    const RunMetrics m = computeMetrics(steps, params);
    const auto tail = std::min<std::int64_t>(static_cast<std::int64_t>(steps.size()),
                                             std::max(params.maeTailSteps, 0));
    CsvWriter& w = runKey(out.row(), run);
    text(w, run.info.condition);
    integerOr(w, run.info.orderPosition, -1);
    text(w, runKindName(run.info.kind));
    text(w, runStatusName(run.status));
    w.field(static_cast<long long>(steps.size()));
    number(w, m.mae);
    w.field(static_cast<long long>(tail));
    number(w, m.maeFirst1000);
    number(w, m.emgError);
    w.field(m.feedbackCount);
    w.field(rewards);
    w.field(punishments);
    // presses the feedback budget refused: never applied, so counted from the steps
    long long refused = 0;
    for (const StepRecord& r : steps) refused += r.refusedCount;
    w.field(refused);
    integerOr(w, m.convergenceStep, -1);
    out.endRow();
  }

  void commit(CsvFileOut& out, const std::string& name) {
    out.commit();
    m_summary.files.push_back(name);
  }

  const StudyDatabase& m_db;
  std::int64_t m_studyId;
  fs::path m_outDir;
  std::map<std::int64_t, std::string> m_studyNames;
  ExportSummary m_summary;
};

}  // namespace

const std::vector<std::string>& exportFileNames() {
  static const std::vector<std::string> names = {
      "studies.csv", "study_parameters.csv", "participants.csv", "steps.csv",   "presses.csv",
      "notes.csv",   "calibrations.csv",     "emg.csv",          "summary.csv", "runs.csv"};
  return names;
}

void checkExportDir(const fs::path& outDir, bool force) {
  if (outDir.empty()) throw ExportError("no output folder given");
  std::error_code ec;
  const fs::file_status status = fs::status(outDir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) throw ExportError(outDir.string() + " exists and is not a folder");
  if (!force && !fs::is_empty(outDir, ec))
    throw ExportError(outDir.string() +
                      " already exists and is not empty; choose another folder or pass --force");
}

ExportSummary exportStudy(const StudyDatabase& db, std::int64_t studyId, const fs::path& outDir,
                          bool force, const std::function<void(double)>& progress) {
  checkExportDir(outDir, force);
  if (progress) progress(0.0);
  // read what is exported before touching the folder: a missing study fails here
  const std::vector<StudyRow> studies =
      studyId > 0 ? std::vector<StudyRow>{db.study(studyId)} : db.studies();
  clearExportFiles(outDir);

  Exporter exporter(db, studyId, outDir);
  exporter.studies(studies);
  exporter.participants(studies);
  if (progress) progress(0.1);
  exporter.runs(progress);
  if (progress) progress(1.0);
  return exporter.summary();
}

}  // namespace acrl::store
