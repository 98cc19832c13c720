// The live session under faults, through the whole application:
// - a full disk, then quitting: the question says what is unsaved and Retry, Save to another
//   file and Discard each do what they say, and the run's status says what happened;
// - --quit-after on a full disk exits nonzero and says what was lost;
// - kill -9 of the GUI mid-run keeps all but the last second and the run reopens interrupted;
// - a stalled EMG link (the mock armband stops streaming for half a second) pauses the run
//   within a few steps, marks only the stale step, and the pause and the resume are on the
//   run's record and in the export.
//
// The in-process full disk needs the fault layer preloaded (ctest sets LD_PRELOAD); the disk is
// made full and freed again with ACRL_FULL_DISK_DIR, which the layer reads on every write.
#include <signal.h>

#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <memory>

#include "core/io/csv.h"
#include "core/store/study_database.h"
#include "core/store/study_export.h"
#include "tests/device/mock_armband.h"
#include "tests/faults/full_disk.h"
#include "tests/ui/modal_answer.h"
#include "ui/application/studio_application.h"
#include "ui/main_window/main_window.h"

using namespace acrl;

namespace {

// Runs `act` on the next modal dialog named `name` once it is open (a question the application
// asks after another one closes: the first's answer must not be given to the second).
void whenModalNamed(const QString& name, std::function<void(QWidget&)> act) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, [poll, name, act] {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || modal->objectName() != name) return;
    poll->stop();
    poll->deleteLater();
    act(*modal);
  });
  poll->start();
}

template <typename T>
T& as(QWidget& widget) {
  return *qobject_cast<T*>(&widget);
}

// Clicks the child button named `button` of `modal`.
void clickNamed(QWidget& modal, const char* button) {
  auto* b = modal.findChild<QAbstractButton*>(QLatin1String(button));
  QVERIFY2(b, button);
  b->click();
}

// Answers the next plain message box (an information) with OK, keeping its text.
void acknowledgeNextBox(QString* text) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, [poll, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() == "unsavedQuestion") return;
    poll->stop();
    poll->deleteLater();
    *text = box->text();
    box->accept();
  });
  poll->start();
}

bool faultLayerLoaded() { return qEnvironmentVariable("LD_PRELOAD").contains("acrl_full_disk"); }

void fillDisk(const QString& dir) {
  qputenv("ACRL_FULL_DISK_DIR", dir.toUtf8());
  qputenv("ACRL_FULL_DISK_AFTER_BYTES", "0");
}
void freeDisk() { qunsetenv("ACRL_FULL_DISK_DIR"); }

// SELECT one number from the study database at `path`, read-only, beside whoever writes it.
qlonglong countRows(const QString& path, const QString& sql) {
  qlonglong n = -1;
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "peek");
    db.setDatabaseName(path);
    db.setConnectOptions("QSQLITE_OPEN_READONLY");
    if (db.open()) {
      QSqlQuery q(db);
      if (q.exec(sql) && q.next()) n = q.value(0).toLongLong();
    }
  }
  QSqlDatabase::removeDatabase("peek");
  return n;
}

}  // namespace

class LiveFaultsTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  int m_case = 0;
  std::unique_ptr<test::MockArmband> m_armband;
  QString m_armbandMissing;

  // A folder of its own for the case's study database (the one made full).
  QString caseDir() {
    const QString dir = m_dir.filePath(QString("case-%1").arg(++m_case));
    QDir().mkpath(dir);
    return dir;
  }
  ui::StudioOptions options(const QString& dir) {
    ui::StudioOptions o;
    o.databasePath = dir + "/study.sqlite";
    o.consentPath = m_dir.filePath(QString("consent-%1.sqlite").arg(m_case));
    o.conditionCode = "simCF";
    o.parameterSets = {"steps=3000", "arm=kinematic"};
    return o;
  }

  // Starts a run, lets it save some steps, then fills the disk until the writer fails.
  static void runOntoAFullDisk(ui::StudioApplication& app, const QString& dir) {
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().writerStatus().stepsCommitted >= 20, 20000);
    fillDisk(dir);
    QTRY_VERIFY_WITH_TIMEOUT(!window.controller().writerStatus().lastError.empty(), 10000);
    QTest::qWait(500);  // more steps that only memory holds
  }

  // Closes the main window, agrees to stop the run, and hands the unsaved question to `act`.
  static void quitAndAnswer(ui::StudioApplication& app, std::function<void(QMessageBox&)> act) {
    whenModalNamed("", [](QWidget& box) {  // "Quit during a run?": stop the run
      QVERIFY(test::clickBoxButton(box, QMessageBox::DestructiveRole));
    });
    whenModalNamed("unsavedQuestion", [act](QWidget& box) { act(as<QMessageBox>(box)); });
    app.mainWindow()->close();
  }

  static store::RunRow onlyRun(const QString& path) {
    store::StudyDatabase db(path.toStdString());
    const std::vector<store::RunRow> runs = db.runs(0);
    if (runs.size() != 1) qWarning("%zu runs in %s", runs.size(), qPrintable(path));
    return runs.empty() ? store::RunRow{} : runs.front();
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
    m_armbandMissing = test::MockArmband::unavailable();
    if (m_armbandMissing.isEmpty()) m_armband = std::make_unique<test::MockArmband>();
  }
  void cleanup() { freeDisk(); }

  // Retry while the disk is still full asks again, with the error; once there is room, Retry
  // saves every step and the run is aborted as the experimenter asked.
  void quittingOnAFullDiskRetriesOnceThereIsRoom() {
    if (!faultLayerLoaded()) QSKIP("needs the fault layer preloaded (run it through ctest)");
    const QString dir = caseDir();
    std::int64_t taken = 0;
    QString firstQuestion, secondQuestion;
    {
      ui::StudioApplication app(options(dir));
      runOntoAFullDisk(app, dir);
      QSignalSpy finished(&app, &ui::StudioApplication::finished);
      quitAndAnswer(app, [&](QMessageBox& box) {
        firstQuestion = box.text();
        whenModalNamed("unsavedQuestion", [&](QWidget& again) {
          secondQuestion = as<QMessageBox>(again).text();
          freeDisk();
          clickNamed(again, "unsavedRetry");
        });
        clickNamed(box, "unsavedRetry");  // still full: the question comes back
      });
      QTRY_COMPARE(finished.count(), 1);
      taken = app.mainWindow()->controller().status().step;
      QVERIFY(!app.mainWindow()->controller().unsaved());
    }
    QVERIFY2(firstQuestion.contains(QString("of its %1 steps").arg(taken)),
             qPrintable(firstQuestion));
    QVERIFY2(firstQuestion.contains("disk", Qt::CaseInsensitive) ||
                 firstQuestion.contains("full", Qt::CaseInsensitive),
             qPrintable(firstQuestion));
    QVERIFY(!secondQuestion.isEmpty());
    const store::RunRow run = onlyRun(dir + "/study.sqlite");
    QCOMPARE(run.status, store::RunStatus::kAborted);
    QCOMPARE(run.stepsLogged, taken);  // every step, none lost
  }

  // Save to another file writes the whole run there and says where; the full database cannot
  // take the run's status, so the question says the next start marks it interrupted.
  void quittingOnAFullDiskSavesTheWholeRunElsewhere() {
    if (!faultLayerLoaded()) QSKIP("needs the fault layer preloaded (run it through ctest)");
    const QString dir = caseDir();
    const QString rescue = m_dir.filePath(QString("rescued-%1.sqlite").arg(m_case));
    std::int64_t taken = 0, savedBefore = 0;
    QString said;
    {
      ui::StudioApplication app(options(dir));
      runOntoAFullDisk(app, dir);
      QSignalSpy finished(&app, &ui::StudioApplication::finished);
      quitAndAnswer(app, [&](QMessageBox& box) {
        whenModalNamed("saveRunElsewhere", [&](QWidget& dialog) {
          auto& chooser = as<QFileDialog>(dialog);
          auto* name = chooser.findChild<QLineEdit*>("fileNameEdit");  // as a person types it
          QVERIFY(name);
          name->setText(rescue);
          acknowledgeNextBox(&said);
          static_cast<QDialog&>(chooser).accept();  // QFileDialog::accept(), as Save does
        });
        clickNamed(box, "unsavedSaveElsewhere");
      });
      QTRY_COMPARE(finished.count(), 1);
      taken = app.mainWindow()->controller().status().step;
      savedBefore = app.mainWindow()->controller().writerStatus().stepsCommitted;
    }
    freeDisk();  // as the experimenter would, later
    QVERIFY2(said.contains(rescue) && said.contains(QString("(%1 steps)").arg(taken)),
             qPrintable(said));
    QVERIFY2(said.contains("interrupted"), qPrintable(said));
    const store::RunRow copy = onlyRun(rescue);
    QCOMPARE(copy.stepsLogged, taken);
    QCOMPARE(copy.status, store::RunStatus::kAborted);
    {
      store::StudyDatabase db(rescue.toStdString());
      const std::vector<store::RunNote> notes = db.notes(copy.id);
      QVERIFY(!notes.empty());
      QVERIFY2(notes.front().note.find("copied from run 1 of") == 0, notes.front().note.c_str());
    }
    // the full database kept what it had; its next opening marks the run interrupted
    store::StudyDatabase original((dir + "/study.sqlite").toStdString());
    QCOMPARE(original.runs(0).at(0).status, store::RunStatus::kRunning);
    QCOMPARE(original.markInterruptedRuns(), 1);
    QCOMPARE(original.runs(0).at(0).status, store::RunStatus::kInterrupted);
    QCOMPARE(original.runs(0).at(0).stepsLogged, savedBefore);
    QVERIFY(savedBefore < taken);
  }

  // Discard knowingly: the unsaved steps go, and since the full database cannot take even the
  // status, the experimenter is told the run will read interrupted.
  void quittingOnAFullDiskDiscardsKnowingly() {
    if (!faultLayerLoaded()) QSKIP("needs the fault layer preloaded (run it through ctest)");
    const QString dir = caseDir();
    QString said;
    std::int64_t taken = 0;
    {
      ui::StudioApplication app(options(dir));
      runOntoAFullDisk(app, dir);
      QSignalSpy finished(&app, &ui::StudioApplication::finished);
      quitAndAnswer(app, [&](QMessageBox& box) {
        acknowledgeNextBox(&said);
        clickNamed(box, "unsavedDiscard");
      });
      QTRY_COMPARE(finished.count(), 1);
      taken = app.mainWindow()->controller().status().step;
    }
    freeDisk();
    QVERIFY2(said.startsWith("Discarded ") && said.contains(QString("of its %1 steps").arg(taken)),
             qPrintable(said));
    QVERIFY2(said.contains("interrupted"), qPrintable(said));
    store::StudyDatabase original((dir + "/study.sqlite").toStdString());
    QCOMPARE(original.markInterruptedRuns(), 1);
  }

  // --quit-after cannot ask: on a full disk it retries once, then exits 3 saying what was lost.
  void quitAfterOnAFullDiskExitsNonzeroAndSaysWhatWasLost() {
    const QString dir = caseDir();
    QProcess studio;
    QProcessEnvironment env = test::fullDiskEnvironment(dir, 300 * 1000);
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("XDG_CONFIG_HOME", m_dir.filePath("config"));
    studio.setProcessEnvironment(env);
    studio.start(ACRL_STUDIO_BIN,
                 {"--database", dir + "/study.sqlite", "--consent",
                  m_dir.filePath("consent-quit-after.sqlite"), "--condition", "simCF",
                  "--autostart", "--quit-after", "6", "--set", "arm=kinematic"});
    QVERIFY(studio.waitForFinished(60000));
    const QString err = QString::fromUtf8(studio.readAllStandardError());
    QCOMPARE(studio.exitStatus(), QProcess::NormalExit);
    QVERIFY2(studio.exitCode() == ui::StudioApplication::kExitDataLost, qPrintable(err));
    QVERIFY2(err.contains("were not saved") && err.contains("are lost"), qPrintable(err));
    QVERIFY2(err.contains("marks it interrupted"), qPrintable(err));
    store::StudyDatabase db((dir + "/study.sqlite").toStdString());
    const store::RunRow run = db.runs(0).at(0);
    QVERIFY(run.stepsLogged > 0);
    QVERIFY2(err.contains(QString("of its ")), qPrintable(err));
    QCOMPARE(db.markInterruptedRuns(), 1);  // what the next start does, and the message said
  }

  // kill -9 mid-run: every step committed before the kill stays, in order, and the next opening
  // marks the run interrupted.
  void killMinus9KeepsTheCommittedStepsAndReopensInterrupted() {
    const QString dir = caseDir();
    const QString path = dir + "/study.sqlite";
    QProcess studio;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("XDG_CONFIG_HOME", m_dir.filePath("config"));
    env.remove("LD_PRELOAD");
    studio.setProcessEnvironment(env);
    studio.start(ACRL_STUDIO_BIN,
                 {"--database", path, "--consent", m_dir.filePath("consent-kill.sqlite"),
                  "--condition", "simCF", "--autostart", "--set", "arm=kinematic"});
    QVERIFY(studio.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(countRows(path, "SELECT COUNT(*) FROM steps") >= 100, 30000);
    const qlonglong seen = countRows(path, "SELECT COUNT(*) FROM steps");
    QTest::qWait(1500);
    ::kill(static_cast<pid_t>(studio.processId()), SIGKILL);
    QVERIFY(studio.waitForFinished(10000));
    QCOMPARE(studio.exitStatus(), QProcess::CrashExit);
    const qlonglong kept = countRows(path, "SELECT COUNT(*) FROM steps");
    // what the writer had committed (it commits every 0.25 s): at least what was seen 1.5 s
    // before the kill, and the 1.5 s after it but the last second or so
    QVERIFY2(kept >= seen + 500 / 30, qPrintable(QString("%1 kept, %2 seen").arg(kept).arg(seen)));
    store::StudyDatabase db(path.toStdString());
    QCOMPARE(db.runs(0).at(0).status, store::RunStatus::kRunning);
    QCOMPARE(db.markInterruptedRuns(), 1);
    const store::RunRow run = db.runs(0).at(0);
    QCOMPARE(run.status, store::RunStatus::kInterrupted);
    const std::vector<StepRecord> steps = db.steps(run.id);
    QCOMPARE(static_cast<qlonglong>(steps.size()), kept);
    for (std::size_t i = 0; i < steps.size(); ++i)
      QCOMPARE(steps[i].step, static_cast<std::int64_t>(i));
  }

  // Divergence in a live run: the run stops at the first non-finite agent value and is stored
  // as diverged at that step, with the steps before it.
  void aDivergingLiveRunIsStoredAsDiverged() {
    const QString dir = caseDir();
    ui::StudioOptions o = options(dir);
    o.parameterSets << "alphaV=100";
    ui::StudioApplication app(o);
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().status().state == SessionState::kFailed, 60000);
    QVERIFY(window.controller().status().diverged);
    QTRY_VERIFY(window.controller().writerStatus().finished);  // the run's end is written
    const store::RunRow run = app.database()->runs(0).at(0);
    QCOMPARE(run.status, store::RunStatus::kDiverged);
    // the diverged step is the last one logged, and the reason names it and the value
    QVERIFY2(run.statusReason.rfind(
                 "diverged at step " + std::to_string(run.stepsLogged - 1) + " (", 0) == 0 &&
                 run.statusReason.find("is not finite") != std::string::npos,
             run.statusReason.c_str());
    QVERIFY(run.stepsLogged > 0 && run.stepsLogged < 3000);
  }

  // A stalled link: the run pauses within a few steps, only the stale step is marked, and the
  // pause and resume are run notes with their step and reason, in the export too.
  void aStalledEmgLinkPausesTheRunAndIsOnItsRecord() {
    if (!m_armband) QSKIP(qPrintable("the mock armband " + m_armbandMissing));
    const QString dir = caseDir();
    ui::StudioOptions o = options(dir);
    o.emgSource = "myo";
    o.conditionCode = "C";
    o.parameterSets = {"steps=1000"};
    ui::StudioApplication app(o);
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QString why;
    QVERIFY2(m_armband->connectAndCalibrate(*window.emgPanel(), &why), qPrintable(why));
    QVERIFY(window.startSession());
    ui::SessionController& c = window.controller();
    QTRY_VERIFY_WITH_TIMEOUT(c.status().step >= 60, 10000);
    QCOMPARE(c.status().state, SessionState::kRunning);  // no stale pause on a healthy stream
    const std::int64_t beforeStall = c.status().step;
    QVERIFY(m_armband->bluez().command("stall"));
    QTRY_VERIFY_WITH_TIMEOUT(c.status().state == SessionState::kPaused, 2000);
    const std::int64_t pausedAt = c.status().step;
    const QString reason = QString::fromStdString(c.status().pauseReason);
    QVERIFY2(pausedAt - beforeStall <= 12,
             qPrintable(QString("paused %1 steps after the stall").arg(pausedAt - beforeStall)));
    QVERIFY2(reason.startsWith("no EMG for 0."), qPrintable(reason));
    qInfo("stall: paused %lld steps after it: %s", static_cast<long long>(pausedAt - beforeStall),
          qPrintable(reason));
    QTest::qWait(400);  // the stall lasts about half a second, less than the link's watchdog
    QVERIFY(m_armband->bluez().command("stall off"));
    QTest::qWait(150);
    QVERIFY(c.resume());
    QTRY_VERIFY_WITH_TIMEOUT(c.status().step >= pausedAt + 30, 10000);
    c.stop();
    const std::int64_t runId = c.runId();

    std::vector<std::int64_t> stale;
    for (const StepRecord& r : app.database()->steps(runId))
      if (r.emgStale) stale.push_back(r.step);
    QVERIFY2(stale.size() == 1, qPrintable(QString("%1 stale steps").arg(stale.size())));
    QVERIFY(stale.front() >= beforeStall && stale.front() < pausedAt);
    const std::vector<store::RunNote> notes = app.database()->notes(runId);
    QCOMPARE(notes.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(notes[0].note), "paused: " + reason);
    QCOMPARE(notes[0].step, pausedAt);
    QCOMPARE(notes[1].note, std::string("resumed"));
    QCOMPARE(notes[1].step, pausedAt);

    const std::filesystem::path out = (dir + "/export").toStdString();
    store::exportStudy(*app.database(), 0, out, false);
    const CsvTable exported = readCsvFile(out / "notes.csv");
    QCOMPARE(exported.rows.size(), std::size_t(2));
    const std::size_t step = exported.column("step", "test"),
                      note = exported.column("note", "test");
    QCOMPARE(exported.rows[0][step], std::to_string(pausedAt));
    QCOMPARE(QString::fromStdString(exported.rows[0][note]), "paused: " + reason);
    QCOMPARE(exported.rows[1][note], std::string("resumed"));
  }
};

QTEST_MAIN(LiveFaultsTest)
#include "test_live_faults.moc"
