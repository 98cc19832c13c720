#include "core/store/study_database.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <atomic>

#include "core/store/schema.h"

namespace acrl::store {
namespace {

std::string connectionName() {
  static std::atomic<int> counter{0};
  return "acrl-study-" + std::to_string(counter++);
}

QString q(const std::string& s) { return QString::fromStdString(s); }

// A prepared statement that throws StoreError, naming the file, on any failure.
class Statement {
 public:
  Statement(const QSqlDatabase& db, const std::string& path, const QString& sql)
      : m_query(db), m_path(path) {
    if (!m_query.prepare(sql)) fail("prepare");
  }
  Statement& bind(const QVariant& value) {
    m_query.addBindValue(value);
    return *this;
  }
  void run() {
    if (!m_query.exec()) fail("write");
  }
  QSqlQuery& query() { return m_query; }

 private:
  [[noreturn]] void fail(const char* what) {
    throw StoreError(m_path + ": cannot " + what + ": " + m_query.lastError().text().toStdString());
  }
  QSqlQuery m_query;
  const std::string& m_path;
};

// Begins a transaction and rolls it back unless commit() is reached.
class Transaction {
 public:
  Transaction(QSqlDatabase db, const std::string& path) : m_db(std::move(db)), m_path(path) {
    if (!m_db.transaction())
      throw StoreError(path +
                       ": cannot begin a transaction: " + m_db.lastError().text().toStdString());
  }
  ~Transaction() {
    if (!m_done) m_db.rollback();
  }
  void commit() {
    if (!m_db.commit())
      throw StoreError(m_path + ": cannot commit: " + m_db.lastError().text().toStdString());
    m_done = true;
  }

 private:
  QSqlDatabase m_db;
  const std::string& m_path;
  bool m_done = false;
};

}  // namespace

std::string utcNow() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

StudyDatabase::StudyDatabase(const std::string& path)
    : m_path(path), m_connection(connectionName()) {
  const QFileInfo file(q(path));
  if (!QDir().mkpath(file.absolutePath()))
    throw StoreError(path + ": cannot create the folder " + file.absolutePath().toStdString());
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", q(m_connection));
    db.setDatabaseName(file.absoluteFilePath());
    db.setConnectOptions("QSQLITE_BUSY_TIMEOUT=5000");
    if (!db.open()) {
      const std::string why = db.lastError().text().toStdString();
      db = QSqlDatabase();
      QSqlDatabase::removeDatabase(q(m_connection));
      throw StoreError(path + ": cannot open: " + why);
    }
  }
  try {
    // a file that is not SQLite fails here, on its first read
    exec("PRAGMA foreign_keys = ON");
    {
      QSqlQuery mode(QSqlDatabase::database(q(m_connection), false));
      if (!mode.exec("PRAGMA journal_mode = WAL") || !mode.next() ||
          mode.value(0).toString().toLower() != "wal")
        throw StoreError(path + ": cannot switch to write-ahead logging (is it a study database?)");
    }
    // WAL + NORMAL: a committed transaction survives the process being killed
    exec("PRAGMA synchronous = NORMAL");
    migrate();
  } catch (...) {
    QSqlDatabase::database(q(m_connection), false).close();
    QSqlDatabase::removeDatabase(q(m_connection));
    throw;
  }
}

StudyDatabase::~StudyDatabase() {
  {
    QSqlDatabase db = QSqlDatabase::database(q(m_connection), false);
    db.close();
  }
  QSqlDatabase::removeDatabase(q(m_connection));
}

void StudyDatabase::exec(const std::string& sql) const {
  QSqlQuery query(QSqlDatabase::database(q(m_connection), false));
  if (!query.exec(q(sql))) throw StoreError(m_path + ": " + query.lastError().text().toStdString());
}

int StudyDatabase::schemaVersion() const {
  QSqlQuery query(QSqlDatabase::database(q(m_connection), false));
  if (!query.exec("PRAGMA user_version") || !query.next())
    throw StoreError(m_path +
                     ": cannot read the schema version: " + query.lastError().text().toStdString());
  return query.value(0).toInt();
}

void StudyDatabase::migrate() {
  const int current = schemaVersion();
  if (current > latestSchemaVersion())
    throw StoreError(m_path + ": written by a newer version of the application (schema " +
                     std::to_string(current) + ", this build knows up to " +
                     std::to_string(latestSchemaVersion()) + ")");
  for (const Migration& m : migrations()) {
    if (m.version <= current) continue;
    Transaction tx(QSqlDatabase::database(q(m_connection), false), m_path);
    for (const std::string& sql : m.statements) exec(sql);
    exec("PRAGMA user_version = " + std::to_string(m.version));
    tx.commit();
  }
}

