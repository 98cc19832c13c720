// Every command that opens a study database, against the files a hostile user gives it:
// another program's SQLite file (user_version 0, 1 and 99) is refused and stays byte for byte
// as it was; a read-only database is reported, exported and reviewed; a database one process
// writes is refused to a second writer, who is told who holds it; a killed demo-study keeps
// its finished runs; two demo-study started at once give one study and a clear refusal.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <QApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "tests/io/temp_dir.h"
#include "tests/ui/modal_answer.h"
#include "ui/application/studio_application.h"
#include "ui/review/review_window.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Outcome {
  int exit = -1;
  std::string err;
};

QString qs(const std::string& s) { return QString::fromStdString(s); }

// The environment the programs run in: no display, their settings in `home`.
QProcessEnvironment environmentIn(const fs::path& home) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  env.insert("XDG_CONFIG_HOME", qs((home / "config").string()));
  env.insert("XDG_DATA_HOME", qs((home / "data").string()));
  return env;
}

// Runs `program` to its end.
Outcome runToEnd(const QString& program, const QStringList& args, const fs::path& home) {
  QProcess p;
  p.setProcessEnvironment(environmentIn(home));
  p.start(program, args);
  if (!p.waitForStarted(10000)) return {-2, "did not start"};
  p.waitForFinished(300000);
  Outcome o;
  o.exit = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  o.err = p.readAllStandardError().toStdString();
  return o;
}

Outcome cli(const QStringList& args, const fs::path& home) {
  return runToEnd(ACRL_CLI_PATH, args, home);
}

// The same, as the user nobody when this is root (permissions do not hold for root).
Outcome cliAsOtherUser(const QStringList& args, const fs::path& home) {
  if (::geteuid() != 0) return cli(args, home);
  return runToEnd(
      "setpriv",
      QStringList{"--reuid=65534", "--regid=65534", "--clear-groups", ACRL_CLI_PATH} + args, home);
}

// Starts acrl-studio, waits until it has said something on stderr (a refused start says why
// there before its message box) or `waitMs` have passed, then ends it. Returns what it said.
std::string studioSays(const QStringList& args, const fs::path& home, int waitMs = 20000,
                       bool asOtherUser = false) {
  QProcess p;
  p.setProcessEnvironment(environmentIn(home));
  if (asOtherUser && ::geteuid() == 0)
    p.start(
        "setpriv",
        QStringList{"--reuid=65534", "--regid=65534", "--clear-groups", ACRL_STUDIO_PATH} + args);
  else
    p.start(ACRL_STUDIO_PATH, args);
  if (!p.waitForStarted(10000)) return "did not start";
  std::string err;
  const auto until = Clock::now() + std::chrono::milliseconds(waitMs);
  while (Clock::now() < until && err.find("acrl-studio:") == std::string::npos &&
         p.state() == QProcess::Running) {
    p.waitForReadyRead(200);
    err += p.readAllStandardError().toStdString();
  }
  p.kill();
  p.waitForFinished(10000);
  return err + p.readAllStandardError().toStdString();
}

QByteArray sha256(const fs::path& path) {
  QFile f(qs(path.string()));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Another program's SQLite file: its own table, a row, and `userVersion`.
void makeForeignFile(const fs::path& path, int userVersion) {
  const QString name = "foreign-" + QString::number(userVersion);
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", name);
    db.setDatabaseName(qs(path.string()));
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    ASSERT_TRUE(q.exec("CREATE TABLE contacts (name TEXT, phone TEXT)"));
    ASSERT_TRUE(q.exec("INSERT INTO contacts VALUES ('Ada', '555-0100')"));
    ASSERT_TRUE(q.exec("PRAGMA user_version = " + QString::number(userVersion)));
    db.close();
  }
  QSqlDatabase::removeDatabase(name);
}

bool says(const std::string& err, const std::string& what) {
  return err.find(what) != std::string::npos;
}

QString arg(const fs::path& p) { return qs(p.string()); }

