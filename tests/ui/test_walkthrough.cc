// One whole participant through the real application, as the experimenter and the participant
// live it: a study created, a participant enrolled, consent taken, the mock armband scanned,
// connected and calibrated, a practice, the three parts with their instructions and breaks,
// the comments, done. At each state it checks what the main window, the study runner and the
// participant's window show, and saves a screenshot. Then it replays the faults that used to
// ruin a session: instructions during a run, presses while paused, a duplicate shortcut, and
// quitting mid-session.
//
// The parts are short (--set steps=300, 9 s each); the practice keeps its two minutes and is
// stopped early by the experimenter, as a pilot would.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QElapsedTimer>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/randomizer.h"
#include "tests/device/mock_armband.h"
#include "tests/ui/modal_answer.h"
#include "ui/application/studio_application.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/feedback_pad/feedback_pad.h"
#include "ui/i18n/translations.h"
#include "ui/main_window/main_window.h"
#include "ui/preferences/key_capture_edit.h"
#include "ui/preferences/preferences_dialog.h"
#include "ui/study/study_runner.h"

using namespace acrl;

namespace {

constexpr int kPartSteps = 300;

// Runs `act` on the next modal dialog once it is open (the study runner's dialogs, the
// questions of the application), from the event loop that the dialog's exec() runs.
// A message box that no step of the walk expects is a failure of the walk: it is recorded and
// dismissed, so that the test ends instead of waiting for a click.
QStringList g_unexpected;

void watchForUnexpectedBoxes() {
  auto* watch = new QTimer(qApp);
  watch->setInterval(1000);
  QObject::connect(watch, &QTimer::timeout, [] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || test::pendingModalAnswers() > 0) return;
    g_unexpected << box->text();
    qWarning("unexpected message box: %s", qPrintable(box->text()));
    box->reject();
  });
  watch->start();
}

// Clicks the button of `role` on the message box, or fails the test.
void answerBox(QWidget& modal, QMessageBox::ButtonRole role) {
  QVERIFY2(test::clickBoxButton(modal, role), "a message box with that button was expected");
}

// The language of the walk: ACRL_WALKTHROUGH_LANGUAGE (en, fr, de), English by default.
QString walkLanguage() {
  const QString chosen = qEnvironmentVariable("ACRL_WALKTHROUGH_LANGUAGE");
  return chosen.isEmpty() ? QString("en") : chosen;
}

template <typename T>
T* child(QWidget* parent, const char* name) {
  T* found = parent ? parent->findChild<T*>(QString::fromLatin1(name)) : nullptr;
  if (!found) qWarning("no %s named %s", T::staticMetaObject.className(), name);
  return found;
}

}  // namespace

class WalkthroughTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<test::MockArmband> m_armband;
  std::unique_ptr<ui::StudioApplication> m_app;
  int m_shot = 0;
  std::map<std::int64_t, qint64> m_partWallMs;  // each part's run: from its start to its end

  ui::MainWindow& main() { return *m_app->mainWindow(); }
  ui::StudyRunner& runner() { return *m_app->studyRunner(); }
  ui::ParticipantWindow* participant() { return main().participantWindow(); }
  SessionState state() { return main().controller().status().state; }

  // Saves the runner, the main window and the participant's window as they are now.
  void screenshot(const QString& name) {
    QTest::qWait(100);  // the layouts and the plots catch up with the last change, as on screen
    const QString prefix = QString(ACRL_SCREENSHOT_DIR "/walkthrough-%1-%2-%3")
                               .arg(walkLanguage())
                               .arg(++m_shot, 2, 10, QChar('0'))
                               .arg(name);
    // one window at a time, grabbed then saved, with the event loop running in between: the
    // GUI thread carries the armband's samples, and a live session pauses itself when they are
    // more than 150 ms old (kEmgStaleLimit); three grabs and PNGs in one go took 124 ms here
    std::vector<std::pair<QPixmap, QString>> shots;
    const auto take = [&](QWidget& window, const char* suffix) {
      shots.emplace_back(window.grab(), prefix + suffix);
      QTest::qWait(20);
    };
    take(runner(), "-runner.png");
    if (state() == SessionState::kRunning) take(main(), "-main.png");
    if (participant()) take(*participant(), "-participant.png");
    for (const auto& [pixmap, path] : shots) {
      QVERIFY(pixmap.save(path));
      QTest::qWait(20);
    }
  }

  void click(const char* name) {
    auto* button = child<QAbstractButton>(runner().currentPage(), name);
    QVERIFY(button);
    QVERIFY2(button->isEnabled(), qPrintable(QString("%1 is disabled: %2").arg(name, whyText())));
    button->click();
  }
  QString whyText() {
    auto* why = runner().currentPage()->findChild<QLabel*>("why");
    return why ? why->text() : QString();
  }
  bool enabled(const char* name) {
    auto* button = runner().currentPage()->findChild<QAbstractButton*>(name);
    return button && button->isEnabled();
  }

  void startApplication() {
    ui::StudioOptions o;
    o.databasePath = m_dir.filePath("study.sqlite");
    o.consentPath = m_dir.filePath("consent.sqlite");
    o.emgSource = "myo";
    o.language = walkLanguage();
    o.parameterSets = {QString("steps=%1").arg(kPartSteps)};
    m_app = std::make_unique<ui::StudioApplication>(o);
    QVERIFY(m_app->start());
    QVERIFY(QTest::qWaitForWindowExposed(&main()));
    auto* runStudy = main().findChild<QAction*>("runStudyAction");
    QVERIFY(runStudy);
    runStudy->trigger();
    QVERIFY(m_app->studyRunner() && runner().isVisible());
  }

  void createStudy() {
    QCOMPARE(runner().page(), ui::StudyRunner::kStudy);
    QVERIFY(!enabled("studyNext"));  // no study yet: Next says why instead of doing nothing
    QVERIFY(!whyText().isEmpty());
    test::whenModal([](QWidget& dialog) {
      auto* ok = child<QPushButton>(&dialog, "newStudyOk");
      QVERIFY(ok && !ok->isEnabled());  // no name, no study
      child<QLineEdit>(&dialog, "studyName")->setText("Walk-through");
      child<QLineEdit>(&dialog, "studySeed")->setText("2017");
      QVERIFY(ok->isEnabled());
      ok->click();
    });
    click("newStudy");
    QTRY_VERIFY(enabled("studyNext"));
    screenshot("study");
    click("studyNext");
    QCOMPARE(runner().page(), ui::StudyRunner::kParticipant);
  }

  void enrolAndConsent() {
    test::whenModal([](QWidget& dialog) {
      auto* input = qobject_cast<QInputDialog*>(&dialog);
      QVERIFY(input);
      input->setTextValue("walk-through slot");
      input->accept();
    });
    click("enrol");
    QTRY_VERIFY(runner().participantId() != 0);
    screenshot("participant");
    click("participantNext");
    QCOMPARE(runner().page(), ui::StudyRunner::kConsent);
    QVERIFY(!enabled("consentNext"));  // the consent gate
    test::whenModal([](QWidget& dialog) {
      child<QLineEdit>(&dialog, "consentName")->setText("Zebedee Quokkafeather");
      for (QCheckBox* box : dialog.findChildren<QCheckBox*>()) box->setChecked(true);
      auto* ok = child<QPushButton>(&dialog, "consentOk");
      QVERIFY(ok && ok->isEnabled());
      ok->click();
    });
    click("consentShow");
    QTRY_VERIFY(runner().hasValidConsent());
    screenshot("consent");
    click("consentNext");
    QCOMPARE(runner().page(), ui::StudyRunner::kArmband);
  }

  void armband() {
    ui::EmgSourcePanel* panel = main().emgPanel();
    QVERIFY(panel->myoChoice()->isEnabled());  // the page chose a condition that uses the armband
    QVERIFY(!enabled("armbandNext"));
    QString why;
    QVERIFY2(m_armband->connectAndCalibrate(*panel, &why), qPrintable(why));
    QTRY_VERIFY_WITH_TIMEOUT(enabled("armbandNext"), 5000);
    screenshot("armband");
    click("armbandNext");
    QCOMPARE(runner().page(), ui::StudyRunner::kPractice);
  }

  void practice() {
    click("practiceRun");
    QTRY_COMPARE(state(), SessionState::kRunning);
    QVERIFY(!participant()->showingMessage());  // the robot, from the first step
    QVERIFY(!enabled("practiceRun"));
    QTest::qWait(1500);
    screenshot("practice-running");
    // the experimenter ends the practice early; the question holds the run
    test::whenModal([](QWidget& box) { answerBox(box, QMessageBox::YesRole); });
    main().stopSession();
    QTRY_COMPARE(state(), SessionState::kStopped);
    QTRY_VERIFY(enabled("practiceAgain") && enabled("practiceContinue"));
    screenshot("practice-done");
    click("practiceContinue");
    QCOMPARE(runner().page(), ui::StudyRunner::kParts);
  }

  // One part: instructions on the participant's window, then the run with the robot in view.
  void part(int position, const std::function<void()>& duringRun = {}) {
    QVERIFY2(!enabled("startPart"), "a part must not start before its instructions");
    // the part's wall time, for the raw-EMG bound, counts from before the instructions: a
    // screenshot blocks the GUI thread, and the samples the armband sent meanwhile arrive
    // (and are stored) once the run has started
    QElapsedTimer wall;
    wall.start();
    click("showInstructions");
    QTRY_VERIFY(participant()->showingMessage());
    QVERIFY(participant()->messageText().size() > 40);
    screenshot(QString("part%1-instructions").arg(position + 1));
    click("startPart");
    QTRY_COMPARE(state(), SessionState::kRunning);
    const std::int64_t runId = main().controller().runId();
    QVERIFY(!participant()->showingMessage());
    QVERIFY(participant()->armView()->isVisible());
    auto* partState = child<QLabel>(runner().currentPage(), "partState");
    QTRY_VERIFY(partState->text().contains(':'));  // the time left, m:ss
    if (duringRun) duringRun();
    QTest::qWait(1500);  // a second and a half of the part on every window
    screenshot(QString("part%1-running").arg(position + 1));
    QTRY_VERIFY_WITH_TIMEOUT(state() == SessionState::kFinished, 30000);
    m_partWallMs[runId] = wall.elapsed();
    if (position < 2) {
      QTRY_VERIFY(participant()->showingMessage());  // the break screen
      screenshot(QString("part%1-break").arg(position + 1));
    }
  }

  // Every raw 200 Hz sample of the armband is stored with the part it controlled: at least 99 %
  // of 200 Hz × the part's 9 s, at most 200 Hz × its wall time (pauses and the instructions
  // included) + 1 %, in
  // contiguous sample indices (the mock loses none). F simulates its control: no raw EMG.
  void checkRawEmg(const store::RunRow& run) {
    const std::vector<store::EmgRow> emg = m_app->database()->emg(run.id);
    if (run.info.condition == "F") {
      QCOMPARE(emg.size(), std::size_t(0));
      return;
    }
    const double least = 0.99 * 200.0 * kPartSteps * 0.030;
    const double most = 1.01 * 200.0 * (m_partWallMs.at(run.id) / 1000.0);
    QVERIFY2(
        emg.size() >= least && emg.size() <= most,
        qPrintable(QString("%1 samples, expected %2 to %3").arg(emg.size()).arg(least).arg(most)));
    QCOMPARE(emg.back().sampleIndex - emg.front().sampleIndex + 1,
             static_cast<std::int64_t>(emg.size()));
  }

  // Fault 1: neither the instructions nor F11 nor pause/resume take the robot away mid-run.
  void instructionsCannotCoverALiveRun() {
    QVERIFY(!enabled("showInstructions"));
    QVERIFY(!runner().showInstructions());
    auto* f11 = main().findChild<QAction*>("participantWindowAction");
    QVERIFY(f11);
    f11->trigger();
    main().togglePause();
    QTRY_COMPARE(state(), SessionState::kPaused);
    QVERIFY(!participant()->showingMessage());
    main().togglePause();
    QTRY_COMPARE(state(), SessionState::kRunning);
    QVERIFY(!participant()->showingMessage());
  }

  // Fault 4: presses while paused are refused: not applied, not lit, noted with their time.
  void pressesWhilePausedAreRefused() {
    main().togglePause();
    QTRY_COMPARE(state(), SessionState::kPaused);
    const int countBefore = main().controller().metrics().feedbackCount();
    for (int i = 0; i < 2; ++i) {
      participant()->pad()->findChild<QPushButton*>("rewardButton")->click();
      QVERIFY(!participant()->pad()->isLit(ui::FeedbackPad::Button::kReward));
      QVERIFY(!participant()->pad()->isLit(ui::FeedbackPad::Button::kPunish));
    }
    main().togglePause();
    QTRY_COMPARE(state(), SessionState::kRunning);
    QTest::qWait(300);
    QCOMPARE(main().controller().metrics().feedbackCount(), countBefore);
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(ui::installTranslations(walkLanguage()));
    if (const QString why = test::MockArmband::unavailable(); !why.isEmpty()) {
      if (qEnvironmentVariableIsSet("CI")) QFAIL(qPrintable("the mock armband " + why));
      QSKIP(qPrintable("the mock armband " + why));
    }
    m_armband = std::make_unique<test::MockArmband>();
    QVERIFY(m_dir.isValid());
    watchForUnexpectedBoxes();
  }

  void aWholeParticipant() {
    startApplication();
    createStudy();
    enrolAndConsent();
    armband();
    practice();
    const std::int64_t participantId = runner().participantId();
    const store::ParticipantRow p = m_app->database()->participant(participantId);
    for (int position = 0; position < 3; ++position) {
      const std::string code = conditionOrders()[p.conditionOrder][position];
      const bool feedback = code != "C";
      if (position == 0)
        part(position, [this] { instructionsCannotCoverALiveRun(); });
      else if (feedback)
        part(position, [this] { pressesWhilePausedAreRefused(); });
      else
        part(position);
    }
    QTRY_COMPARE(runner().page(), ui::StudyRunner::kComments);
    child<QPlainTextEdit>(runner().currentPage(), "comments")->setPlainText("The robot was slow.");
    screenshot("comments");
    click("saveComments");
    QTRY_COMPARE(runner().page(), ui::StudyRunner::kDone);
    screenshot("done");

    // what the study database holds: three complete parts of 300 steps, the practice aborted
    int complete = 0, practices = 0;
    for (const store::RunRow& r : m_app->database()->participantRuns(participantId)) {
      QCOMPARE(r.info.participantId, participantId);
      if (r.info.kind == store::RunKind::kPractice) {
        ++practices;
        QCOMPARE(r.status, store::RunStatus::kAborted);
        continue;
      }
      QCOMPARE(r.status, store::RunStatus::kComplete);
      QCOMPARE(r.stepsLogged, std::int64_t(kPartSteps));
      QCOMPARE(r.info.arm, std::string("simbody"));
      // the participant's own EMG in C and C+F; F simulates the control signal
      QCOMPARE(r.info.emgSource.substr(0, 3), std::string(r.info.condition == "F" ? "sim" : "myo"));
      checkRawEmg(r);
      ++complete;
    }
    QCOMPARE(complete, 3);
    QCOMPARE(m_app->database()->participant(participantId).status, std::string("complete"));
  }

  // Fault 3: Preferences refuses the same key for REWARD and PUNISH, and Esc is no shortcut.
  void aDuplicateShortcutIsRefused() {
    auto* preferences = main().findChild<QAction*>("preferencesAction");
    QVERIFY(preferences);
    QString problem;
    bool okEnabled = true;
    test::whenModal([&](QWidget& dialog) {
      auto* prefs = qobject_cast<ui::PreferencesDialog*>(&dialog);
      QVERIFY(prefs);
      const QKeySequence reward = prefs->rewardKey();
      prefs->punishEdit()->setFocus();
      QTest::keyClick(prefs->punishEdit(), static_cast<Qt::Key>(reward[0].key()));
      prefs->okButton()->click();  // refused: the dialog stays
      QVERIFY(prefs->isVisible());
      problem = prefs->problemLabel()->text();
      okEnabled = prefs->isVisible();
      QTest::keyClick(prefs->punishEdit(), Qt::Key_Escape);  // cancels, is no shortcut
    });
    preferences->trigger();
    QVERIFY(okEnabled);
    QVERIFY(!problem.isEmpty());
    if (walkLanguage() == "en")
      QVERIFY2(problem.contains("REWARD") && problem.contains("PUNISH"), qPrintable(problem));
    QCOMPARE(QSettings().value("feedback/punishKey").toString(), QString());
  }

  // Fault 2: quitting mid-part asks with the run paused; agreeing saves it as aborted, closes
  // every window, and the participant resumes at that part later.
  void quittingMidSessionAsksAndLosesNothing() {
    runner().findChild<QAbstractButton*>("nextParticipant")->click();
    QCOMPARE(runner().page(), ui::StudyRunner::kParticipant);
    enrolAndConsent();
    QTRY_VERIFY(enabled("armbandNext"));  // the armband is still calibrated
    click("armbandNext");
    click("practiceContinue");
    click("showInstructions");
    click("startPart");
    QTRY_COMPARE(state(), SessionState::kRunning);
    QTest::qWait(1000);
    const std::int64_t participantId = runner().participantId();
    SessionState whileAsked = SessionState::kReady;
    test::whenModal([&](QWidget& box) {
      whileAsked = state();
      answerBox(box, QMessageBox::RejectRole);  // keep running
    });
    QVERIFY(!main().close());
    QCOMPARE(whileAsked, SessionState::kPaused);
    QCOMPARE(state(), SessionState::kRunning);
    QPointer<ui::StudyRunner> runnerWindow = m_app->studyRunner();
    QSignalSpy finished(m_app.get(), &ui::StudioApplication::finished);
    test::whenModal([](QWidget& box) { answerBox(box, QMessageBox::DestructiveRole); });  // stop
    QVERIFY(main().close());
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY(runnerWindow.isNull());
    QVERIFY(!participant() || !participant()->isVisible());
    QCOMPARE(m_app->database()->nextPosition(participantId), 0);  // resumes at part 1
    bool aborted = false;
    for (const store::RunRow& r : m_app->database()->participantRuns(participantId))
      aborted |= r.info.orderPosition == 0 && r.status == store::RunStatus::kAborted;
    QVERIFY(aborted);
  }

  void cleanup() { QVERIFY2(g_unexpected.isEmpty(), qPrintable(g_unexpected.join("\n"))); }
  void cleanupTestCase() { m_app.reset(); }
};

QTEST_MAIN(WalkthroughTest)
#include "test_walkthrough.moc"
