#include "core/store/consent_store.h"

#include <sys/stat.h>

#include <QFile>
#include <QSqlError>
#include <cstdio>

#include "core/io/json.h"
#include "core/store/schema.h"
#include "core/store/sqlite_connection.h"
#include "core/store/study_database.h"

namespace acrl::store {

using detail::q;
using detail::Statement;
using detail::textOf;

namespace {

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS consents ("
    " id INTEGER PRIMARY KEY,"
    " participant_code TEXT NOT NULL,"
    " full_name TEXT NOT NULL,"
    " signed_utc TEXT NOT NULL,"
    " form_version TEXT NOT NULL,"
    " form_sha256 TEXT NOT NULL,"
    " items_agreed TEXT NOT NULL,"  // JSON array of the items' text
    " experimenter_confirmed INTEGER NOT NULL,"
    " confirmed_utc TEXT NOT NULL,"
    " withdrawn_utc TEXT)";

ConsentRecord recordFrom(const QSqlQuery& r) {
  ConsentRecord c;
  c.id = r.value("id").toLongLong();
  c.participantCode = textOf(r, "participant_code");
  c.fullName = textOf(r, "full_name");
  c.signedUtc = textOf(r, "signed_utc");
  c.formVersion = textOf(r, "form_version");
  c.formSha256 = textOf(r, "form_sha256");
  const JsonValue items = parseJson(textOf(r, "items_agreed"));
  for (const JsonValue& item : items.asArray()) c.itemsAgreed.push_back(item.asString());
  c.experimenterConfirmed = r.value("experimenter_confirmed").toInt() != 0;
  c.confirmedUtc = textOf(r, "confirmed_utc");
  c.withdrawnUtc = textOf(r, "withdrawn_utc");
  return c;
}

constexpr const char* kColumns =
    "SELECT id, participant_code, full_name, signed_utc, form_version, form_sha256, items_agreed, "
    "experimenter_confirmed, confirmed_utc, withdrawn_utc FROM consents ";

}  // namespace

namespace {

// Throws StoreError unless the SQLite file `path` (it has content) is a consent store, or an
// SQLite file without tables (filled as a new one).
void checkIsConsentFile(const std::string& path) {
  const detail::SqliteIdentity id = detail::inspectSqlite(path);
  const std::string unchanged = "; it was left unchanged";
  // a study database is not a consent store: refuse it rather than mix identities in
  if (id.applicationId == kStudyApplicationId || id.tables.count("runs"))
    throw StoreError(path + ": this is a study database; consent records need a file of their own" +
                     unchanged);
  const bool ours = id.applicationId == kConsentApplicationId ||
                    (id.applicationId == 0 &&  // written before there was an application_id
                     (id.tables.empty() || id.tables == std::set<std::string>{"consents"}));
  if (!ours)
    throw StoreError(path + ": an SQLite file, but not a consent store (" +
                     detail::describeIdentity(id) + ")" + unchanged);
  if (id.userVersion > kConsentSchemaVersion)
    throw StoreError(path + ": written by a newer version of the application (consent schema " +
                     std::to_string(id.userVersion) + ")" + unchanged);
}

// A warning when the consent store can be read by other users of the computer.
std::string othersCanRead(const std::string& path) {
  struct stat st {};
  if (::stat(QFile::encodeName(QString::fromStdString(path)).constData(), &st) != 0 ||
      (st.st_mode & 077) == 0)
    return {};
  char mode[8];
  std::snprintf(mode, sizeof mode, "%03o", static_cast<unsigned>(st.st_mode & 0777));
  return path +
         " holds participants' names and can be read by other users of this computer "
         "(mode " +
         mode + "); make it private with: chmod 600 " + path;
}

}  // namespace

ConsentStore::ConsentStore(const std::string& path) : m_path(path) {
  // refused before anything is written to it
  if (detail::hasContent(path)) {
    checkIsConsentFile(path);
    m_warning = othersCanRead(path);
  } else {
    detail::createPrivateFile(path);  // 0600, in a folder made 0700
  }
  m_connection = detail::openSqlite(path, "acrl-consent");
  try {
    detail::execSql(m_connection, m_path, kSchema);
    QSqlQuery id(detail::database(m_connection));
    if (!id.exec("PRAGMA application_id") || !id.next() ||
        id.value(0).toLongLong() != kConsentApplicationId) {
      detail::execSql(m_connection, m_path,
                      "PRAGMA application_id = " + std::to_string(kConsentApplicationId));
      detail::execSql(m_connection, m_path,
                      "PRAGMA user_version = " + std::to_string(kConsentSchemaVersion));
    }
  } catch (...) {
    detail::closeSqlite(m_connection);
    throw;
  }
}

ConsentStore::~ConsentStore() { detail::closeSqlite(m_connection); }

std::int64_t ConsentStore::record(const ConsentRecord& consent) {
  if (consent.fullName.find_first_not_of(" \t") == std::string::npos)
    throw StoreError(m_path + ": a consent needs the participant's name");
  if (consent.itemsAgreed.empty()) throw StoreError(m_path + ": a consent needs the items agreed");
  if (!consent.experimenterConfirmed)
    throw StoreError(m_path + ": a consent needs the experimenter's confirmation");
  JsonValue items = JsonValue::array();
  for (const std::string& item : consent.itemsAgreed) items.push(JsonValue(item));
  Statement s(
      detail::database(m_connection), m_path,
      "INSERT INTO consents (participant_code, full_name, signed_utc, form_version, form_sha256, "
      "items_agreed, experimenter_confirmed, confirmed_utc) VALUES (?, ?, ?, ?, ?, ?, 1, ?)");
  const std::string now = utcNow();
  s.bind(q(consent.participantCode))
      .bind(q(consent.fullName))
      .bind(q(now))
      .bind(q(consent.formVersion));
  s.bind(q(consent.formSha256)).bind(q(items.dump(0))).bind(q(now));
  s.run();
  return s.query().lastInsertId().toLongLong();
}

std::optional<ConsentRecord> ConsentStore::validConsent(const std::string& participantCode,
                                                        const std::string& formVersion) const {
  Statement s(detail::database(m_connection), m_path,
              QString(kColumns) +
                  "WHERE participant_code = ? AND form_version = ? AND experimenter_confirmed = 1 "
                  "AND withdrawn_utc IS NULL ORDER BY id DESC LIMIT 1");
  s.bind(q(participantCode)).bind(q(formVersion));
  s.run();
  if (!s.query().next()) return std::nullopt;
  return recordFrom(s.query());
}

int ConsentStore::markWithdrawn(const std::string& participantCode) {
  Statement s(
      detail::database(m_connection), m_path,
      "UPDATE consents SET withdrawn_utc = ? WHERE participant_code = ? AND withdrawn_utc IS NULL");
  s.bind(q(utcNow())).bind(q(participantCode));
  s.run();
  const int marked = s.query().numRowsAffected();
  // the log keeps the pages as they were: fold it into the file and empty it
  QSqlQuery(detail::database(m_connection)).exec("PRAGMA wal_checkpoint(TRUNCATE)");
  return marked;
}

std::vector<ConsentRecord> ConsentStore::records() const {
  Statement s(detail::database(m_connection), m_path, QString(kColumns) + "ORDER BY id");
  s.run();
  std::vector<ConsentRecord> out;
  while (s.query().next()) out.push_back(recordFrom(s.query()));
  return out;
}

}  // namespace acrl::store
