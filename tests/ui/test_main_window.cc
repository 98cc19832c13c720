// The experimenter's window during live sessions: a click or a shortcut adds exactly one
// press to the next step's record, the buttons follow the condition, pause/resume keeps the
// step indices contiguous, and a screenshot of a running demo session is saved.
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>

#include "core/store/study_database.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/live_plots/live_plots.h"
#include "ui/main_window/main_window.h"

using namespace acrl;

namespace {

// Collects every batch the window's controller hands out.
struct Collected {
  std::vector<StepRecord> records;
  std::vector<PressEvent> presses;
};

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<ui::MainWindow> m_window;
  Collected m_seen;

  void open(const QString& condition) {
    m_seen = {};
    ui::MainWindowOptions options;
    options.conditionCode = condition;
    options.version = "test";
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    connect(&m_window->controller(), &ui::SessionController::batch, this,
            [this](const std::vector<StepRecord>& r, const std::vector<PressEvent>& p) {
              m_seen.records.insert(m_seen.records.end(), r.begin(), r.end());
              m_seen.presses.insert(m_seen.presses.end(), p.begin(), p.end());
            });
    m_window->show();
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
  }

  void waitForSteps(std::size_t n) { QTRY_VERIFY_WITH_TIMEOUT(m_seen.records.size() >= n, 20000); }

  // The steps carrying presses of `value`, and the presses' applied steps.
  static std::vector<std::int64_t> stepsWithPresses(const std::vector<StepRecord>& records) {
    std::vector<std::int64_t> steps;
    for (const StepRecord& r : records)
      if (r.pressCount > 0) steps.push_back(r.step);
    return steps;
  }

