// The experimenter's note during a run: typed in the main window's note field, it is stored
// with the step the run is at and the time (through the run's database writer); its shortcut
// focuses the field, Esc gives the keys back to the session, and the participant's feedback
// keys typed into the field are text, not presses. The field is off while no run is live.
#include <QApplication>
#include <QLineEdit>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "core/store/study_database.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/main_window/note_bar.h"
#include "ui/preferences/feedback_keys.h"

using namespace acrl;

class SessionNotesTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<ui::MainWindow> m_window;
  std::vector<PressEvent> m_presses;

  void open(const QString& condition) {
    m_presses.clear();
    ui::MainWindowOptions options;
    options.conditionCode = condition;
    options.version = "test";
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    connect(&m_window->controller(), &ui::SessionController::batch, this,
            [this](const std::vector<StepRecord>&, const std::vector<PressEvent>& p) {
              m_presses.insert(m_presses.end(), p.begin(), p.end());
            });
    m_window->show();
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
  }
  QLineEdit* field() const { return m_window->noteBar()->field(); }
  std::int64_t step() const { return m_window->controller().status().step; }
  void startAndRun(std::int64_t steps) {
    QVERIFY(m_window->startSession());
    QTRY_VERIFY_WITH_TIMEOUT(step() >= steps, 20000);
  }
  void stop() {
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
  }
  // the run's notes that are not the session's own (pauses, refused presses)
  std::vector<store::RunNote> typedNotes() const {
    std::vector<store::RunNote> out;
    for (const store::RunNote& n : m_db->notes(m_window->controller().runId()))
      if (n.note.rfind("paused", 0) != 0 && n.note != "resumed" &&
          n.note.rfind("press refused", 0) != 0)
        out.push_back(n);
    return out;
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_db = std::make_unique<store::StudyDatabase>(m_dir.filePath("study.sqlite").toStdString());
  }
  void cleanup() { m_window.reset(); }

  void aNoteTypedDuringARunIsStoredAtTheCurrentStep() {
    open("CF");
    startAndRun(20);
    // starting the run (which disables the condition box) does not hand the keys to the field
    QVERIFY(QApplication::focusWidget() != field());
    QTest::keyClick(m_window.get(), Qt::Key_N, Qt::ControlModifier);
    QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(field()));
    // "sneezed" holds the punish key, D: in the field it is text, never a press
    QTest::keyClicks(field(), "participant sneezed");
    QCOMPARE(field()->text(), QString("participant sneezed"));
    const std::int64_t before = step();
    const std::string utcBefore = store::utcNow();
    QTest::keyClick(field(), Qt::Key_Return);
    const std::int64_t after = step();
    const std::string utcAfter = store::utcNow();
    QCOMPARE(field()->text(), QString());             // saved: the field is clear for the next one
    QVERIFY(QApplication::focusWidget() != field());  // and the keys are the session's again
    const QString said = m_window->statusBar()->currentMessage();
    const std::int64_t running = step();
    QTRY_VERIFY_WITH_TIMEOUT(step() >= running + 10, 20000);  // steps go on meanwhile
    stop();
    QVERIFY(m_presses.empty());
    QCOMPARE(m_window->controller().metrics().feedbackCount(), std::int64_t(0));

    const std::vector<store::RunNote> notes = typedNotes();
    QCOMPARE(notes.size(), std::size_t(1));
    const store::RunNote& n = notes.front();
    QCOMPARE(n.note, std::string("participant sneezed"));
    QVERIFY2(n.step >= before && n.step <= after, qPrintable(QString::number(n.step)));
    QVERIFY2(n.createdUtc >= utcBefore && n.createdUtc <= utcAfter, n.createdUtc.c_str());
    // the status bar said where, as the window's clock shows the run's time: 30 ms steps
    const int seconds = static_cast<int>(n.step * 0.03 + 0.5);
    const QString at =
        QString("%1:%2").arg(seconds / 60, 2, 10, QChar('0')).arg(seconds % 60, 2, 10, QChar('0'));
    QCOMPARE(said, QString("Note saved at %1 (step %2).").arg(at).arg(n.step));
  }

  void escGivesTheKeysBackToTheSessionAndKeepsTheText() {
    open("CF");
    startAndRun(10);
    QWidget* before = QApplication::focusWidget();
    QTest::keyClick(m_window.get(), Qt::Key_N, Qt::ControlModifier);
    QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(field()));
    QTest::keyClicks(field(), "loose strap");
    QTest::keyClick(field(), Qt::Key_Escape);
    QVERIFY(QApplication::focusWidget() != field());
    QCOMPARE(QApplication::focusWidget(), before ? before : m_window.get());
    QCOMPARE(field()->text(), QString("loose strap"));  // not saved, not lost
    // the reward key is the session's again: one press counts
    QTest::keyClick(m_window.get(), Qt::Key_F);
    QTRY_VERIFY_WITH_TIMEOUT(m_presses.size() == 1, 5000);
    QCOMPARE(m_presses.front().value, 1.0);
    stop();
    QVERIFY(typedNotes().empty());
  }

  void theFieldIsOffWhileNoRunIsLive() {
    open("simCF");
    QVERIFY(!field()->isEnabled());
    QTest::keyClick(m_window.get(), Qt::Key_N, Qt::ControlModifier);
    QVERIFY(QApplication::focusWidget() != field());
    QVERIFY(!m_window->controller().addExperimenterNote("nobody runs"));
    startAndRun(5);
    QVERIFY(field()->isEnabled());
    QVERIFY(!m_window->controller().addExperimenterNote("  \t"));  // blank: nothing stored
    stop();
    QVERIFY(!field()->isEnabled());
    QVERIFY(!m_window->controller().addExperimenterNote("after the end"));
    QVERIFY(typedNotes().empty());
  }

  // Preferences refuses the shortcut as a feedback key: it is the note's
  void theShortcutIsReservedForTheNote() {
    open("simCF");
    const QList<ui::ReservedKey> reserved = ui::FeedbackKeys::reservedBy(*m_window);
    QVERIFY(std::any_of(reserved.begin(), reserved.end(), [](const ui::ReservedKey& k) {
      return k.key == ui::NoteBar::defaultShortcut();
    }));
  }
};

QTEST_MAIN(SessionNotesTest)
#include "test_session_notes.moc"
