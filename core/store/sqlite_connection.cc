#include "core/store/sqlite_connection.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include <QDir>
#include <QFileInfo>
#include <QSqlError>
#include <QUrl>
#include <atomic>
#include <cerrno>
#include <cstring>

namespace acrl::store::detail {

namespace {

std::string connectionName(const std::string& prefix) {
  static std::atomic<int> counter{0};
  return prefix + "-" + std::to_string(counter++);
}

// Opens `path` read-only through an SQLite URI, and reads its schema once (a file that is not
// SQLite fails there). Returns the error text, empty on success.
QString tryOpenReadOnly(const std::string& path, const std::string& connection, bool immutable) {
  QUrl url = QUrl::fromLocalFile(QFileInfo(q(path)).absoluteFilePath());
  url.setQuery(immutable ? "mode=ro&immutable=1" : "mode=ro");
  QString why;
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", q(connection));
    db.setDatabaseName(url.toString(QUrl::FullyEncoded));
    db.setConnectOptions("QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI;QSQLITE_BUSY_TIMEOUT=5000");
    if (db.open()) {
      QSqlQuery probe(db);
      if (!probe.exec("SELECT COUNT(*) FROM sqlite_master") || !probe.next())
        why = probe.lastError().text();
    } else {
      why = db.lastError().text();
    }
    if (why.isEmpty()) return why;
    db.close();
  }
  QSqlDatabase::removeDatabase(q(connection));
  return why.isEmpty() ? QString("unknown error") : why;
}

}  // namespace

std::string openSqliteReadOnly(const std::string& path, const std::string& prefix) {
  const std::string connection = connectionName(prefix);
  const QString why = tryOpenReadOnly(path, connection, false);
  if (why.isEmpty()) return connection;
  // a write-ahead-logged file where no -shm can be made (a read-only folder or medium): nobody
  // can write it there either, so it is read as immutable
  if (tryOpenReadOnly(path, connection, true).isEmpty()) return connection;
  throw StoreError(path + ": cannot be read as an SQLite database: " + why.toStdString());
}

SqliteIdentity inspectSqlite(const std::string& path) {
  const std::string connection = openSqliteReadOnly(path, "acrl-inspect");
  SqliteIdentity id;
  QString why;
  {
    QSqlQuery query(database(connection));
    if (query.exec("PRAGMA application_id") && query.next())
      id.applicationId = static_cast<std::int32_t>(query.value(0).toLongLong());
    else
      why = query.lastError().text();
    if (query.exec("PRAGMA user_version") && query.next())
      id.userVersion = query.value(0).toInt();
    else
      why = query.lastError().text();
    if (query.exec("SELECT name FROM sqlite_master WHERE type = 'table'")) {
      while (query.next()) {
        const std::string name = query.value(0).toString().toStdString();
        if (name.rfind("sqlite_", 0) != 0) id.tables.insert(name);
      }
    } else {
      why = query.lastError().text();
    }
  }
  closeSqlite(connection);
  if (!why.isEmpty())
    throw StoreError(path + ": cannot be read as an SQLite database: " + why.toStdString());
  return id;
}

std::string describeIdentity(const SqliteIdentity& identity) {
  std::string out;
  if (identity.applicationId != 0) {
    char id[16];
    std::snprintf(id, sizeof id, "0x%08X", static_cast<unsigned>(identity.applicationId));
    out = std::string("application_id ") + id + ", ";
  }
  out += "tables: ";
  bool first = true;
  for (const std::string& t : identity.tables) {
    out += (first ? "" : ", ") + t;
    first = false;
  }
  return out;
}

bool hasContent(const std::string& path) {
  const QFileInfo file(q(path));
  return file.exists() && (!file.isFile() || file.size() > 0);
}

void makePrivateFolder(const QString& folder) {
  const QString absolute = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
  if (QFileInfo::exists(absolute)) return;
  makePrivateFolder(QFileInfo(absolute).absolutePath());
  if (::mkdir(QFile::encodeName(absolute).constData(), 0700) != 0 && errno != EEXIST)
    throw StoreError("cannot create the folder " + absolute.toStdString() + ": " +
                     std::strerror(errno));
}

void createPrivateFile(const std::string& path) {
  const QFileInfo file(q(path));
  makePrivateFolder(file.absolutePath());
  const int fd = ::open(QFile::encodeName(file.absoluteFilePath()).constData(),
                        O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) throw StoreError(path + ": cannot create: " + std::strerror(errno));
  ::close(fd);
}

std::string openSqlite(const std::string& path, const std::string& prefix) {
  const std::string connection = connectionName(prefix);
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
    // deleted rows (a withdrawal) are overwritten, not left in free pages: set here, since
    // builds of SQLite differ in their default
    execSql(connection, path, "PRAGMA secure_delete = ON");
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
