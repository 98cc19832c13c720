// The store's files under a hostile user: other applications' SQLite files are refused and
// left byte for byte as they were, files are read without being written (a read-only file or
// folder will do; an older schema is not migrated in place), one process writes a study
// database at a time, the consent store is private, and a withdrawn participant's data stays
// nowhere: not in the database, its write-ahead log, or the copies migrations left.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>

#include "core/store/consent_store.h"
#include "core/store/database_lock.h"
#include "core/store/schema.h"
#include "core/store/study_database.h"
#include "tests/store/store_test_folder.h"

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

class StoreFilesTest : public StoreTestFolder {};

QByteArray sha256(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

unsigned modeOf(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_mode & 0777 : 01000;
}

// Runs SQL on `path` through a raw connection of its own.
void rawSql(const std::string& path, const std::vector<std::string>& statements) {
  static int counter = 0;
  const QString name = QString("raw-%1").arg(counter++);
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", name);
    db.setDatabaseName(QString::fromStdString(path));
    ASSERT_TRUE(db.open());
    for (const std::string& sql : statements) {
      QSqlQuery query(db);
      ASSERT_TRUE(query.exec(QString::fromStdString(sql))) << sql;
    }
    db.close();
  }
  QSqlDatabase::removeDatabase(name);
}

// Another program's SQLite file: its own table, a row, and `userVersion`.
void makeForeignFile(const std::string& path, int userVersion) {
  rawSql(path, {"CREATE TABLE contacts (name TEXT, phone TEXT)",
                "INSERT INTO contacts VALUES ('Ada', '555-0100')",
                "PRAGMA user_version = " + std::to_string(userVersion)});
}

RunInfo aRun() {
  RunInfo info;
  info.condition = "CF";
  info.parametersJson = "{}";
  info.softwareVersion = "test";
  info.arm = "kinematic";
  info.emgSource = "simulated";
  info.feedbackSource = "none";
  info.stepsPlanned = 10;
  return info;
}

