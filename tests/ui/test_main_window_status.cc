// The experimenter's status bar says what the state is: the ready message names the condition
// chosen, the EMG source panel says why it is greyed out, and a session that paused itself on a
// lost armband link says so in one short, readable line (the panel holds the whole story).
// Uses the project's mock armband (tests/device/mock_armband.h).
#include <QComboBox>
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "core/store/study_database.h"
#include "tests/device/mock_armband.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"

using namespace acrl;

namespace {

// The room of one line of the status bar's message: the label that shows it, wrapped
// (MainWindow's "statusMessage").
int messageRoom(QStatusBar* bar) {
  const auto* label = bar->findChild<QLabel*>(QStringLiteral("statusMessage"));
  return label ? label->contentsRect().width() : 0;
}

}  // namespace

class MainWindowStatusTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<test::MockArmband> m_armband;
  QString m_noArmband;

  std::unique_ptr<ui::MainWindow> open(const QString& condition, const QString& emg) {
    ui::MainWindowOptions options;
    options.conditionCode = condition;
    options.version = "test";
    auto window = std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel(emg), options);
    window->show();
    return window;
  }

  static void choose(ui::MainWindow& window, const char* code) {
    window.conditionBox()->setCurrentIndex(window.conditionBox()->findData(QLatin1String(code)));
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_db = std::make_unique<store::StudyDatabase>(m_dir.filePath("study.sqlite").toStdString());
    m_noArmband = test::MockArmband::unavailable();
    if (m_noArmband.isEmpty()) m_armband = std::make_unique<test::MockArmband>();
  }

  void readyMessageNamesTheConditionChosen() {
    const auto window = open("simCF", "simulated");
    QVERIFY2(window->statusBar()->currentMessage().contains("sim(C+F) session"),
             qPrintable(window->statusBar()->currentMessage()));
    choose(*window, "C");
    const QString message = window->statusBar()->currentMessage();
    QVERIFY2(message.contains("run a C session") && !message.contains("sim(C+F)"),
             qPrintable(message));
    QVERIFY2(message.contains("EMG source"), qPrintable(message));  // C needs it set up
    choose(*window, "simC");
    QVERIFY2(window->statusBar()->currentMessage().contains("run a sim(C) session"),
             qPrintable(window->statusBar()->currentMessage()));
  }

  void emgPanelSaysWhyItIsGreyedOutUnderSimulatedConditions() {
    const auto window = open("simCF", "simulated");
    auto* note = window->emgPanel()->findChild<QLabel*>(QStringLiteral("emgNotNeeded"));
    QVERIFY(note);
    QVERIFY(note->isVisible());
    QVERIFY2(note->text().contains("C and C+F"), qPrintable(note->text()));
    choose(*window, "CF");
    QVERIFY(!note->isVisible());
    QVERIFY(window->emgPanel()->findChild<QWidget*>(QStringLiteral("myoScan"))->isEnabled());
  }

  void pauseOnALostLinkIsOneShortLineAndGoesOnResume() {
    if (!m_armband) QSKIP(qPrintable(m_noArmband));
    const auto window = open("C", "myo");
    QString why;
    QVERIFY2(m_armband->connectAndCalibrate(*window->emgPanel(), &why), qPrintable(why));
    QVERIFY(window->startSession());
    QTRY_VERIFY_WITH_TIMEOUT(window->controller().status().step > 10, 10000);
    // the link drops: the session pauses itself until the armband streams again
    QVERIFY(m_armband->bluez().command(QStringLiteral("drop")));
    QTRY_VERIFY_WITH_TIMEOUT(window->controller().status().state == SessionState::kPaused, 10000);
    QTRY_COMPARE(window->statusBar()->currentMessage(), QString("Paused: see the EMG panel."));
    const QString message = window->statusBar()->currentMessage();
    const int width = window->statusBar()->fontMetrics().horizontalAdvance(message);
    QVERIFY2(
        width <= messageRoom(window->statusBar()),
        qPrintable(QString("%1 px in %2 px").arg(width).arg(messageRoom(window->statusBar()))));
    // the panel says why in full, asks for the resume once the link is back, and forgets it
    // once resumed
    ui::EmgSourcePanel* panel = window->emgPanel();
    QVERIFY2(panel->statusText().startsWith("The link to the armband was lost (") &&
                 panel->statusText().contains("The session paused itself") &&
                 !panel->statusText().contains(".."),
             qPrintable(panel->statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(panel->statusText() == "Streaming again: resume the session (F6).",
                             20000);
    QTest::keyClick(window.get(), Qt::Key_F6);
    QTRY_VERIFY_WITH_TIMEOUT(window->controller().status().state == SessionState::kRunning, 5000);
    QCOMPARE(panel->statusText(), QString("Streaming."));
    QVERIFY2(!window->statusBar()->currentMessage().contains("Paused"),
             qPrintable(window->statusBar()->currentMessage()));
    window->controller().stop();
    QTRY_VERIFY(window->controller().status().state == SessionState::kStopped);
  }
};

QTEST_MAIN(MainWindowStatusTest)
#include "test_main_window_status.moc"
