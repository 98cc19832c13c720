#pragma once

// What the study database and the consent store share: opening an SQLite file through QtSql,
// and statements and transactions that throw StoreError naming the file. Internal to store/.

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QString>
#include <QVariant>
#include <cstdint>
#include <set>
#include <string>

#include "core/store/store_error.h"

namespace acrl::store::detail {

inline QString q(const std::string& s) { return QString::fromStdString(s); }
/// The text of the current row's `column` (read by name, never by position); "" for NULL.
inline std::string textOf(const QSqlQuery& row, const char* column) {
  return row.value(column).toString().toStdString();
}

/// A query's current row, read by column name: the names are looked up in the result's record
/// once, not for every value (QSqlQuery::value(name) builds the record on every call).
class Row {
 public:
  explicit Row(const QSqlQuery& query) : m_query(query), m_record(query.record()) {}
  /// The column's index in the result; -1 when it has none.
  int index(const char* column) const { return m_record.indexOf(QLatin1String(column)); }
  QVariant value(const char* column) const { return m_query.value(index(column)); }
  QVariant value(int index) const { return m_query.value(index); }
  std::string text(const char* column) const { return value(column).toString().toStdString(); }

 private:
  const QSqlQuery& m_query;
  QSqlRecord m_record;
};

/// Opens (creating, with its folder) the SQLite file `path` under a fresh connection name that
/// starts with `prefix`, with foreign keys on, WAL journaling and synchronous = NORMAL (a
/// committed transaction survives the process being killed). Returns the connection name.
/// Throws StoreError for a file that cannot be opened or is not an SQLite database.
std::string openSqlite(const std::string& path, const std::string& prefix);
/// Opens the existing SQLite file `path` read-only: nothing is ever written to it, its journal
/// mode included. A write-ahead-logged file on a read-only medium or folder (where no -shm file
/// can be made) is opened immutable. Throws StoreError for a file that cannot be read as SQLite.
std::string openSqliteReadOnly(const std::string& path, const std::string& prefix);
/// Closes and forgets a connection made by openSqlite() or openSqliteReadOnly().
void closeSqlite(const std::string& connection);

/// What an existing SQLite file says of itself, read through a read-only connection.
struct SqliteIdentity {
  std::int32_t applicationId = 0;
  int userVersion = 0;
  std::set<std::string> tables;  ///< its own tables, SQLite's internal ones left out
};
/// Reads `path`'s identity without writing anything. Throws StoreError for a file that cannot
/// be read as SQLite.
SqliteIdentity inspectSqlite(const std::string& path);
/// What a file that is not the expected kind holds, for the refusal: "application_id
/// 0x12345678, tables: a, b" (the application_id only when one is set).
std::string describeIdentity(const SqliteIdentity& identity);

/// Whether `path` holds something: a missing or empty file is a new one, ours to create.
bool hasContent(const std::string& path);
/// Makes `folder` and any missing folder above it, each readable by its owner only (0700): the
/// stores' folders hold research data and names. Existing folders are left as they are.
void makePrivateFolder(const QString& folder);
/// Creates `path` empty, readable by its owner only (SQLite gives its -wal and -shm files the
/// same mode), with its folder (makePrivateFolder). Leaves an existing file as it is.
void createPrivateFile(const std::string& path);

/// The connection's database handle.
inline QSqlDatabase database(const std::string& connection) {
  return QSqlDatabase::database(q(connection), false);
}

/// Runs one statement without results. Throws StoreError.
void execSql(const std::string& connection, const std::string& path, const std::string& sql);

/// A prepared statement with positional parameters.
class Statement {
 public:
  Statement(const QSqlDatabase& db, const std::string& path, const QString& sql);
  Statement& bind(const QVariant& value) {
    m_query.addBindValue(value);
    return *this;
  }
  void run();
  QSqlQuery& query() { return m_query; }

 private:
  [[noreturn]] void fail(const char* what);
  QSqlQuery m_query;
  const std::string& m_path;
};

/// Begins a transaction and rolls it back unless commit() is reached.
class Transaction {
 public:
  Transaction(QSqlDatabase db, const std::string& path);
  ~Transaction();
  void commit();

 private:
  QSqlDatabase m_db;
  const std::string& m_path;
  bool m_done = false;
};

}  // namespace acrl::store::detail