TEST(CliDatabaseFiles, AnotherProgramsSqliteFileIsRefusedByEveryCommandAndLeftUnchanged) {
  const test::TempDir dir("cli-db-foreign");
  const fs::path own = dir.path() / "own", out = dir.path() / "out";
  fs::create_directories(own);
  for (int version : {0, 1, 99}) {
    SCOPED_TRACE("user_version " + std::to_string(version));
    const fs::path folder = dir.path() / ("v" + std::to_string(version));
    fs::create_directories(folder);
    const fs::path file = folder / "contacts.sqlite";
    makeForeignFile(file, version);
    const QByteArray before = sha256(file);
    const std::set<std::string> files = listing(folder);
    const auto unchanged = [&](const char* by) {
      EXPECT_EQ(sha256(file), before) << by;
      EXPECT_EQ(listing(folder), files) << by;  // no -wal, -shm, .schemaN.bak or .lock
    };
    const std::string notOurs = file.string() + ": an SQLite file, but not a study database";

    Outcome o = cli({"report", "--db", arg(file), "--out", arg(out / "report")}, dir.path());
    EXPECT_EQ(o.exit, 1) << o.err;
    EXPECT_TRUE(says(o.err, notOurs)) << o.err;
    EXPECT_FALSE(fs::exists(out / "report"));
    unchanged("report");
    o = cli({"export", "--db", arg(file), "--out", arg(out / "export")}, dir.path());
    EXPECT_EQ(o.exit, 1) << o.err;
    EXPECT_TRUE(says(o.err, notOurs)) << o.err;
    unchanged("export");
    o = cli({"demo-study", "--db", arg(file), "--seeds", "1", "--steps", "1000"}, dir.path());
    EXPECT_EQ(o.exit, 2) << o.err;
    EXPECT_TRUE(says(o.err, "already exists")) << o.err;
    o = cli({"demo-study", "--db", arg(file), "--force", "--seeds", "1", "--steps", "1000"},
            dir.path());
    EXPECT_EQ(o.exit, 1) << o.err;
    EXPECT_TRUE(says(o.err, notOurs)) << o.err;
    unchanged("demo-study --force");

    std::string err = studioSays(
        {"--database", arg(file), "--consent", arg(own / ("consent" + std::to_string(version)))},
        dir.path());
    EXPECT_TRUE(says(err, "Cannot open the study database")) << err;
    EXPECT_TRUE(says(err, notOurs)) << err;
    unchanged("acrl-studio --database");
    err = studioSays(
        {"--database", arg(own / ("study" + std::to_string(version))), "--consent", arg(file)},
        dir.path());
    EXPECT_TRUE(says(err, "Cannot open the consent records")) << err;
    EXPECT_TRUE(says(err, "not a consent store")) << err;
    unchanged("acrl-studio --consent");
    studioSays({"--review", arg(file)}, dir.path(), 4000);
    unchanged("acrl-studio --review");
  }
}

// A small demo study at `file`.
void makeStudy(const fs::path& file, const fs::path& home) {
  const Outcome o = cli(
      {"demo-study", "--db", arg(file), "--participants", "1", "--seeds", "1", "--steps", "1000"},
      home);
  ASSERT_EQ(o.exit, 0) << o.err;
}

TEST(CliDatabaseFiles, AReadOnlyDatabaseIsReportedExportedAndReviewedButNotWritten) {
  if (::geteuid() == 0 && ::system("command -v setpriv >/dev/null") != 0)
    GTEST_SKIP() << "root without setpriv: permissions cannot be tested";
  const test::TempDir dir("cli-db-readonly");
  const fs::path folder = dir.path() / "ro", out = dir.path() / "out";
  fs::create_directories(folder);
  fs::create_directories(out);
  fs::permissions(out, fs::perms::all);
  fs::permissions(dir.path(), fs::perms(0755));
  const fs::path file = folder / "study.sqlite";
  makeStudy(file, dir.path());
  fs::remove(file.string() + ".lock");
  fs::permissions(file, fs::perms(0444));
  fs::permissions(folder, fs::perms(0555));  // a read-only folder, as on a read-only medium
  const QByteArray before = sha256(file);
  const std::set<std::string> files = listing(folder);

  Outcome o =
      cliAsOtherUser({"report", "--db", arg(file), "--out", arg(out / "report")}, dir.path());
  EXPECT_EQ(o.exit, 0) << o.err;
  EXPECT_TRUE(fs::is_directory(out / "report") && !fs::is_empty(out / "report"));
  o = cliAsOtherUser({"export", "--db", arg(file), "--out", arg(out / "export")}, dir.path());
  EXPECT_EQ(o.exit, 0) << o.err;
  EXPECT_TRUE(fs::exists(out / "export" / "runs.csv"));
  // writing is refused, and says what can be done
  o = cliAsOtherUser({"demo-study", "--db", arg(file), "--force", "--seeds", "1"}, dir.path());
  EXPECT_EQ(o.exit, 1) << o.err;
  EXPECT_TRUE(says(o.err, file.string() + " is read-only: open it for review, or copy it"))
      << o.err;
  const std::string err = studioSays(
      {"--database", arg(file), "--consent", arg(out / "consent.sqlite")}, dir.path(), 20000, true);
  EXPECT_TRUE(says(err, file.string() + " is read-only: open it for review, or copy it")) << err;
  EXPECT_EQ(sha256(file), before);
  EXPECT_EQ(listing(folder), files);
  fs::permissions(folder, fs::perms::owner_all);
}

