// The application object: what closing each window means during a run, what --review and a
// refused start do, and that the status bar tells the truth about what was saved.
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "core/store/study_database.h"
#include "tests/ui/modal_answer.h"
#include "ui/application/studio_application.h"
#include "ui/main_window/main_window.h"
#include "ui/review/review_window.h"
#include "ui/study/study_runner.h"

using namespace acrl;

namespace {

// Answers the next modal message box once it is open: runs `inspect` on it first (the run's
// state while the question is on screen), then clicks the button whose text is `answer`.
void answerNextBox(const QString& answer, std::function<void(QMessageBox&)> inspect = {}) {
  test::whenModal([answer, inspect](QWidget& modal) {
    auto* box = qobject_cast<QMessageBox*>(&modal);
    if (!box) return;
    if (inspect) inspect(*box);
    for (QAbstractButton* b : box->buttons())
      if (b->text().remove('&') == answer) {
        b->click();
        return;
      }
    box->reject();
  });
}

// Answers the next message box OK, keeping its text in `text`.
void keepNextBoxText(QString& text) {
  answerNextBox("OK", [&text](QMessageBox& box) { text = box.text(); });
}

// Starts an application with `o`; true when the start fails. The message box it shows is
// answered OK, its text kept in `shown`.
bool refusesToStart(const ui::StudioOptions& o, QString& shown) {
  keepNextBoxText(shown);
  ui::StudioApplication app(o);
  return !app.start();
}

QString storeLabelText(ui::MainWindow& window) {
  for (QLabel* l : window.statusBar()->findChildren<QLabel*>())
    if (l->text().startsWith("Saved") || l->text().startsWith("NOT SAVING")) return l->text();
  return {};
}

}  // namespace

class StudioApplicationTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  int m_case = 0;

  ui::StudioOptions options() {
    ++m_case;
    ui::StudioOptions o;
    o.databasePath = m_dir.filePath(QString("study-%1.sqlite").arg(m_case));
    o.consentPath = m_dir.filePath(QString("consent-%1.sqlite").arg(m_case));
    o.conditionCode = "CF";
    return o;
  }

  static void waitForSteps(ui::MainWindow& window, std::int64_t n) {
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().status().step >= n, 20000);
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
  }

  // Item 2: closing the main window mid-run asks, and the run is paused while it asks.
  void closingTheMainWindowDuringARunPausesAndAsks() {
    ui::StudioApplication app(options());
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    waitForSteps(window, 10);
    SessionState asked = SessionState::kReady;
    std::int64_t stepWhenAsked = -1;
    answerNextBox("Keep running", [&](QMessageBox&) {
      asked = window.controller().status().state;
      stepWhenAsked = window.controller().status().step;
    });
    QVERIFY(!window.close());  // the answer keeps the application open
    QCOMPARE(asked, SessionState::kPaused);
    QVERIFY(window.isVisible());
    QCOMPARE(window.controller().status().state, SessionState::kRunning);  // resumed
    waitForSteps(window, stepWhenAsked + 5);
  }

  // Item 2: agreeing stops the run, saves it as aborted, and closes every window with it.
  void quittingDuringARunStopsItAndClosesEveryWindow() {
    ui::StudioApplication app(options());
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    app.openStudyRunner();
    QPointer<ui::StudyRunner> runner = app.studyRunner();
    QVERIFY(runner && runner->isVisible());
    QVERIFY(window.startSession());
    waitForSteps(window, 10);
    QSignalSpy finished(&app, &ui::StudioApplication::finished);
    answerNextBox("Stop the run");
    QVERIFY(window.close());
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY(runner.isNull());  // no runner left to start a part nobody sees
    QVERIFY(!window.isVisible());
    QCOMPARE(window.controller().status().state, SessionState::kStopped);
    const std::vector<store::RunRow> runs = app.database()->runs(0);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].status, store::RunStatus::kAborted);
    QVERIFY(runs[0].stepsLogged >= 10);
  }

  // Item 2: closing the study runner during a part asks too, instead of aborting the run.
  void closingTheRunnerDuringARunAsksFirst() {
    ui::StudioApplication app(options());
    QVERIFY(app.start());
    app.openStudyRunner();
    QPointer<ui::StudyRunner> runner = app.studyRunner();
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    waitForSteps(window, 5);
    answerNextBox("Keep running");
    QVERIFY(!runner->close());
    QVERIFY(!runner.isNull());
    QCOMPARE(window.controller().status().state, SessionState::kRunning);
    window.controller().stop();
  }

  // Item 9: the Stop confirmation holds the run while it is open.
  void theStopQuestionPausesTheRun() {
    ui::StudioApplication app(options());
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    waitForSteps(window, 5);
    SessionState asked = SessionState::kReady;
    answerNextBox("No", [&](QMessageBox&) { asked = window.controller().status().state; });
    window.stopSession();
    QCOMPARE(asked, SessionState::kPaused);
    QCOMPARE(window.controller().status().state, SessionState::kRunning);
    answerNextBox("Yes");
    window.stopSession();
    QCOMPARE(window.controller().status().state, SessionState::kStopped);
  }

  // Item 7: after Stop the status bar gives the steps that are in the database, not 0.
  void theStatusBarSaysWhatWasSavedAfterStop() {
    ui::StudioApplication app(options());
    QVERIFY(app.start());
    ui::MainWindow& window = *app.mainWindow();
    QVERIFY(window.startSession());
    waitForSteps(window, 40);
    window.controller().stop();
    QTRY_COMPARE(window.controller().status().state, SessionState::kStopped);
    QTest::qWait(300);  // a status refresh
    const std::vector<store::RunRow> runs = app.database()->runs(0);
    QCOMPARE(runs.size(), std::size_t(1));
    QVERIFY(runs[0].stepsLogged >= 40);
    QCOMPARE(storeLabelText(window), QString("Saved: %1 steps").arg(runs[0].stepsLogged));
  }

  // Item 8: --review opens the review window alone and creates no database or consent store.
  void reviewOpensOnlyTheReviewWindowAndCreatesNothing() {
    const QString reviewed = m_dir.filePath("reviewed.sqlite");
    { store::StudyDatabase db(reviewed.toStdString()); }
    ui::StudioOptions o = options();
    o.reviewPath = reviewed;
    ui::StudioApplication app(o);
    QVERIFY(app.start());
    QVERIFY(app.mainWindow() == nullptr);
    QVERIFY(app.reviewWindow() && app.reviewWindow()->isVisible());
    QVERIFY(!QFile::exists(o.databasePath));
    QVERIFY(!QFile::exists(o.consentPath));
    QSignalSpy finished(&app, &ui::StudioApplication::finished);
    app.reviewWindow()->close();
    QTRY_COMPARE(finished.count(), 1);  // closing the only window ends the application
  }

  // Item 9: a start that cannot go on says why in a message box, not only on stderr.
  void aRefusedStartShowsAMessageBox() {
    ui::StudioOptions o = options();
    o.paramsFile = m_dir.filePath("missing-params.txt");
    QString shown;
    QVERIFY(refusesToStart(o, shown));
    QVERIFY2(shown.contains("missing-params.txt"), qPrintable(shown));
  }

  // Item 9: --consent equal to --database is refused with a message of its own.
  void theConsentStoreCannotBeTheStudyDatabase() {
    const QString same = m_dir.filePath("same.sqlite");
    const ui::StudioCommandLine line =
        ui::parseStudioCommandLine({"acrl-studio", "--database", same, "--consent", same});
    QVERIFY(line.error.contains("consent records need a file of their own"));
    QString shown;
    keepNextBoxText(shown);
    QCOMPARE(ui::refuseCommandLine(line.error), 2);
    QVERIFY2(shown.contains("consent records need a file of their own"), qPrintable(shown));
  }

  // The Simbody item: the application's sessions run the simulated Nao unless told otherwise,
  // and --set changes a parameter for this start only.
  void sessionsRunTheSimbodyArmUnlessTheParametersChooseAnother() {
    {
      ui::StudioApplication app(options());
      QVERIFY(app.start());
      QCOMPARE(app.mainWindow()->parameters().arm, std::string("simbody"));
    }
    ui::StudioOptions o = options();
    o.parameterSets = {"arm=kinematic", "steps=300"};
    ui::StudioApplication app(o);
    QVERIFY(app.start());
    QCOMPARE(app.mainWindow()->parameters().arm, std::string("kinematic"));
    QCOMPARE(app.mainWindow()->parameters().steps, std::int64_t(300));
    QVERIFY(app.mainWindow()->startSession());
    waitForSteps(*app.mainWindow(), 3);
    app.mainWindow()->controller().stop();
    QCOMPARE(app.database()->runs(0).at(0).info.arm, std::string("kinematic"));
  }

  // A --set that the parameters refuse stops the start with a message.
  void anUnusableSetIsRefusedWithAMessage() {
    ui::StudioOptions o = options();
    o.parameterSets = {"steps=-5"};
    QString shown;
    QVERIFY(refusesToStart(o, shown));
    QVERIFY2(shown.contains("steps"), qPrintable(shown));
  }

  // Item 9: --help and --version are text only.
  void helpAndVersionAskForTextOnly() {
    const ui::StudioCommandLine help = ui::parseStudioCommandLine({"acrl-studio", "--help"});
    QVERIFY(help.error.isEmpty());
    QVERIFY(help.text.contains("--database"));
    QVERIFY(help.text.contains("--set"));
    QVERIFY(help.text.contains("--review"));
    char a0[] = "acrl-studio", a1[] = "--version", a2[] = "--seed";
    char* withVersion[] = {a0, a1};
    char* withoutText[] = {a0, a2};
    QVERIFY(ui::asksForTextOnly(2, withVersion));
    QVERIFY(!ui::asksForTextOnly(2, withoutText));
  }
};

QTEST_MAIN(StudioApplicationTest)
#include "test_studio_application.moc"
