// Accessibility: every control of the main window, the participant's window, the study
// runner's pages, Preferences, the New study dialog and the review window has a name a screen
// reader says (and a description where the name alone does not tell what it is for); the session
// runs from the keyboard alone (start, reward, punish, pause, resume, stop, the participant's
// window, the review); and Tab reaches every button of a runner page, with its focus drawn.
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QComboBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QTextEdit>
#include <QtTest>

#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "tests/ui/modal_answer.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/preferences/feedback_keys.h"
#include "ui/preferences/preferences_dialog.h"
#include "ui/preferences/studio_settings.h"
#include "ui/review/review_window.h"
#include "ui/study/new_study_dialog.h"
#include "ui/study/study_runner.h"

using namespace acrl;

namespace {

QString describe(const QWidget& w) {
  return QStringLiteral("%1 (%2)").arg(w.objectName(), w.metaObject()->className());
}

bool interactive(const QWidget& w) {
  return qobject_cast<const QAbstractButton*>(&w) || qobject_cast<const QComboBox*>(&w) ||
         qobject_cast<const QLineEdit*>(&w) || qobject_cast<const QAbstractSpinBox*>(&w) ||
         qobject_cast<const QAbstractSlider*>(&w) || qobject_cast<const QAbstractItemView*>(&w) ||
         qobject_cast<const QPlainTextEdit*>(&w) || qobject_cast<const QTextEdit*>(&w);
}

// A button's text says what it does; a field, a list or a box needs a word more.
bool needsDescription(const QWidget& w) {
  return interactive(w) && !qobject_cast<const QAbstractButton*>(&w);
}

// What a screen reader would miss in `root`: each control without a name, or without a
// description where it needs one. Controls of a combo box's popup and scroll bars are parts.
QStringList unnamed(const QWidget& root) {
  QStringList out;
  for (QWidget* w : root.findChildren<QWidget*>()) {
    if (!w->isVisibleTo(&root) || !interactive(*w)) continue;
    if (qobject_cast<QAbstractSpinBox*>(w->parentWidget()) ||
        qobject_cast<QComboBox*>(w->parentWidget()) ||
        qobject_cast<QAbstractItemView*>(w->parentWidget()))
      continue;  // a spin box's, a combo box's or a list's own part: the box speaks for it
    if (qobject_cast<QAbstractSlider*>(w) &&
        qobject_cast<QAbstractScrollArea*>(w->parentWidget()->parentWidget()))
      continue;  // a scroll area's own bars
    QAccessibleInterface* a = QAccessible::queryAccessibleInterface(w);
    if (!a) {
      out << describe(*w) + ": no accessible interface";
      continue;
    }
    if (a->text(QAccessible::Name).trimmed().isEmpty()) out << describe(*w) + ": no name";
    if (needsDescription(*w) && a->text(QAccessible::Description).trimmed().isEmpty())
      out << describe(*w) + " \"" + a->text(QAccessible::Name) + "\": no description";
  }
  return out;
}

}  // namespace

class AccessibilityTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  int m_case = 0;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<ui::MainWindow> m_window;

  void open(const char* condition = "simCF") {
    const QString sub = m_dir.filePath(QString::number(++m_case));
    m_db = std::make_unique<store::StudyDatabase>((sub + "/study.sqlite").toStdString());
    m_consent = std::make_unique<store::ConsentStore>((sub + "/consent.sqlite").toStdString());
    ui::MainWindowOptions options;
    options.version = "test";
    options.conditionCode = condition;
    options.params.steps = 3000;
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
  }

  SessionState state() const { return m_window->controller().status().state; }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QStandardPaths::setTestModeEnabled(true);  // Preferences reads no real settings
    QCoreApplication::setOrganizationName("acrl-test");
  }
  void cleanup() {
    m_window.reset();
    m_consent.reset();
    m_db.reset();
  }

  void everyControlOfTheMainAndParticipantWindowsHasANameAndADescription() {
    open();
    QStringList missing = unnamed(*m_window);
    m_window->showParticipantWindow();
    missing << unnamed(*m_window->participantWindow());
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join('\n')));
    // the feedback buttons say what they do and their key
    QAccessibleInterface* reward =
        QAccessible::queryAccessibleInterface(m_window->pad()->rewardButton());
    QCOMPARE(reward->text(QAccessible::Name), QString("REWARD"));
    QVERIFY2(reward->text(QAccessible::Description).contains("Shortcut: F"),
             qPrintable(reward->text(QAccessible::Description)));
  }

  void everyControlOfTheRunnerAndTheDialogsHasANameAndADescription() {
    open();
    ui::StudyRunner runner(*m_window, *m_consent, "en");
    runner.show();
    QStringList missing;
    auto* pages = runner.findChild<QStackedWidget*>();
    QVERIFY(pages);
    for (int i = 0; i < pages->count(); ++i) {
      pages->setCurrentIndex(i);
      for (const QString& m : unnamed(runner)) missing << QString("page %1: %2").arg(i).arg(m);
    }
    ui::StudioSettings settings;
    ui::PreferencesDialog preferences(settings, "study.sqlite",
                                      ui::FeedbackKeys::reservedBy(*m_window), m_window.get());
    preferences.show();
    for (const QString& m : unnamed(preferences)) missing << "Preferences: " + m;
    ui::NewStudyDialog newStudy(2017, m_window.get());
    newStudy.show();
    for (const QString& m : unnamed(newStudy)) missing << "New study: " + m;
    ui::ReviewWindow review;
    review.show();
    for (const QString& m : unnamed(review)) missing << "Review: " + m;
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join('\n')));
  }

  // the check itself: a nameless field, a field without a description
  void theCheckFindsANamelessField() {
    QWidget window;
    auto* field = new QLineEdit(&window);
    field->setObjectName("nameless");
    window.show();
    QCOMPARE(unnamed(window), QStringList({"nameless (QLineEdit): no name",
                                           "nameless (QLineEdit) \"\": no description"}));
    field->setAccessibleName("Note");
    field->setAccessibleDescription("A note for the experimenter");
    QVERIFY(unnamed(window).isEmpty());
  }

  // a whole session from the keyboard: F5, the feedback keys, F6 twice, F11, Shift+F5 and the
  // question's answer by Enter
  void aSessionRunsFromTheKeyboard() {
    open("simC");  // no simulated trainer: every press is the keyboard's
    m_window->conditionBox()->setCurrentIndex(m_window->conditionBox()->findData("F"));
    m_window->activateWindow();
    QTest::keyClick(m_window.get(), Qt::Key_F5);
    QTRY_COMPARE(state(), SessionState::kRunning);
    QTRY_VERIFY(m_window->controller().status().step > 3);
    QTest::keyClick(m_window.get(), Qt::Key_F);
    QTRY_VERIFY(m_window->pad()->isLit(ui::FeedbackPad::Button::kReward));
    QTest::keyClick(m_window.get(), Qt::Key_D);
    QTRY_VERIFY(m_window->pad()->isLit(ui::FeedbackPad::Button::kPunish));
    QTRY_COMPARE(m_window->controller().metrics().feedbackCount(), std::int64_t(2));
    QTest::keyClick(m_window.get(), Qt::Key_F6);
    QTRY_COMPARE(state(), SessionState::kPaused);
    QTest::keyClick(m_window.get(), Qt::Key_F6);
    QTRY_COMPARE(state(), SessionState::kRunning);
    QTest::keyClick(m_window.get(), Qt::Key_F11);
    QTRY_VERIFY(m_window->participantWindow() && m_window->participantWindow()->isVisible());
    m_window->activateWindow();
    test::whenModal([](QWidget& box) {
      // the question's default button is Yes: Enter answers it
      QTest::keyClick(&box, Qt::Key_Return);
    });
    QTest::keyClick(m_window.get(), Qt::Key_F5, Qt::ShiftModifier);
    QTRY_COMPARE(state(), SessionState::kStopped);
  }

  // every menu command has a shortcut or is reached by its menu's and its own mnemonic (Alt+T,
  // V opens the review of this database)
  void everyMenuCommandIsReachedFromTheKeyboard() {
    open();
    QStringList unreachable;
    for (QAction* menuAction : m_window->menuBar()->actions()) {
      if (!menuAction->text().contains('&')) unreachable << menuAction->text() + ": no mnemonic";
      if (!menuAction->menu()) continue;
      for (QAction* a : menuAction->menu()->actions())
        if (!a->isSeparator() && a->shortcut().isEmpty() && !a->text().contains('&'))
          unreachable << menuAction->text() + " > " + a->text();
    }
    QVERIFY2(unreachable.isEmpty(), qPrintable(unreachable.join('\n')));
    QSignalSpy review(m_window.get(), &ui::MainWindow::reviewRequested);
    m_window->activateWindow();
    QTest::keyClick(m_window.get(), Qt::Key_T, Qt::AltModifier);
    QMenu* study = nullptr;
    QTRY_VERIFY((study = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
    QTest::keyClick(study, Qt::Key_V);
    QTRY_COMPARE(review.count(), 1);
  }

  // Tab reaches every button of the study page, and the focused one is drawn otherwise
  void tabReachesEveryRunnerButtonWithItsFocusShown() {
    open();
    ui::StudyRunner runner(*m_window, *m_consent, "en");
    runner.show();
    runner.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&runner));
    QWidget* page = runner.currentPage();
    QSet<QWidget*> wanted;
    for (QAbstractButton* b : page->findChildren<QAbstractButton*>())
      if (b->isVisibleTo(page) && b->isEnabled()) wanted << b;
    QVERIFY(!wanted.isEmpty());
    QSet<QWidget*> reached;
    for (int i = 0; i < 40 && reached.size() < wanted.size(); ++i) {
      QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : &runner,
                      Qt::Key_Tab);
      if (wanted.contains(QApplication::focusWidget())) reached << QApplication::focusWidget();
    }
    QStringList missed;
    for (QWidget* w : wanted)
      if (!reached.contains(w)) missed << describe(*w);
    QVERIFY2(missed.isEmpty(), qPrintable(missed.join('\n')));
    // the focus is drawn: the same button looks different with and without it
    auto* button = static_cast<QAbstractButton*>(*wanted.begin());
    button->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(button->hasFocus());
    const QImage focused = button->grab().toImage();
    button->clearFocus();
    QTRY_VERIFY(!button->hasFocus());
    QVERIFY(button->grab().toImage() != focused);
  }
};

QTEST_MAIN(AccessibilityTest)
#include "test_accessibility.moc"