// Waits until `file`'s lock names `pid`, or 30 s.
bool waitForLock(const fs::path& file, qint64 pid) {
  const auto until = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < until) {
    std::ifstream in(file.string() + ".lock");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (says(text, "(PID " + std::to_string(pid) + " ")) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// The runs of `file` that are complete, read without writing it.
int completeRuns(const fs::path& file) {
  try {
    const store::StudyDatabase db(file.string(), store::StudyDatabase::OpenFor::kReading);
    int n = 0;
    for (const store::RunRow& r : db.runs()) n += r.status == store::RunStatus::kComplete;
    return n;
  } catch (const store::StoreError&) {
    return -1;
  }
}

// Starts a long demo-study on `file` and waits until it holds the database's lock.
bool startHoldingDemo(QProcess& demo, const fs::path& dir, const fs::path& file) {
  demo.setProcessEnvironment(environmentIn(dir));
  demo.start(ACRL_CLI_PATH, {"demo-study", "--db", arg(file), "--participants", "400", "--seeds",
                             "0", "--steps", "2000"});
  return demo.waitForStarted(10000) && waitForLock(file, demo.processId());
}

TEST(CliDatabaseFiles, ASecondWriterIsToldWhoHoldsTheDatabaseAndAKilledDemoKeepsItsRuns) {
  const test::TempDir dir("cli-db-writers");
  const fs::path file = dir.path() / "live.sqlite";
  QProcess demo;
  ASSERT_TRUE(startHoldingDemo(demo, dir.path(), file));
  const std::string holder = "is open for writing in acrl-cli demo-study (PID " +
                             std::to_string(demo.processId()) + " on ";
  const auto until = Clock::now() + std::chrono::seconds(60);
  while (completeRuns(file) < 2 && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(completeRuns(file), 2);

  // --force on a database open elsewhere is refused, naming the holder
  Outcome o = cli({"demo-study", "--db", arg(file), "--force", "--seeds", "1", "--steps", "1000"},
                  dir.path());
  EXPECT_EQ(o.exit, 1) << o.err;
  EXPECT_TRUE(says(o.err, holder)) << o.err;
  EXPECT_TRUE(says(o.err, ", since 20")) << o.err;
  // a second application is told too, and offered review
  const std::string err = studioSays(
      {"--database", arg(file), "--consent", arg(dir.path() / "consent.sqlite")}, dir.path());
  EXPECT_TRUE(says(err, holder)) << err;
  // and this process, as a writer
  try {
    store::StudyDatabase db(file.string());
    ADD_FAILURE() << "a second writer opened the database";
  } catch (const store::DatabaseInUseError& e) {
    EXPECT_TRUE(says(e.what(), holder)) << e.what();
  }
  EXPECT_EQ(demo.state(), QProcess::Running);  // none of that disturbed the writer

  // kill -9: what it finished is kept, its lock goes with it
  const int before = completeRuns(file);
  ::kill(static_cast<pid_t>(demo.processId()), SIGKILL);
  demo.waitForFinished(10000);
  const int kept = completeRuns(file);
  EXPECT_GE(kept, before);
  {
    store::StudyDatabase db(file.string());  // no lock left behind
    ASSERT_EQ(db.studies().size(), 1u);
    for (const store::RunRow& r : db.runs())
      if (r.status == store::RunStatus::kComplete) {
        EXPECT_EQ(r.stepsLogged, 2000) << r.id;
      }
    EXPECT_LE(db.markInterruptedRuns(), 1);  // the run it was simulating, started, no steps
  }
  o = cli({"demo-study", "--db", arg(file), "--seeds", "1", "--steps", "1000"}, dir.path());
  EXPECT_EQ(o.exit, 2) << o.err;  // kept unless --force
  EXPECT_EQ(completeRuns(file), kept);
  o = cli({"demo-study", "--db", arg(file), "--force", "--participants", "1", "--seeds", "1",
           "--steps", "1000"},
          dir.path());
  EXPECT_EQ(o.exit, 0) << o.err;
  EXPECT_EQ(completeRuns(file), 5);
}

// The application object in this process, on the offscreen platform.
QApplication& application() {
  static int argc = 1;
  static char name[] = "test_cli_database_files";
  static char* argv[] = {name, nullptr};
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  // never destroyed: at exit it would outlive QtSql's own statics
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

TEST(CliDatabaseFiles, TheApplicationOnADatabaseHeldElsewhereSaysWhoAndOffersReview) {
  application();
  const test::TempDir dir("cli-db-offer");
  const fs::path file = dir.path() / "live.sqlite";
  QProcess demo;
  ASSERT_TRUE(startHoldingDemo(demo, dir.path(), file));
  ui::StudioOptions o;
  o.databasePath = arg(file);
  o.consentPath = arg(dir.path() / "consent.sqlite");
  QString shown;
  test::whenModal([&shown](QWidget& modal) {
    if (auto* box = qobject_cast<QMessageBox*>(&modal)) shown = box->text();
    test::clickBoxButton(modal, QMessageBox::AcceptRole);  // "Open for review"
  });
  ui::StudioApplication app(o);
  EXPECT_TRUE(app.start());  // it goes on, as a review
  EXPECT_TRUE(shown.contains("is open for writing in acrl-cli demo-study (PID " +
                             QString::number(demo.processId())))
      << shown.toStdString();
  EXPECT_TRUE(app.mainWindow() == nullptr);
  ASSERT_TRUE(app.reviewWindow() != nullptr);
  EXPECT_TRUE(app.reviewWindow()->isVisible());
  EXPECT_TRUE(app.reviewWindow()->windowTitle().contains("live.sqlite"))
      << app.reviewWindow()->windowTitle().toStdString();
  EXPECT_FALSE(fs::exists(dir.path() / "consent.sqlite"));
  EXPECT_EQ(demo.state(), QProcess::Running);
  demo.kill();
  demo.waitForFinished(10000);
}

TEST(CliDatabaseFiles, TwoDemoStudiesAtOnceGiveOneStudyAndAClearRefusal) {
  const test::TempDir dir("cli-db-concurrent");
  for (int round = 0; round < 4; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const fs::path file = dir.path() / ("demo" + std::to_string(round) + ".sqlite");
    QStringList args{"demo-study", "--db",    arg(file), "--participants", "3", "--seeds",
                     "2",          "--steps", "3000"};
    if (round % 2) args << "--force";
    QProcess a, b;
    a.setProcessEnvironment(environmentIn(dir.path()));
    b.setProcessEnvironment(environmentIn(dir.path()));
    a.start(ACRL_CLI_PATH, args);
    b.start(ACRL_CLI_PATH, args);
    ASSERT_TRUE(a.waitForFinished(300000) && b.waitForFinished(300000));
    const int exits[] = {a.exitCode(), b.exitCode()};
    const std::string errs[] = {a.readAllStandardError().toStdString(),
                                b.readAllStandardError().toStdString()};
    EXPECT_EQ((exits[0] == 0) + (exits[1] == 0), 1) << errs[0] << errs[1];
    for (int k = 0; k < 2; ++k) {
      EXPECT_FALSE(says(errs[k], "table")) << errs[k];
      if (exits[k] == 0) continue;
      const bool clear = says(errs[k], "is open for writing in acrl-cli demo-study (PID ") ||
                         says(errs[k], "already exists; pass --force");
      EXPECT_TRUE(clear) << errs[k];
    }
    const store::StudyDatabase db(file.string(), store::StudyDatabase::OpenFor::kReading);
    ASSERT_EQ(db.studies().size(), 1u);
    EXPECT_EQ(db.participants(db.studies()[0].id).size(), 3u);
    EXPECT_EQ(completeRuns(file), 3 * 3 + 2 * 2);
  }
}

}  // namespace
}  // namespace acrl