int StudyDatabase::markInterruptedRuns() {
  QSqlDatabase db = QSqlDatabase::database(q(m_connection), false);
  Statement s(db, m_path,
              "UPDATE runs SET status = 'interrupted', status_reason = "
              "'the application ended during the run' WHERE status = 'running'");
  s.run();
  return s.query().numRowsAffected();
}

std::int64_t StudyDatabase::createRun(const RunInfo& info) {
  QSqlDatabase db = QSqlDatabase::database(q(m_connection), false);
  Statement s(db, m_path,
              "INSERT INTO runs (condition, seed, parameters, software_version, arm, emg_source, "
              "feedback_source, device_firmware, device_battery_percent, steps_planned, "
              "started_utc, status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'running')");
  s.bind(q(info.condition)).bind(QVariant::fromValue<qulonglong>(info.seed));
  s.bind(q(info.parametersJson)).bind(q(info.softwareVersion)).bind(q(info.arm));
  s.bind(q(info.emgSource)).bind(q(info.feedbackSource));
  s.bind(info.deviceFirmware.empty() ? QVariant() : QVariant(q(info.deviceFirmware)));
  s.bind(info.deviceBatteryPercent < 0 ? QVariant() : QVariant(info.deviceBatteryPercent));
  s.bind(QVariant::fromValue<qlonglong>(info.stepsPlanned)).bind(q(utcNow()));
  s.run();
  return s.query().lastInsertId().toLongLong();
}

void StudyDatabase::append(std::int64_t runId, const std::vector<StepRecord>& steps,
                           const std::vector<PressEvent>& presses, const std::vector<EmgRow>& emg) {
  if (steps.empty() && presses.empty() && emg.empty()) return;
  QSqlDatabase db = QSqlDatabase::database(q(m_connection), false);
  Transaction tx(db, m_path);
  if (!steps.empty()) {
    QString sql = "INSERT INTO steps (run_id";
    for (const std::string& c : stepRecordColumns()) sql += ", " + q(c);
    sql += ") VALUES (?" + QString(", ?").repeated(static_cast<int>(kStepRecordFields)) + ")";
    Statement s(db, m_path, sql);
    for (const StepRecord& r : steps) {
      s.bind(QVariant::fromValue<qlonglong>(runId));
      const auto values = stepRecordValues(r);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::string& column = stepRecordColumns()[i];
        if (column == "step" || column == "press_count")
          s.bind(QVariant::fromValue<qlonglong>(static_cast<qlonglong>(values[i])));
        else
          s.bind(values[i]);
      }
      s.run();
    }
  }
  if (!presses.empty()) {
    Statement s(db, m_path,
                "INSERT INTO presses (run_id, press_time_s, value, applied_step, applied_time_s, "
                "simulated) VALUES (?, ?, ?, ?, ?, ?)");
    for (const PressEvent& p : presses) {
      s.bind(QVariant::fromValue<qlonglong>(runId)).bind(p.pressTimeS).bind(p.value);
      s.bind(QVariant::fromValue<qlonglong>(p.appliedStep))
          .bind(p.appliedTimeS)
          .bind(p.simulated ? 1 : 0);
      s.run();
    }
  }
  if (!emg.empty()) {
    Statement s(db, m_path,
                "INSERT INTO emg_samples (run_id, sample_index, ch0, ch1, ch2, ch3, ch4, ch5, ch6, "
                "ch7) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const EmgRow& e : emg) {
      s.bind(QVariant::fromValue<qlonglong>(runId))
          .bind(QVariant::fromValue<qlonglong>(e.sampleIndex));
      for (std::int8_t v : e.channels) s.bind(static_cast<int>(v));
      s.run();
    }
  }
  tx.commit();
}

void StudyDatabase::addCalibration(std::int64_t runId, const std::string& calibrationJson) {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "INSERT INTO calibrations (run_id, created_utc, calibration) VALUES (?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(runId)).bind(q(utcNow())).bind(q(calibrationJson));
  s.run();
}

void StudyDatabase::addNote(std::int64_t runId, const std::string& note) {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "INSERT INTO run_notes (run_id, created_utc, note) VALUES (?, ?, ?)");
  s.bind(QVariant::fromValue<qlonglong>(runId)).bind(q(utcNow())).bind(q(note));
  s.run();
}

