#include "core/store/sqlite_connection.h"

#include <QDir>
#include <QFileInfo>
#include <QSqlError>
#include <atomic>

namespace acrl::store::detail {

std::string openSqlite(const std::string& path, const std::string& prefix) {
  static std::atomic<int> counter{0};
  const std::string connection = prefix + "-" + std::to_string(counter++);
  const QFileInfo file(q(path));
  if (!QDir().mkpath(file.absolutePath()))
    throw StoreError(path + ": cannot create the folder " + file.absolutePath().toStdString());
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", q(connection));
    db.setDatabaseName(file.absoluteFilePath());
    db.setConnectOptions("QSQLITE_BUSY_TIMEOUT=5000");
    if (!db.open()) {
      const std::string why = db.lastError().text().toStdString();
      db = QSqlDatabase();
      QSqlDatabase::removeDatabase(q(connection));
      throw StoreError(path + ": cannot open: " + why);
    }
  }
  try {
    // a file that is not SQLite fails here, on its first read
    execSql(connection, path, "PRAGMA foreign_keys = ON");
    {
      QSqlQuery mode(database(connection));
      if (!mode.exec("PRAGMA journal_mode = WAL") || !mode.next() ||
          mode.value(0).toString().toLower() != "wal")
        throw StoreError(path +
                         ": cannot switch to write-ahead logging (is it an SQLite database?)");
    }
    execSql(connection, path, "PRAGMA synchronous = NORMAL");
  } catch (...) {
    closeSqlite(connection);
    throw;
  }
  return connection;
}

void closeSqlite(const std::string& connection) {
  {
    QSqlDatabase db = database(connection);
    db.close();
  }
  QSqlDatabase::removeDatabase(q(connection));
}

void execSql(const std::string& connection, const std::string& path, const std::string& sql) {
  QSqlQuery query(database(connection));
  if (!query.exec(q(sql))) throw StoreError(path + ": " + query.lastError().text().toStdString());
}

Statement::Statement(const QSqlDatabase& db, const std::string& path, const QString& sql)
    : m_query(db), m_path(path) {
  if (!m_query.prepare(sql)) fail("prepare");
}

void Statement::run() {
  if (!m_query.exec()) fail("write");
}

void Statement::fail(const char* what) {
  throw StoreError(m_path + ": cannot " + what + ": " + m_query.lastError().text().toStdString());
}

Transaction::Transaction(QSqlDatabase db, const std::string& path)
    : m_db(std::move(db)), m_path(path) {
  if (!m_db.transaction())
    throw StoreError(path +
                     ": cannot begin a transaction: " + m_db.lastError().text().toStdString());
}

Transaction::~Transaction() {
  if (!m_done) m_db.rollback();
}

void Transaction::commit() {
  if (!m_db.commit())
    throw StoreError(m_path + ": cannot commit: " + m_db.lastError().text().toStdString());
  m_done = true;
}

}  // namespace acrl::store::detail