template <class F>
std::string errorOf(F&& open) {
  try {
    open();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(StoreFilesTest, AnotherProgramsSqliteFileIsRefusedByEveryOpenAndLeftUnchanged) {
  for (int version : {0, 1, 99}) {
    SCOPED_TRACE("user_version " + std::to_string(version));
    const std::string path = file("contacts-" + std::to_string(version) + ".sqlite");
    makeForeignFile(path, version);
    const QByteArray before = sha256(path);
    const std::set<std::string> files = listing(m_dir);
    const std::string asStudy = errorOf([&] { StudyDatabase db(path); });
    const std::string asReading =
        errorOf([&] { StudyDatabase db(path, StudyDatabase::OpenFor::kReading); });
    const std::string asCheck = errorOf([&] { checkStudyDatabaseFile(path); });
    const std::string asConsent = errorOf([&] { ConsentStore consent(path); });
    for (const std::string& e : {asStudy, asReading, asCheck}) {
      EXPECT_NE(e.find(path + ": an SQLite file, but not a study database"), std::string::npos)
          << e;
      EXPECT_NE(e.find("contacts"), std::string::npos) << e;
      EXPECT_NE(e.find("left unchanged"), std::string::npos) << e;
    }
    EXPECT_NE(asConsent.find("not a consent store"), std::string::npos) << asConsent;
    EXPECT_EQ(sha256(path), before);
    EXPECT_EQ(listing(m_dir), files);  // no -wal, -shm, .bak or .lock beside it
  }
}

TEST_F(StoreFilesTest, EachStoreCarriesItsOwnApplicationIdAndRefusesTheOther) {
  const std::string study = file("study.sqlite"), consent = file("consent.sqlite");
  { StudyDatabase db(study); }
  { ConsentStore store(consent); }
  const auto idOf = [](const std::string& path) {
    std::int64_t id = -1;
    const QString name = "id-reader";
    {
      QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", name);
      db.setDatabaseName(QString::fromStdString(path));
      db.setConnectOptions("QSQLITE_OPEN_READONLY");
      if (db.open()) {
        QSqlQuery q(db);
        if (q.exec("PRAGMA application_id") && q.next()) id = q.value(0).toLongLong();
      }
      db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return id;
  };
  EXPECT_EQ(idOf(study), kStudyApplicationId);
  EXPECT_EQ(idOf(consent), kConsentApplicationId);
  const QByteArray consentBefore = sha256(consent), studyBefore = sha256(study);
  EXPECT_NE(errorOf([&] { StudyDatabase db(consent); }).find("it is a consent store"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              StudyDatabase db(consent, StudyDatabase::OpenFor::kReading);
            }).find("it is a consent store"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { ConsentStore c(study); }).find("consent records need a file"),
            std::string::npos);
  EXPECT_EQ(sha256(consent), consentBefore);
  EXPECT_EQ(sha256(study), studyBefore);
}

TEST_F(StoreFilesTest, OursButNewerIsRefusedBeforeAnythingIsWritten) {
  const std::string path = file("study.sqlite");
  { StudyDatabase db(path); }
  rawSql(path, {"PRAGMA journal_mode = DELETE", "PRAGMA user_version = 99"});
  const QByteArray before = sha256(path);
  const std::set<std::string> files = listing(m_dir);
  EXPECT_NE(errorOf([&] { StudyDatabase db(path); }).find("newer version"), std::string::npos);
  EXPECT_NE(errorOf([&] {
              StudyDatabase db(path, StudyDatabase::OpenFor::kReading);
            }).find("newer version"),
            std::string::npos);
  EXPECT_EQ(sha256(path), before);  // not switched to WAL either
  EXPECT_EQ(listing(m_dir), files);
}

// A database of schema 2, as the application wrote it before there was an application_id:
// a study, two participants with a run each, the first's steps carrying `mark` in their emg
// column and its run a note `note`; the second's steps carry `kept`.
void makeSchema2Study(const std::string& path, double mark, double kept, const std::string& note) {
  std::vector<std::string> sql = {"PRAGMA journal_mode = WAL"};
  for (const Migration& m : migrations())
    if (m.version <= 2) sql.insert(sql.end(), m.statements.begin(), m.statements.end());
  sql.push_back("PRAGMA user_version = 2");
  sql.push_back(
      "INSERT INTO studies VALUES (1, 'Old study', 7, 'builtin', '2026-01-01T00:00:00Z', NULL)");
  sql.push_back("INSERT INTO study_parameters VALUES (1, 1, '{}', '2026-01-01T00:00:00Z')");
  const char* codes[] = {"P-WDRN", "P-KEEP"};
  for (int p = 1; p <= 2; ++p) {
    sql.push_back(
        "INSERT INTO participants (id, study_id, code, enrol_index, condition_order, "
        "note, status, enrolled_utc) VALUES (" +
        std::to_string(p) + ", 1, '" + codes[p - 1] + "', " + std::to_string(p - 1) +
        ", 0, 'a note', 'active', '2026-01-01T00:00:00Z')");
    sql.push_back(
        "INSERT INTO runs (id, study_id, participant_id, order_position, kind, "
        "condition, seed, parameters, parameters_version, software_version, arm, "
        "emg_source, feedback_source, steps_planned, started_utc, status) VALUES (" +
        std::to_string(p) + ", 1, " + std::to_string(p) +
        ", 0, 'session', 'C', 1, '{}', 1, 'old', 'kinematic', 'simulated', 'none', "
        "40, '2026-01-01T00:00:00Z', 'complete')");
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", p == 1 ? mark : kept);
    for (int t = 0; t < 40; ++t)
      sql.push_back("INSERT INTO steps (run_id, step, press_count, emg) VALUES (" +
                    std::to_string(p) + ", " + std::to_string(t) + ", 0, " + value + ")");
  }
  sql.push_back("INSERT INTO run_notes (run_id, created_utc, note) VALUES (1, 'x', '" + note +
                "')");
  rawSql(path, sql);
}

// The 8 bytes SQLite stores a REAL as (big-endian IEEE 754).
std::string realBytes(double v) {
  unsigned char b[8];
  std::memcpy(b, &v, 8);
  std::reverse(std::begin(b), std::end(b));
  return std::string(reinterpret_cast<const char*>(b), 8);
}

TEST_F(StoreFilesTest, AnOlderFileIsReadAsItIsWithoutMigratingOrWritingIt) {
  const std::string path = file("old.sqlite");
  makeSchema2Study(path, 0.1234, 0.5678, "a note");
  rawSql(path, {"PRAGMA journal_mode = DELETE"});
  const QByteArray before = sha256(path);
  const std::set<std::string> files = listing(m_dir);
  std::string copy;
  {
    StudyDatabase db(path, StudyDatabase::OpenFor::kReading);
    EXPECT_TRUE(db.readOnly());
    EXPECT_EQ(db.schemaVersion(), 2);
    copy = db.sqliteFile();
    EXPECT_NE(copy, path);
    ASSERT_EQ(db.runs().size(), 2u);
    EXPECT_EQ(db.steps(1).size(), 40u);
    EXPECT_FALSE(db.steps(1)[0].emgStale);
    ASSERT_EQ(db.notes(1).size(), 1u);
    EXPECT_EQ(db.notes(1)[0].step, -1);
    EXPECT_EQ(db.studies().at(0).name, "Old study");
    EXPECT_THROW(db.addNote(1, "written through a reader"), StoreError);
  }
  EXPECT_FALSE(fs::exists(copy));  // the migrated copy goes with the reader
  EXPECT_EQ(sha256(path), before);
  EXPECT_EQ(listing(m_dir), files);  // no .schema2.bak, no -wal
  // opened for writing, the same file is recognised by its tables and migrated, with a copy
  {
    StudyDatabase db(path);
    EXPECT_EQ(db.schemaVersion(), latestSchemaVersion());
    EXPECT_EQ(db.steps(2).size(), 40u);
  }
  EXPECT_TRUE(fs::exists(path + ".schema2.bak"));
}

// Runs `body` in a child process as the user nobody when this one is root (permissions do not
// hold for root), as this user otherwise; returns its exit status.
int inChild(const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(90);
    int code = 91;
    try {
      code = body();
    } catch (...) {
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 92;
}

TEST_F(StoreFilesTest, AReadOnlyFileOrFolderIsReadAndRefusedForWritingWithAClearMessage) {
  fs::permissions(m_dir, fs::perms::all);
  const std::string current = file("study.sqlite"), old = file("old.sqlite");
  {
    StudyDatabase db(current);
    db.createRun(aRun());
  }
  makeSchema2Study(old, 0.25, 0.75, "n");
  rawSql(old, {"PRAGMA wal_checkpoint(TRUNCATE)"});
  for (const std::string& path : {current, old}) fs::permissions(path, fs::perms(0444));
  const auto reads = [](const std::string& path) {
    return inChild([path] {
      StudyDatabase db(path, StudyDatabase::OpenFor::kReading);
      return db.runs().empty() ? 1 : 0;
    });
  };
  const auto refusesWriting = [](const std::string& path) {
    return inChild([path] {
      try {
        StudyDatabase db(path);
      } catch (const ReadOnlyStoreError& e) {
        return std::string(e.what()).find("read-only: open it for review, or copy it") !=
                       std::string::npos
                   ? 0
                   : 2;
      }
      return 1;
    });
  };
  // a read-only file in a folder others may write
  EXPECT_EQ(reads(current), 0);
  EXPECT_EQ(reads(old), 0);
  EXPECT_EQ(refusesWriting(current), 0);
  // and a read-only folder (no -shm can be made beside a WAL file: it is read immutable)
  for (const char* suffix : {"-wal", "-shm"}) {
    fs::remove(current + suffix);
    fs::remove(old + suffix);
  }
  fs::permissions(m_dir, fs::perms(0555));
  EXPECT_EQ(reads(current), 0);
  EXPECT_EQ(reads(old), 0);
  EXPECT_EQ(refusesWriting(current), 0);
}

TEST_F(StoreFilesTest, OneProcessWritesAtATimeAndTheOtherIsToldWhoHoldsIt) {
  const std::string path = file("study.sqlite");
  { StudyDatabase db(path); }
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  if (holder == 0) {
    DatabaseLock::setProgramName("lock-holder");
    const DatabaseLock lock(path);
    if (::write(ready[1], "x", 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  const std::string said = errorOf([&] {
    try {
      StudyDatabase db(path);
    } catch (const DatabaseInUseError&) {
      throw;
    } catch (const StoreError& e) {
      throw StoreError(std::string("not DatabaseInUseError: ") + e.what());
    }
  });
  EXPECT_NE(said.find(path + " is open for writing in lock-holder (PID " + std::to_string(holder) +
                      " on "),
            std::string::npos)
      << said;
  EXPECT_NE(said.find(", since 20"), std::string::npos) << said;
  EXPECT_NE(said.find("opened for review (read-only)"), std::string::npos) << said;
  {
    // it may still be read, and this process's own second writer shares its own lock
    StudyDatabase reader(path, StudyDatabase::OpenFor::kReading);
    EXPECT_TRUE(reader.runs().empty());
  }
  // a killed holder's lock goes with it
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
  StudyDatabase first(path);
  StudyDatabase second(path);  // the same process: shared (the session's writer thread)
  EXPECT_GT(first.createRun(aRun()), 0);
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_F(StoreFilesTest, TheConsentStoreIsPrivateAndAReadableOneIsNamed) {
  const fs::path folder = m_dir / "made-here";
  const std::string consent = (folder / "consent.sqlite").string();
  {
    ConsentStore store(consent);
    EXPECT_TRUE(store.permissionWarning().empty());
    ConsentRecord r;
    r.participantCode = "P-AAAA";
    r.fullName = "Zebedee Quokkafeather";
    r.formVersion = "1.0";
    r.itemsAgreed = {"I agree."};
    r.experimenterConfirmed = true;
    store.record(r);
    EXPECT_EQ(modeOf(folder), 0700u);
    EXPECT_EQ(modeOf(consent), 0600u);
    EXPECT_EQ(modeOf(consent + "-wal"), 0600u);
    EXPECT_EQ(modeOf(consent + "-shm"), 0600u);
  }
  { StudyDatabase db(file("made-too/study.sqlite")); }
  EXPECT_EQ(modeOf(file("made-too/study.sqlite")), 0600u);
  EXPECT_EQ(modeOf(file("made-too")), 0700u);
  ::chmod(consent.c_str(), 0644);
  ConsentStore readable(consent);
  EXPECT_NE(readable.permissionWarning().find("can be read by other users"), std::string::npos);
  EXPECT_NE(readable.permissionWarning().find("chmod 600 " + consent), std::string::npos);
  EXPECT_EQ(readable.records().size(), 1u);
}

TEST_F(StoreFilesTest, AWithdrawnParticipantsDataIsInNoFileNotEvenTheMigrationsCopy) {
  const std::string path = file("study.sqlite");
  const double mark = 0.12345678901234567, kept = 0.76543210987654321;
  const std::string note = "Withdrawn-Quokkafeather-7731";
  makeSchema2Study(path, mark, kept, note);
  std::vector<std::string> said;
  {
    StudyDatabase db(path);  // migrates, keeping old.sqlite.schema2.bak
    ASSERT_TRUE(fs::exists(path + ".schema2.bak"));
    // the searches below can find what they look for
    ASSERT_NE(bytesOf(path + ".schema2.bak").find(realBytes(mark)), std::string::npos);
    ASSERT_NE(bytesOf(path + ".schema2.bak").find(note), std::string::npos);
    ASSERT_EQ(db.steps(1).size(), 40u);
    const std::int64_t withdrawn = db.participants(1).at(0).id;
    said = db.withdrawParticipant(withdrawn);
    EXPECT_EQ(db.participant(withdrawn).status, "withdrawn");
    EXPECT_TRUE(db.steps(1).empty());
    EXPECT_EQ(db.steps(2).size(), 40u);
    // while it is still open: the database and its write-ahead log
    for (const std::string& f : {path, path + "-wal"}) {
      EXPECT_EQ(bytesOf(f).find(realBytes(mark)), std::string::npos) << f;
      EXPECT_EQ(bytesOf(f).find(note), std::string::npos) << f;
    }
  }
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find(path + ".schema2.bak"), std::string::npos) << said[0];
  for (const auto& e : fs::directory_iterator(m_dir)) {
    const std::string bytes = bytesOf(e.path());
    EXPECT_EQ(bytes.find(realBytes(mark)), std::string::npos) << e.path();
    EXPECT_EQ(bytes.find(note), std::string::npos) << e.path();
  }
  // the other participant's data stays, in the database and in the copy
  EXPECT_NE(bytesOf(path).find(realBytes(kept)), std::string::npos);
  EXPECT_NE(bytesOf(path + ".schema2.bak").find(realBytes(kept)), std::string::npos);
}

}  // namespace
}  // namespace acrl::store