void StudyDatabase::finishRun(std::int64_t runId, const std::string& status,
                              const std::string& reason) {
  if (status != "complete" && status != "aborted")
    throw StoreError(m_path + ": a run ends 'complete' or 'aborted', not '" + status + "'");
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "UPDATE runs SET status = ?, status_reason = ?, ended_utc = ? WHERE id = ?");
  s.bind(q(status)).bind(reason.empty() ? QVariant() : QVariant(q(reason))).bind(q(utcNow()));
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
}

std::vector<RunRow> StudyDatabase::runs() const {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "SELECT id, condition, seed, parameters, software_version, arm, emg_source, "
              "feedback_source, device_firmware, device_battery_percent, steps_planned, "
              "started_utc, ended_utc, status, status_reason, "
              "(SELECT COUNT(*) FROM steps WHERE steps.run_id = runs.id) FROM runs ORDER BY id");
  s.run();
  std::vector<RunRow> out;
  QSqlQuery& r = s.query();
  while (r.next()) {
    RunRow row;
    row.id = r.value(0).toLongLong();
    row.info.condition = r.value(1).toString().toStdString();
    row.info.seed = r.value(2).toULongLong();
    row.info.parametersJson = r.value(3).toString().toStdString();
    row.info.softwareVersion = r.value(4).toString().toStdString();
    row.info.arm = r.value(5).toString().toStdString();
    row.info.emgSource = r.value(6).toString().toStdString();
    row.info.feedbackSource = r.value(7).toString().toStdString();
    row.info.deviceFirmware = r.value(8).toString().toStdString();
    row.info.deviceBatteryPercent = r.value(9).isNull() ? -1 : r.value(9).toInt();
    row.info.stepsPlanned = r.value(10).toLongLong();
    row.startedUtc = r.value(11).toString().toStdString();
    row.endedUtc = r.value(12).toString().toStdString();
    row.status = r.value(13).toString().toStdString();
    row.statusReason = r.value(14).toString().toStdString();
    row.stepsLogged = r.value(15).toLongLong();
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<StepRecord> StudyDatabase::steps(std::int64_t runId) const {
  QString sql = "SELECT ";
  for (std::size_t i = 0; i < kStepRecordFields; ++i)
    sql += (i ? ", " : "") + q(stepRecordColumns()[i]);
  sql += " FROM steps WHERE run_id = ? ORDER BY step";
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path, sql);
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<StepRecord> out;
  QSqlQuery& r = s.query();
  while (r.next()) {
    std::array<double, kStepRecordFields> values{};
    for (std::size_t i = 0; i < kStepRecordFields; ++i)
      values[i] = r.value(static_cast<int>(i)).toDouble();
    out.push_back(stepRecordFromValues(values));
  }
  return out;
}

std::vector<PressEvent> StudyDatabase::presses(std::int64_t runId) const {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "SELECT value, press_time_s, applied_step, simulated, applied_time_s FROM presses "
              "WHERE run_id = ? "
              "ORDER BY id");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<PressEvent> out;
  QSqlQuery& r = s.query();
  while (r.next())
    out.push_back(PressEvent{r.value(0).toDouble(), r.value(1).toDouble(), r.value(2).toLongLong(),
                             r.value(3).toInt() != 0, r.value(4).toDouble()});
  return out;
}

std::vector<EmgRow> StudyDatabase::emg(std::int64_t runId) const {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "SELECT sample_index, ch0, ch1, ch2, ch3, ch4, ch5, ch6, ch7 FROM emg_samples "
              "WHERE run_id = ? ORDER BY sample_index");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<EmgRow> out;
  QSqlQuery& r = s.query();
  while (r.next()) {
    EmgRow row;
    row.sampleIndex = r.value(0).toLongLong();
    for (int c = 0; c < 8; ++c) row.channels[c] = static_cast<std::int8_t>(r.value(c + 1).toInt());
    out.push_back(row);
  }
  return out;
}

std::vector<std::string> StudyDatabase::calibrations(std::int64_t runId) const {
  Statement s(QSqlDatabase::database(q(m_connection), false), m_path,
              "SELECT calibration FROM calibrations WHERE run_id = ? ORDER BY id");
  s.bind(QVariant::fromValue<qlonglong>(runId));
  s.run();
  std::vector<std::string> out;
  while (s.query().next()) out.push_back(s.query().value(0).toString().toStdString());
  return out;
}

}  // namespace acrl::store
