#include "core/store/study_database.h"

#include <stdlib.h>
#include <unistd.h>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>

#include "core/io/json.h"
#include "core/random/rng.h"
#include "core/store/database_lock.h"
#include "core/store/schema.h"
#include "core/store/sqlite_connection.h"
#include "core/study/parameters.h"
#include "core/study/participant_code.h"
#include "core/study/randomizer.h"

namespace acrl::store {

using detail::q;
using detail::Statement;
using detail::textOf;
using detail::Transaction;

std::string utcNow() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

namespace {

// Throws StoreError unless the SQLite file `path` (it has content) is a study database this
// build reads; an SQLite file without tables passes where `mayBeNew` (it is filled as a new one).
void checkIsStudyFile(const std::string& path, bool mayBeNew) {
  const detail::SqliteIdentity id = detail::inspectSqlite(path);
  const std::string notOurs = path + ": an SQLite file, but not a study database";
  const std::string unchanged = "; it was left unchanged";
  const bool consent = id.applicationId == kConsentApplicationId ||
                       (id.applicationId == 0 && id.tables == std::set<std::string>{"consents"});
  if (consent) throw StoreError(notOurs + " (it is a consent store)" + unchanged);
  if (id.applicationId == 0 && id.tables.empty() && id.userVersion == 0) {
    if (mayBeNew) return;
    throw StoreError(notOurs + " (it has no tables)" + unchanged);
  }
  if (id.applicationId != kStudyApplicationId) {
    // written before study databases carried an application_id: known by their tables
    const bool legacy = id.applicationId == 0 && id.userVersion >= 1 && id.tables.count("runs") &&
                        std::includes(studyTables().begin(), studyTables().end(), id.tables.begin(),
                                      id.tables.end());
    if (!legacy) throw StoreError(notOurs + " (" + detail::describeIdentity(id) + ")" + unchanged);
  }
  if (id.userVersion > latestSchemaVersion())
    throw StoreError(path + ": written by a newer version of the application (schema " +
                     std::to_string(id.userVersion) + ", this build knows up to " +
                     std::to_string(latestSchemaVersion()) + ")" + unchanged);
}

void checkWritable(const std::string& path) {
  const QByteArray file = QFile::encodeName(q(path));
  const QByteArray folder = QFile::encodeName(QFileInfo(q(path)).absolutePath());
  // SQLite needs the folder too, for the -wal and -shm files beside the database
  if (::access(file.constData(), W_OK) != 0 || ::access(folder.constData(), W_OK) != 0)
    throw ReadOnlyStoreError(path + " is read-only: open it for review, or copy it");
}

}  // namespace

StudyDatabase::StudyDatabase(const std::string& path, OpenFor mode)
    : m_path(path), m_readOnly(mode == OpenFor::kReading) {
  if (m_readOnly) {
    openForReading();
    return;
  }
  // refused before anything is made or written, the lock file included
  if (detail::hasContent(path)) checkIsStudyFile(path, true);
  m_lock = std::make_unique<DatabaseLock>(path);
  if (detail::hasContent(path)) {
    checkIsStudyFile(path, true);  // another process may have made it meanwhile
    checkWritable(path);
  } else {
    detail::createPrivateFile(path);
  }
  m_connection = detail::openSqlite(path, "acrl-study");
  try {
    migrate();
  } catch (...) {
    detail::closeSqlite(m_connection);
    throw;
  }
}

void StudyDatabase::openForReading() {
  checkStudyDatabaseFile(m_path);
  m_connection = detail::openSqliteReadOnly(m_path, "acrl-read");
  try {
    m_fileSchema = connectionSchemaVersion();
    if (m_fileSchema == latestSchemaVersion()) return;
    // one that only lacks columns is read as it is, and read at once: a copy of a large study
    // takes seconds
    const std::vector<std::string> inPlace = readInPlaceAsLatest(m_fileSchema);
    for (const std::string& sql : inPlace) exec(sql);
    if (!inPlace.empty()) return;
    // never migrated in place: an older file is read from a migrated copy of its own, made
    // through the read-only connection (VACUUM INTO), readable by its owner only
    QByteArray name = QFile::encodeName(QDir::tempPath() + "/acrl-read-XXXXXX.sqlite");
    const int fd = ::mkstemps(name.data(), 7);
    if (fd < 0) throw StoreError(m_path + ": cannot make a temporary copy to read it");
    ::close(fd);
    m_copy = QFile::decodeName(name).toStdString();
    QString into = QString::fromStdString(m_copy);
    exec("VACUUM INTO '" + into.replace("'", "''").toStdString() + "'");
    detail::closeSqlite(m_connection);
    m_connection = detail::openSqlite(m_copy, "acrl-copy");
    migrate();
    detail::closeSqlite(m_connection);
    m_connection = detail::openSqliteReadOnly(m_copy, "acrl-read");
  } catch (...) {
    detail::closeSqlite(m_connection);
    for (const char* suffix : {"", "-wal", "-shm"}) QFile::remove(q(m_copy + suffix));
    throw;
  }
}

StudyDatabase::~StudyDatabase() {
  detail::closeSqlite(m_connection);
  if (!m_copy.empty())
    for (const char* suffix : {"", "-wal", "-shm"}) QFile::remove(q(m_copy + suffix));
}

void StudyDatabase::exec(const std::string& sql) const {
  detail::execSql(m_connection, m_path, sql);
}

int StudyDatabase::schemaVersion() const {
  return m_fileSchema >= 0 ? m_fileSchema : connectionSchemaVersion();
}

int StudyDatabase::connectionSchemaVersion() const {
  QSqlQuery query(detail::database(m_connection));
  if (!query.exec("PRAGMA user_version") || !query.next())
    throw StoreError(m_path +
                     ": cannot read the schema version: " + query.lastError().text().toStdString());
  return query.value(0).toInt();
}

void StudyDatabase::backUpBeforeMigrating(int version) {
  // the file as this version of the schema left it, beside it, before anything changes: fold
  // the write-ahead log into the file first, so that the copy is whole
  exec("PRAGMA wal_checkpoint(TRUNCATE)");
  const QString backup = q(m_path) + QString(".schema%1.bak").arg(version);
  if (QFile::exists(backup)) return;  // an earlier attempt's copy is the older one: keep it
  if (!QFile::copy(q(m_path), backup))
    throw StoreError(m_path + ": cannot keep a copy of the file before upgrading it (" +
                     backup.toStdString() + "); nothing was changed");
}

void StudyDatabase::migrate() {
  const int current = connectionSchemaVersion();
  if (current > latestSchemaVersion())
    throw StoreError(m_path + ": written by a newer version of the application (schema " +
                     std::to_string(current) + ", this build knows up to " +
                     std::to_string(latestSchemaVersion()) + ")");
  const std::string ownId = "PRAGMA application_id = " + std::to_string(kStudyApplicationId);
  if (current == latestSchemaVersion()) {
    // a file from before the application_id: it says whose it is from now on
    QSqlQuery id(detail::database(m_connection));
    if (!id.exec("PRAGMA application_id") || !id.next() ||
        id.value(0).toLongLong() != kStudyApplicationId)
      exec(ownId);
    return;
  }
  if (current > 0 && m_copy.empty()) backUpBeforeMigrating(current);
  // a migration may rebuild a table that others reference: foreign keys are off while the
  // migrations run (SQLite ignores the pragma inside a transaction), and checked afterwards
  exec("PRAGMA foreign_keys = OFF");
  for (const Migration& m : migrations()) {
    if (m.version <= current) continue;
    Transaction tx(detail::database(m_connection), m_path);
    for (const std::string& sql : m.statements) exec(sql);
    exec("PRAGMA user_version = " + std::to_string(m.version));
    exec(ownId);
    tx.commit();
  }
  exec("PRAGMA foreign_keys = ON");
  QSqlQuery check(detail::database(m_connection));
  if (!check.exec("PRAGMA foreign_key_check") || check.next())
    throw StoreError(m_path + ": the migrated database has rows that reference missing ones");
}

int StudyDatabase::markInterruptedRuns() {
  QSqlDatabase db = detail::database(m_connection);
  Statement s(db, m_path,
              "UPDATE runs SET status = 'interrupted', status_reason = "
              "'the application ended during the run' WHERE status = 'running'");
  s.run();
  return s.query().numRowsAffected();
}

namespace {

QVariant idOrNull(std::int64_t id) {
  return id > 0 ? QVariant::fromValue<qlonglong>(id) : QVariant();
}
QVariant intOrNull(int v, int none) { return v == none ? QVariant() : QVariant(v); }
QVariant textOrNull(const std::string& t) { return t.empty() ? QVariant() : QVariant(q(t)); }

}  // namespace

std::int64_t StudyDatabase::createRun(const RunInfo& info) {
  QSqlDatabase db = detail::database(m_connection);
  Statement s(db, m_path,
              "INSERT INTO runs (study_id, participant_id, order_position, kind, condition, seed, "
              "parameters, parameters_version, software_version, arm, emg_source, feedback_source, "
              "device_firmware, device_battery_percent, steps_planned, started_utc, status) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'running')");
  s.bind(idOrNull(info.studyId))
      .bind(idOrNull(info.participantId))
      .bind(intOrNull(info.orderPosition, -1));
  s.bind(q(runKindName(info.kind)))
      .bind(q(info.condition))
      .bind(QVariant::fromValue<qulonglong>(info.seed));
  s.bind(q(info.parametersJson)).bind(intOrNull(info.parametersVersion, 0));
  s.bind(q(info.softwareVersion))
      .bind(q(info.arm))
      .bind(q(info.emgSource))
      .bind(q(info.feedbackSource));
  s.bind(textOrNull(info.deviceFirmware)).bind(intOrNull(info.deviceBatteryPercent, -1));
  s.bind(QVariant::fromValue<qlonglong>(info.stepsPlanned)).bind(q(utcNow()));
  s.run();
  return s.query().lastInsertId().toLongLong();
}

namespace {

// Inserts one row per item of `items` through one prepared statement, each row's values bound
// by `bind` after the run's id.
template <typename T, typename Bind>
void insertEach(const QSqlDatabase& db, const std::string& path, std::int64_t runId,
                const QString& sql, const std::vector<T>& items, Bind bind) {
  if (items.empty()) return;
  Statement s(db, path, sql);
  for (const T& item : items) {
    s.bind(QVariant::fromValue<qlonglong>(runId));
    bind(s, item);
    s.run();
  }
}

QVariant integer(std::int64_t v) { return QVariant::fromValue<qlonglong>(v); }

}  // namespace

void StudyDatabase::append(std::int64_t runId, const std::vector<StepRecord>& steps,
                           const std::vector<PressEvent>& presses, const std::vector<EmgRow>& emg,
                           const std::vector<RunNote>& notes) {
  if (steps.empty() && presses.empty() && emg.empty() && notes.empty()) return;
  QSqlDatabase db = detail::database(m_connection);
  Transaction tx(db, m_path);
  QString stepsSql = "INSERT INTO steps (run_id";
  for (const std::string& c : stepRecordColumns()) stepsSql += ", " + q(c);
  stepsSql += ") VALUES (?" + QString(", ?").repeated(static_cast<int>(kStepRecordFields)) + ")";
  insertEach(db, m_path, runId, stepsSql, steps, [](Statement& s, const StepRecord& r) {
    const auto values = stepRecordValues(r);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string& column = stepRecordColumns()[i];
      s.bind(isIntegerStepColumn(column) ? integer(static_cast<std::int64_t>(values[i]))
                                         : QVariant(values[i]));
    }
  });
  insertEach(db, m_path, runId,
             "INSERT INTO presses (run_id, press_time_s, value, applied_step, applied_time_s, "
             "simulated) VALUES (?, ?, ?, ?, ?, ?)",
             presses, [](Statement& s, const PressEvent& p) {
               s.bind(p.pressTimeS).bind(p.value).bind(integer(p.appliedStep));
               s.bind(p.appliedTimeS).bind(p.simulated ? 1 : 0);
             });
  insertEach(db, m_path, runId,
             "INSERT INTO emg_samples (run_id, sample_index, ch0, ch1, ch2, ch3, ch4, ch5, ch6, "
             "ch7) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
             emg, [](Statement& s, const EmgRow& e) {
               s.bind(integer(e.sampleIndex));
               for (std::int8_t v : e.channels) s.bind(static_cast<int>(v));
             });
  const std::string now = notes.empty() ? std::string() : utcNow();
  insertEach(db, m_path, runId,
             "INSERT INTO run_notes (run_id, created_utc, note, step) VALUES (?, ?, ?, ?)", notes,
             [&now](Statement& s, const RunNote& n) {
               s.bind(q(n.createdUtc.empty() ? now : n.createdUtc)).bind(q(n.note));
               s.bind(n.step >= 0 ? integer(n.step) : QVariant());
             });
  tx.commit();
}