  // The run's notes, as an export reader finds them in the study database.
  QStringList runNotes(std::int64_t runId) {
    QStringList notes;
    {
      QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "notes-reader");
      db.setDatabaseName(m_dir.filePath("study.sqlite"));
      if (!db.open()) return notes;
      QSqlQuery q(db);
      q.prepare("SELECT note FROM run_notes WHERE run_id = ? ORDER BY id");
      q.addBindValue(QVariant::fromValue<qlonglong>(runId));
      q.exec();
      while (q.next()) notes << q.value(0).toString();
    }
    QSqlDatabase::removeDatabase("notes-reader");
    return notes;
  }

  static double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

  void checkOnePressOnTheNextStep(double value, const std::function<void()>& press) {
    open("CF");
    QVERIFY(m_window->startSession());
    waitForSteps(5);
    const std::int64_t stepsBefore = m_window->controller().status().step;
    press();
    waitForSteps(static_cast<std::size_t>(stepsBefore + 5));
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
    QTest::qWait(60);  // the last batch
    const auto steps = stepsWithPresses(m_seen.records);
    QCOMPARE(steps.size(), std::size_t(1));
    const StepRecord& r = m_seen.records.at(static_cast<std::size_t>(steps[0]));
    QCOMPARE(r.pressCount, 1);
    QCOMPARE(r.presses, value);
    // made while step stepsBefore - 1 or stepsBefore was under way: it counts on the next one
    QVERIFY2(r.step >= stepsBefore - 1 && r.step <= stepsBefore + 1,
             qPrintable(QString::number(r.step)));
    QCOMPARE(m_seen.presses.size(), std::size_t(1));
    QCOMPARE(m_seen.presses[0].appliedStep, r.step);
    QVERIFY(!m_seen.presses[0].simulated);
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_db = std::make_unique<store::StudyDatabase>(m_dir.filePath("study.sqlite").toStdString());
  }
  void cleanup() { m_window.reset(); }

  void clickingRewardAddsOnePlusOnePressToTheNextStep() {
    checkOnePressOnTheNextStep(
        1.0, [this] { QTest::mousePress(m_window->pad()->rewardButton(), Qt::LeftButton); });
    QTest::mouseRelease(m_window->pad()->rewardButton(), Qt::LeftButton);
  }

  void clickingPunishAddsOneMinusHalfPressToTheNextStep() {
    checkOnePressOnTheNextStep(
        -0.5, [this] { QTest::mouseClick(m_window->pad()->punishButton(), Qt::LeftButton); });
  }

  void theRewardShortcutCountsLikeAClick() {
    checkOnePressOnTheNextStep(1.0, [this] {
      QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
      QTest::keyClick(m_window.get(), Qt::Key_F);
    });
  }

  void thePunishShortcutCountsLikeAClick() {
    checkOnePressOnTheNextStep(-0.5, [this] {
      QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
      QTest::keyClick(m_window.get(), Qt::Key_D);
    });
  }

  void buttonsAreDisabledWithoutHumanFeedback() {
    open("C");
    QVERIFY(!m_window->pad()->rewardButton()->isEnabled());
    QVERIFY(!m_window->pad()->punishButton()->isEnabled());
    m_window->conditionBox()->setCurrentIndex(m_window->conditionBox()->findData("simC"));
    QVERIFY(!m_window->pad()->rewardButton()->isEnabled());
    m_window->conditionBox()->setCurrentIndex(m_window->conditionBox()->findData("F"));
    QVERIFY(m_window->pad()->rewardButton()->isEnabled());
    QVERIFY(m_window->pad()->punishButton()->isEnabled());
    // and in C the shortcuts reach nothing: not the pad, not the run (not even as a refused
    // press). The window must be active, or the keys would go nowhere whatever the condition.
    m_window->conditionBox()->setCurrentIndex(m_window->conditionBox()->findData("C"));
    QVERIFY(m_window->startSession());
    waitForSteps(3);
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    QSignalSpy padPresses(m_window->pad(), &ui::FeedbackPad::pressed);
    QTest::keyClick(m_window.get(), Qt::Key_F);
    QTest::keyClick(m_window.get(), Qt::Key_D);
    waitForSteps(8);
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
    QTest::qWait(60);  // the last batch
    QCOMPARE(padPresses.count(), 0);
    QVERIFY(stepsWithPresses(m_seen.records).empty());
    QVERIFY(m_seen.presses.empty());
    // the same key in the same window, in F, does reach the pad: the keys were delivered
    m_window->conditionBox()->setCurrentIndex(m_window->conditionBox()->findData("F"));
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    QTest::keyClick(m_window.get(), Qt::Key_F);
    QCOMPARE(padPresses.count(), 1);
  }

  void pauseAndResumeKeepTheStepsContiguous() {
    open("simCF");
    QVERIFY(m_window->startSession());
    waitForSteps(10);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kPaused);
    QTest::qWait(200);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kRunning);
    waitForSteps(40);
    m_window->controller().stop();
    for (std::size_t t = 0; t < m_seen.records.size(); ++t)
      QCOMPARE(m_seen.records[t].step, static_cast<std::int64_t>(t));
  }

  void pressesWhilePausedAreRefusedUnlitUncountedAndNoted() {
    open("F");
    const auto started = std::chrono::steady_clock::now();
    QVERIFY(m_window->startSession());
    waitForSteps(10);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kPaused);
    QTest::qWait(60);  // the last batch before the pause
    const double pausedAfterS = 0.030 * static_cast<double>(m_window->controller().status().step);
    ui::FeedbackPad* pad = m_window->pad();
    for (int n = 0; n < 2; ++n) {
      QTest::mouseClick(pad->rewardButton(), Qt::LeftButton);
      QVERIFY2(!pad->isLit(ui::FeedbackPad::Button::kReward), "a refused press flashed");
    }
    const double pressedBeforeS = secondsSince(started);
    QTest::qWait(100);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kRunning);
    const std::size_t resumedAt = m_seen.records.size();
    waitForSteps(resumedAt + 20);
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
    QTest::qWait(60);
    // not applied at the resume, not counted, not in the presses
    QVERIFY(stepsWithPresses(m_seen.records).empty());
    for (const StepRecord& r : m_seen.records) QCOMPARE(r.rewardHuman, 0.0);
    QVERIFY(m_seen.presses.empty());
    QCOMPARE(m_window->controller().metrics().feedbackCount(), std::int64_t(0));
    // on the run's record: the pause, two refused presses, each with its time in the pause,
    // and the resume
    QStringList notes = runNotes(m_window->controller().runId());
    QCOMPARE(notes.size(), 4);
    QCOMPARE(notes.takeFirst(), QString("paused by the experimenter"));
    QCOMPARE(notes.takeLast(), QString("resumed"));
    for (const QString& note : notes) {
      QVERIFY2(note.startsWith("press refused while paused: value +1, press_time_s "),
               qPrintable(note));
      const double timeS = note.section(' ', -1).toDouble();
      QVERIFY2(timeS >= pausedAfterS && timeS <= pressedBeforeS, qPrintable(note));
    }
  }

  void aPressAfterTheResumeLightsThePadAndCounts() {
    open("F");
    QVERIFY(m_window->startSession());
    waitForSteps(5);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kPaused);
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kRunning);
    QTest::mouseClick(m_window->pad()->punishButton(), Qt::LeftButton);
    QVERIFY(m_window->pad()->isLit(ui::FeedbackPad::Button::kPunish));
    QVERIFY(!m_window->pad()->isLit(ui::FeedbackPad::Button::kReward));
    waitForSteps(m_seen.records.size() + 5);
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
    QTest::qWait(60);
    QCOMPARE(stepsWithPresses(m_seen.records).size(), std::size_t(1));
    // the pause and the resume, and no refused press
    QCOMPARE(runNotes(m_window->controller().runId()),
             QStringList({"paused by the experimenter", "resumed"}));
  }

  void aPressWithNoLiveRunIsRefusedAndUnlit() {
    open("F");
    QCOMPARE(m_window->controller().press(1.0, 0), PressOutcome::kRefusedNoSession);
    QTest::mouseClick(m_window->pad()->rewardButton(), Qt::LeftButton);
    QVERIFY(!m_window->pad()->isLit(ui::FeedbackPad::Button::kReward));
  }

  void aRunningDemoSessionIsSavedAsAScreenshot() {
    open("simCF");
    m_window->resize(1400, 860);
    QVERIFY(m_window->startSession());
    waitForSteps(300);
    QTest::qWait(100);  // the arm view's next frame
    const QString path = QString(ACRL_SCREENSHOT_DIR) + "/main-window.png";
    QVERIFY(m_window->grab().save(path));
    const QImage shot(path);
    QCOMPARE(shot.size(), m_window->size() * m_window->devicePixelRatioF());
    // the plots drew the run: the learner's orange appears in the plot area
    int orange = 0;
    const QImage plots = m_window->plots()->grab().toImage();
    for (int y = 0; y < plots.height(); y += 2)
      for (int x = 0; x < plots.width(); x += 2) {
        const QColor c = plots.pixelColor(x, y);
        orange += c.red() > 200 && c.green() > 90 && c.green() < 180 && c.blue() < 80;
      }
    QVERIFY(orange > 50);
    m_window->controller().stop();
  }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