void StudyDatabase::addCalibration(std::int64_t runId, const std::string& calibrationJson) {
  Statement s(detail::database(m_connection), m_path,
              "INSERT INTO calibrations (run_id, created_utc, calibration) VALUES (?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(runId)).bind(q(utcNow())).bind(q(calibrationJson));
  s.run();
}

void StudyDatabase::addNote(std::int64_t runId, const std::string& note, std::int64_t step) {
  Statement s(detail::database(m_connection), m_path,
              "INSERT INTO run_notes (run_id, created_utc, note, step) VALUES (?, ?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(runId)).bind(q(utcNow())).bind(q(note));
  s.bind(step >= 0 ? QVariant::fromValue<qlonglong>(step) : QVariant());
  s.run();
}

std::vector<RunNote> StudyDatabase::notes(std::int64_t runId) const {
  QSqlQuery query(detail::database(m_connection));
  query.prepare("SELECT created_utc, step, note FROM run_notes WHERE run_id = ? ORDER BY id");
  query.addBindValue(QVariant::fromValue<qlonglong>(runId));
  if (!query.exec())
    throw StoreError(m_path + ": cannot read the notes of run " + std::to_string(runId) + ": " +
                     query.lastError().text().toStdString());
  std::vector<RunNote> out;
  while (query.next()) {
    const QVariant step = query.value("step");
    out.push_back({textOf(query, "created_utc"), step.isNull() ? -1 : step.toLongLong(),
                   textOf(query, "note")});
  }
  return out;
}

void StudyDatabase::finishRun(std::int64_t runId, RunStatus status, const std::string& reason,
                              std::optional<StoredMetrics> metrics) {
  if (status != RunStatus::kComplete && status != RunStatus::kAborted &&
      status != RunStatus::kDiverged)
    throw StoreError(m_path + ": a run ends complete, aborted or diverged, not " +
                     runStatusName(status));
  if (!metrics) metrics = computeRunMetrics(runId);
  QSqlDatabase db = detail::database(m_connection);
  Transaction tx(db, m_path);
  Statement s(db, m_path,
              "UPDATE runs SET status = ?, status_reason = ?, ended_utc = ?, steps_logged = "
              "(SELECT COUNT(*) FROM steps WHERE run_id = ?) WHERE id = ?");
  s.bind(q(runStatusName(status))).bind(textOrNull(reason)).bind(q(utcNow()));
  s.bind(QVariant::fromValue<qlonglong>(runId)).bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  if (metrics) setRunMetrics(runId, *metrics);
  tx.commit();
}

Parameters runParameters(const RunInfo& info) {
  try {
    return Parameters::fromJson(parseJson(info.parametersJson));
  } catch (const std::exception&) {
    return Parameters{};  // a run outside a study, or an unreadable record: the defaults
  }
}

std::optional<StoredMetrics> StudyDatabase::computeRunMetrics(std::int64_t runId) const {
  const std::vector<StepRecord> records = steps(runId);
  if (records.empty()) return std::nullopt;
  return StoredMetrics::of(computeMetrics(records, runParameters(run(runId).info)));
}

void StudyDatabase::setRunMetrics(std::int64_t runId, const StoredMetrics& m) {
  Statement s(detail::database(m_connection), m_path,
              "UPDATE runs SET mae_rad = ?, emg_error = ?, feedback_count = ?, convergence_step = "
              "? WHERE id = ?");
  s.bind(m.mae).bind(m.emgError).bind(m.feedbackCount);
  s.bind(QVariant::fromValue<qlonglong>(m.convergenceStep))
      .bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
}

std::vector<RunRow> StudyDatabase::runs(std::int64_t studyId, StepCounts counts) const {
  return selectRuns(studyId > 0 ? "r.study_id" : "", studyId, counts);
}

std::int64_t StudyDatabase::stepCount(std::int64_t runId) const {
  Statement s(detail::database(m_connection), m_path,
              "SELECT COUNT(*) FROM steps WHERE run_id = ?");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  return s.query().next() ? s.query().value(0).toLongLong() : 0;
}

RunRow StudyDatabase::run(std::int64_t runId) const {
  const std::vector<RunRow> found = selectRuns("r.id", runId);
  if (found.empty()) throw StoreError(m_path + ": no run " + std::to_string(runId));
  return found.front();
}

namespace {

RunRow runFrom(const detail::Row& r, const std::string& path) {
  RunRow row;
  row.id = r.value("id").toLongLong();
  RunInfo& info = row.info;
  info.condition = r.text("condition");
  info.seed = r.value("seed").toULongLong();
  info.parametersJson = r.text("parameters");
  info.softwareVersion = r.text("software_version");
  info.arm = r.text("arm");
  info.emgSource = r.text("emg_source");
  info.feedbackSource = r.text("feedback_source");
  info.deviceFirmware = r.text("device_firmware");
  const QVariant battery = r.value("device_battery_percent");
  info.deviceBatteryPercent = battery.isNull() ? -1 : battery.toInt();
  info.stepsPlanned = r.value("steps_planned").toLongLong();
  info.studyId = r.value("study_id").toLongLong();
  info.participantId = r.value("participant_id").toLongLong();
  const QVariant position = r.value("order_position");
  info.orderPosition = position.isNull() ? -1 : position.toInt();
  info.parametersVersion = r.value("parameters_version").toInt();
  const std::string kind = r.text("kind"), status = r.text("status");
  // the schema's CHECKs allow no other names
  const auto bad = [&](const std::string& what) {
    return StoreError(path + ": run " + std::to_string(row.id) + " has " + what);
  };
  info.kind = runKindFromName(kind).value_or(RunKind::kSession);
  if (!runKindFromName(kind)) throw bad("the unknown kind '" + kind + "'");
  row.status = runStatusFromName(status).value_or(RunStatus::kPlanned);
  if (!runStatusFromName(status)) throw bad("the unknown status '" + status + "'");
  row.startedUtc = r.text("started_utc");
  row.endedUtc = r.text("ended_utc");
  row.statusReason = r.text("status_reason");
  const QVariant steps = r.value("steps");
  row.stepsLogged = steps.isNull() ? -1 : steps.toLongLong();
  row.participantCode = r.text("code");
  if (!r.value("mae_rad").isNull())
    row.metrics =
        StoredMetrics{r.value("mae_rad").toDouble(), r.value("emg_error").toDouble(),
                      r.value("feedback_count").toInt(), r.value("convergence_step").toLongLong()};
  return row;
}

}  // namespace

std::vector<RunRow> StudyDatabase::selectRuns(const char* column, std::int64_t value,
                                              StepCounts counts) const {
  const bool filtered = column[0] != '\0';
  // the steps are counted only for a run that ended without its count (live, interrupted, or
  // ended before schema 4): counting every run's steps takes half a second on a large study
  Statement s(detail::database(m_connection), m_path,
              QString(counts == StepCounts::kStored
                          ? "SELECT r.*, r.steps_logged AS steps, "
                          : "SELECT r.*, COALESCE(r.steps_logged, (SELECT COUNT(*) FROM steps "
                            "WHERE steps.run_id = r.id)) AS steps, ") +
                  "p.code FROM runs r LEFT JOIN participants p ON p.id = r.participant_id " +
                  (filtered ? QString("WHERE %1 = ? ").arg(column) : QString()) + "ORDER BY r.id");
  if (filtered) s.bind(QVariant::fromValue<qlonglong>(value));
  s.run();
  std::vector<RunRow> out;
  const detail::Row row(s.query());
  while (s.query().next()) out.push_back(runFrom(row, m_path));
  return out;
}

// ---- studies and participants ----

std::int64_t StudyDatabase::createStudy(const std::string& name, std::uint64_t seed,
                                        const std::string& parametersJson,
                                        const std::string& consentForm) {
  QSqlDatabase db = detail::database(m_connection);
  Transaction tx(db, m_path);
  Statement s(db, m_path,
              "INSERT INTO studies (name, seed, consent_form, created_utc) VALUES (?, ?, ?, ?)");
  s.bind(q(name))
      .bind(QVariant::fromValue<qulonglong>(seed))
      .bind(q(consentForm))
      .bind(q(utcNow()));
  s.run();
  const std::int64_t id = s.query().lastInsertId().toLongLong();
  Statement p(db, m_path,
              "INSERT INTO study_parameters (study_id, version, parameters, created_utc) VALUES "
              "(?, 1, ?, ?)");
  p.bind(QVariant::fromValue<qlonglong>(id)).bind(q(parametersJson)).bind(q(utcNow()));
  p.run();
  tx.commit();
  return id;
}

std::vector<StudyRow> StudyDatabase::studies() const {
  Statement s(
      detail::database(m_connection), m_path,
      "SELECT s.id, s.name, s.seed, s.consent_form, s.created_utc, s.locked_utc, p.version, "
      "p.parameters FROM studies s JOIN study_parameters p ON p.study_id = s.id AND p.version = "
      "(SELECT MAX(version) FROM study_parameters WHERE study_id = s.id) ORDER BY s.id");
  s.run();
  std::vector<StudyRow> out;
  QSqlQuery& r = s.query();
  while (r.next()) {
    out.push_back({r.value("id").toLongLong(), textOf(r, "name"), r.value("seed").toULongLong(),
                   textOf(r, "consent_form"), textOf(r, "created_utc"), textOf(r, "locked_utc"),
                   r.value("version").toInt(), textOf(r, "parameters")});
  }
  return out;
}

StudyRow StudyDatabase::study(std::int64_t studyId) const {
  for (StudyRow& row : studies())
    if (row.id == studyId) return row;
  throw StoreError(m_path + ": no study " + std::to_string(studyId));
}

int StudyDatabase::setStudyParameters(std::int64_t studyId, const std::string& parametersJson) {
  const StudyRow current = study(studyId);
  if (current.parametersJson == parametersJson) return current.parametersVersion;
  QSqlDatabase db = detail::database(m_connection);
  if (current.lockedUtc.empty()) {
    Statement s(db, m_path,
                "UPDATE study_parameters SET parameters = ?, created_utc = ? WHERE study_id = ? "
                "AND version = ?");
    s.bind(q(parametersJson)).bind(q(utcNow())).bind(QVariant::fromValue<qlonglong>(studyId));
    s.bind(current.parametersVersion);
    s.run();
    return current.parametersVersion;
  }
  Statement s(db, m_path,
              "INSERT INTO study_parameters (study_id, version, parameters, created_utc) VALUES "
              "(?, ?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(studyId)).bind(current.parametersVersion + 1);
  s.bind(q(parametersJson)).bind(q(utcNow()));
  s.run();
  return current.parametersVersion + 1;
}

namespace {

ParticipantRow participantFrom(const QSqlQuery& r) {
  return {r.value("id").toLongLong(),
          r.value("study_id").toLongLong(),
          textOf(r, "code"),
          r.value("enrol_index").toLongLong(),
          r.value("condition_order").toInt(),
          textOf(r, "note"),
          textOf(r, "comments"),
          textOf(r, "status"),
          textOf(r, "enrolled_utc")};
}

constexpr const char* kParticipantColumns =
    "SELECT id, study_id, code, enrol_index, condition_order, note, comments, status, enrolled_utc "
    "FROM participants ";

// The seed of one run of a study: from the study seed, the participant and the position,
// kept below 2^53 so that CSV readers hold it exactly.
std::uint64_t runSeed(std::uint64_t studySeed, std::int64_t enrolIndex, int position) {
  return mixSeed(studySeed, static_cast<std::uint64_t>(enrolIndex) * 8 +
                                static_cast<std::uint64_t>(position) + 1) >>
         11;
}

}  // namespace

std::vector<ParticipantRow> StudyDatabase::participants(std::int64_t studyId) const {
  Statement s(detail::database(m_connection), m_path,
              QString(kParticipantColumns) + "WHERE study_id = ? ORDER BY enrol_index");
  s.bind(QVariant::fromValue<qlonglong>(studyId));
  s.run();
  std::vector<ParticipantRow> out;
  while (s.query().next()) out.push_back(participantFrom(s.query()));
  return out;
}

ParticipantRow StudyDatabase::participant(std::int64_t participantId) const {
  Statement s(detail::database(m_connection), m_path,
              QString(kParticipantColumns) + "WHERE id = ?");
  s.bind(QVariant::fromValue<qlonglong>(participantId));
  s.run();
  if (!s.query().next())
    throw StoreError(m_path + ": no participant " + std::to_string(participantId));
  return participantFrom(s.query());
}

ParticipantRow StudyDatabase::enrolParticipant(std::int64_t studyId, const std::string& note) {
  const StudyRow st = study(studyId);
  const std::vector<ParticipantRow> existing = participants(studyId);
  // the randomizer's counts: every order in use, aborted and withdrawn slots given back
  ConditionRandomizer randomizer(st.seed);
  std::array<std::int64_t, 6> usage{};
  std::set<std::string> codes;
  for (const ParticipantRow& p : existing) {
    if (p.status != "aborted" && p.status != "withdrawn")
      ++usage[static_cast<std::size_t>(p.conditionOrder)];
  }
  {
    Statement all(detail::database(m_connection), m_path, "SELECT code FROM participants");
    all.run();
    while (all.query().next()) codes.insert(textOf(all.query(), "code"));
  }
  randomizer.setUsage(usage);
  ParticipantRow row;
  row.studyId = studyId;
  row.enrolIndex = static_cast<std::int64_t>(existing.size());
  row.conditionOrder = randomizer.assign(row.enrolIndex);
  for (int attempt = 0; row.code.empty() || codes.count(row.code); ++attempt)
    row.code = participantCode(st.seed, row.enrolIndex, attempt);
  row.note = note;
  row.status = "enrolled";
  row.enrolledUtc = utcNow();

  QSqlDatabase db = detail::database(m_connection);
  Transaction tx(db, m_path);
  Statement s(
      db, m_path,
      "INSERT INTO participants (study_id, code, enrol_index, condition_order, note, status, "
      "enrolled_utc) VALUES (?, ?, ?, ?, ?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(studyId))
      .bind(q(row.code))
      .bind(QVariant::fromValue<qlonglong>(row.enrolIndex));
  s.bind(row.conditionOrder).bind(textOrNull(note)).bind(q(row.status)).bind(q(row.enrolledUtc));
  s.run();
  row.id = s.query().lastInsertId().toLongLong();
  const Parameters params = Parameters::fromJson(parseJson(st.parametersJson));
  Statement planned(
      db, m_path,
      "INSERT INTO runs (study_id, participant_id, order_position, kind, condition, seed, "
      "parameters, parameters_version, software_version, arm, emg_source, feedback_source, "
      "steps_planned, status) VALUES (?, ?, ?, 'session', ?, ?, ?, ?, '', ?, '', '', ?, "
      "'planned')");
  for (int position = 0; position < 3; ++position) {
    planned.bind(QVariant::fromValue<qlonglong>(studyId))
        .bind(QVariant::fromValue<qlonglong>(row.id))
        .bind(position);
    planned.bind(conditionOrders()[static_cast<std::size_t>(row.conditionOrder)]
                                  [static_cast<std::size_t>(position)]);
    planned.bind(QVariant::fromValue<qulonglong>(runSeed(st.seed, row.enrolIndex, position)));
    planned.bind(q(st.parametersJson)).bind(st.parametersVersion).bind(q(params.arm));
    planned.bind(QVariant::fromValue<qlonglong>(params.steps));
    planned.run();
  }
  tx.commit();
  return row;
}

void StudyDatabase::setParticipantStatus(std::int64_t participantId, const std::string& status) {
  Statement s(detail::database(m_connection), m_path,
              "UPDATE participants SET status = ? WHERE id = ?");
  s.bind(q(status)).bind(QVariant::fromValue<qlonglong>(participantId));
  s.run();
}

void StudyDatabase::setParticipantComments(std::int64_t participantId,
                                           const std::string& comments) {
  Statement s(detail::database(m_connection), m_path,
              "UPDATE participants SET comments = ? WHERE id = ?");
  s.bind(textOrNull(comments)).bind(QVariant::fromValue<qlonglong>(participantId));
  s.run();
}

int StudyDatabase::nextPosition(std::int64_t participantId) const {
  for (int position = 0; position < 3; ++position) {
    Statement s(detail::database(m_connection), m_path,
                "SELECT COUNT(*) FROM runs WHERE participant_id = ? AND order_position = ? AND "
                "status = 'complete'");
    s.bind(QVariant::fromValue<qlonglong>(participantId)).bind(position);
    s.run();
    if (s.query().next() && s.query().value(0).toLongLong() == 0) return position;
  }
  return -1;
}

std::int64_t StudyDatabase::startParticipantRun(std::int64_t participantId, int position,
                                                RunInfo info) {
  const ParticipantRow p = participant(participantId);
  const StudyRow st = study(p.studyId);
  QSqlDatabase db = detail::database(m_connection);
  Statement find(db, m_path,
                 "SELECT id, condition, seed, status FROM runs WHERE participant_id = ? AND "
                 "order_position = ? "
                 "ORDER BY id DESC LIMIT 1");
  find.bind(QVariant::fromValue<qlonglong>(participantId)).bind(position);
  find.run();
  if (!find.query().next())
    throw StoreError(m_path + ": no run planned at position " + std::to_string(position));
  const std::int64_t lastId = find.query().value("id").toLongLong();
  info.condition = textOf(find.query(), "condition");
  info.seed = find.query().value("seed").toULongLong();
  const bool stillPlanned = textOf(find.query(), "status") == runStatusName(RunStatus::kPlanned);
  info.studyId = p.studyId;
  info.participantId = participantId;
  info.orderPosition = position;
  info.parametersVersion = st.parametersVersion;
  info.parametersJson = st.parametersJson;

  Transaction tx(db, m_path);
  std::int64_t id = 0;
  if (stillPlanned) {
    Statement s(
        db, m_path,
        "UPDATE runs SET status = 'running', started_utc = ?, parameters = ?, parameters_version = "
        "?, "
        "software_version = ?, arm = ?, emg_source = ?, feedback_source = ?, device_firmware = ?, "
        "device_battery_percent = ?, steps_planned = ? WHERE id = ?");
    s.bind(q(utcNow()))
        .bind(q(info.parametersJson))
        .bind(info.parametersVersion)
        .bind(q(info.softwareVersion));
    s.bind(q(info.arm))
        .bind(q(info.emgSource))
        .bind(q(info.feedbackSource))
        .bind(textOrNull(info.deviceFirmware));
    s.bind(intOrNull(info.deviceBatteryPercent, -1))
        .bind(QVariant::fromValue<qlonglong>(info.stepsPlanned));
    s.bind(QVariant::fromValue<qlonglong>(lastId));
    s.run();
    id = lastId;
  } else {
    id = createRun(info);
  }
  if (st.lockedUtc.empty()) {
    Statement lock(db, m_path, "UPDATE studies SET locked_utc = ? WHERE id = ?");
    lock.bind(q(utcNow())).bind(QVariant::fromValue<qlonglong>(p.studyId));
    lock.run();
  }
  if (p.status == "enrolled") {
    Statement active(db, m_path, "UPDATE participants SET status = 'active' WHERE id = ?");
    active.bind(QVariant::fromValue<qlonglong>(participantId));
    active.run();
  }
  tx.commit();
  return id;
}

namespace {

// The copies `path.schemaN.bak` that migrations left beside `path`.
std::vector<std::string> backupsOf(const std::string& path) {
  const QFileInfo file(q(path));
  const QString prefix = file.fileName() + ".schema";
  std::vector<std::string> out;
  for (const QFileInfo& f : QDir(file.absolutePath()).entryInfoList(QDir::Files, QDir::Name)) {
    const QString name = f.fileName();
    if (!name.startsWith(prefix) || !name.endsWith(".bak")) continue;
    bool number = false;
    name.mid(prefix.size(), name.size() - prefix.size() - 4).toInt(&number);
    if (number) out.push_back(f.absoluteFilePath().toStdString());
  }
  return out;
}

// Erases the participant `code`'s runs, with everything that hangs on them, and their notes
// from a migration's copy, then rewrites it whole (VACUUM), so that no page keeps them. A copy
// that cannot be cleaned is removed. Returns what was done, for the experimenter.
std::string eraseFromBackup(const std::string& backup, const std::string& code) {
  std::string why;
  try {
    if (!detail::inspectSqlite(backup).tables.count("participants")) return {};  // schema 1
    const std::string connection = detail::openSqlite(backup, "acrl-backup");
    try {
      const QSqlDatabase db = detail::database(connection);
      const QString runsOf =
          "(SELECT r.id FROM runs r JOIN participants p ON p.id = r.participant_id WHERE "
          "p.code = ?)";
      for (const char* table : {"steps", "presses", "emg_samples", "calibrations", "run_notes"})
        Statement(db, backup, QString("DELETE FROM %1 WHERE run_id IN ").arg(table) + runsOf)
            .bind(q(code))
            .run();
      Statement(db, backup,
                "DELETE FROM runs WHERE participant_id IN (SELECT id FROM participants WHERE "
                "code = ?)")
          .bind(q(code))
          .run();
      Statement(db, backup,
                "UPDATE participants SET status = 'withdrawn', note = NULL, comments = NULL "
                "WHERE code = ?")
          .bind(q(code))
          .run();
      detail::execSql(connection, backup, "PRAGMA journal_mode = DELETE");
      detail::execSql(connection, backup, "VACUUM");
    } catch (...) {
      detail::closeSqlite(connection);
      throw;
    }
    detail::closeSqlite(connection);
    return "The participant's runs were erased from the earlier copy " + backup + " too.";
  } catch (const StoreError& e) {
    why = e.what();
  }
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) QFile::remove(q(backup + suffix));
  return "The earlier copy " + backup + " was removed: it held the participant's runs and " +
         "could not be cleaned (" + why + ").";
}

}  // namespace

std::vector<std::string> StudyDatabase::withdrawParticipant(std::int64_t participantId) {
  const std::string code = participant(participantId).code;
  QSqlDatabase db = detail::database(m_connection);
  {
    Transaction tx(db, m_path);
    // the cascades take the runs' steps, presses, EMG, calibrations and notes with them;
    // secure_delete (set at open) overwrites their content
    Statement runsOf(db, m_path, "DELETE FROM runs WHERE participant_id = ?");
    runsOf.bind(QVariant::fromValue<qlonglong>(participantId));
    runsOf.run();
    Statement mark(
        db, m_path,
        "UPDATE participants SET status = 'withdrawn', note = NULL, comments = NULL WHERE id = ?");
    mark.bind(QVariant::fromValue<qlonglong>(participantId));
    mark.run();
    if (mark.query().numRowsAffected() != 1)
      throw StoreError(m_path + ": no participant " + std::to_string(participantId));
    tx.commit();
  }
  std::vector<std::string> said;
  // the write-ahead log still holds the pages as they were before: fold it in and empty it
  QSqlQuery checkpoint(db);
  if (!checkpoint.exec("PRAGMA wal_checkpoint(TRUNCATE)") || !checkpoint.next() ||
      checkpoint.value(0).toInt() != 0)
    said.push_back(m_path +
                   "-wal could not be emptied now (another connection is reading); "
                   "it is when the database is closed.");
  for (const std::string& backup : backupsOf(m_path)) {
    const std::string done = eraseFromBackup(backup, code);
    if (!done.empty()) said.push_back(done);
  }
  return said;
}

std::vector<StepRecord> StudyDatabase::steps(std::int64_t runId) const {
  QString sql = "SELECT ";
  for (std::size_t i = 0; i < kStepRecordFields; ++i)
    sql += (i ? ", " : "") + q(stepRecordColumns()[i]);
  sql += " FROM steps WHERE run_id = ? ORDER BY step";
  Statement s(detail::database(m_connection), m_path, sql);
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<StepRecord> out;
  const detail::Row row(s.query());
  std::array<int, kStepRecordFields> column{};
  for (std::size_t i = 0; i < kStepRecordFields; ++i)
    column[i] = row.index(stepRecordColumns()[i].c_str());
  while (s.query().next()) {
    std::array<double, kStepRecordFields> values{};
    for (std::size_t i = 0; i < kStepRecordFields; ++i) values[i] = row.value(column[i]).toDouble();
    out.push_back(stepRecordFromValues(values));
  }
  return out;
}

std::vector<PressEvent> StudyDatabase::presses(std::int64_t runId) const {
  Statement s(detail::database(m_connection), m_path,
              "SELECT value, press_time_s, applied_step, simulated, applied_time_s FROM presses "
              "WHERE run_id = ? "
              "ORDER BY id");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<PressEvent> out;
  const detail::Row r(s.query());
  while (s.query().next())
    out.push_back(PressEvent{r.value("value").toDouble(), r.value("press_time_s").toDouble(),
                             r.value("applied_step").toLongLong(),
                             r.value("simulated").toInt() != 0,
                             r.value("applied_time_s").toDouble()});
  return out;
}

std::vector<EmgRow> StudyDatabase::emg(std::int64_t runId) const {
  Statement s(detail::database(m_connection), m_path,
              "SELECT sample_index, ch0, ch1, ch2, ch3, ch4, ch5, ch6, ch7 FROM emg_samples "
              "WHERE run_id = ? ORDER BY sample_index");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<EmgRow> out;
  const detail::Row r(s.query());
  const int sample = r.index("sample_index");
  std::array<int, 8> channel{};
  for (int c = 0; c < 8; ++c) channel[c] = r.index(("ch" + std::to_string(c)).c_str());
  while (s.query().next()) {
    EmgRow row;
    row.sampleIndex = r.value(sample).toLongLong();
    for (int c = 0; c < 8; ++c)
      row.channels[c] = static_cast<std::int8_t>(r.value(channel[c]).toInt());
    out.push_back(row);
  }
  return out;
}

std::vector<std::string> StudyDatabase::calibrations(std::int64_t runId) const {
  Statement s(detail::database(m_connection), m_path,
              "SELECT calibration FROM calibrations WHERE run_id = ? ORDER BY id");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<std::string> out;
  while (s.query().next()) out.push_back(textOf(s.query(), "calibration"));
  return out;
}

std::vector<RunCalibration> StudyDatabase::calibrationRows(std::int64_t runId) const {
  Statement s(detail::database(m_connection), m_path,
              "SELECT created_utc, calibration FROM calibrations WHERE run_id = ? ORDER BY id");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<RunCalibration> out;
  while (s.query().next())
    out.push_back({textOf(s.query(), "created_utc"), textOf(s.query(), "calibration")});
  return out;
}

void checkStudyDatabaseFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw StoreError(path + ": no such file (it is read as a study database, never created)");
  if (!std::filesystem::is_regular_file(status)) throw StoreError(path + ": not a file");
  if (std::filesystem::file_size(path, ec) == 0)
    throw StoreError(path + ": empty, not a study database");

  checkIsStudyFile(path, false);
}

}  // namespace acrl::store
