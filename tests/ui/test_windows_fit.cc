// Every language fits: the main window, the participant's window (the robot and the screens
// between runs), the study runner's pages and the review window, in English, French and
// German, at the sizes the application opens them at and at the smallest each allows, show
// every label, button, group box title and tab whole (measured by ui::cutTexts with
// QFontMetrics); the status bar's message wraps instead of being cut; Qt's own buttons are
// translated; and the screenshots of docs/ in French, German and a dark palette are drawn
// (docs/design.md section 3.7, What the participant sees).
#include <QApplication>
#include <QDialogButtonBox>
#include <QLibraryInfo>
#include <QPushButton>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyleFactory>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/i18n/translations.h"
#include "ui/main_window/main_window.h"
#include "ui/main_window/participant_window.h"
#include "ui/review/review_window.h"
#include "ui/study/study_runner.h"
#include "ui/theme/theme_colours.h"
#include "ui/widget_fit/widget_fit.h"

using namespace acrl;

namespace {

// Replaces the translations installed with `language`'s (English: none but its plurals).
void useLanguage(const QString& language) {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
  QVERIFY(ui::installTranslations(language));
}

// A dark palette, as a desktop's dark theme gives one (Fusion's colours, inverted).
QPalette darkPalette() {
  QPalette p;
  const QColor window(45, 45, 48), base(30, 30, 32), text(230, 230, 230);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, window);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::ToolTipBase, base);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, QColor(150, 150, 150));
  p.setColor(QPalette::Highlight, QColor(66, 133, 244));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, QColor(130, 177, 255));
  for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, QColor(130, 130, 130));
  return p;
}

QString report(const QString& what, const QString& language, const QSize& size,
               const QStringList& problems) {
  return QStringLiteral("%1 in %2 at %3x%4:\n  %5")
      .arg(what, language)
      .arg(size.width())
      .arg(size.height())
      .arg(problems.join(QStringLiteral("\n  ")));
}

// The smallest size `window` allows: its minimum, or its layout's.
QSize smallest(QWidget& window) {
  return window.minimumSize().expandedTo(window.minimumSizeHint());
}

}  // namespace

class WindowsFitTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  int m_case = 0;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<ui::MainWindow> m_window;

  void open() {
    const QString sub = m_dir.filePath(QString::number(++m_case));
    m_db = std::make_unique<store::StudyDatabase>((sub + "/study.sqlite").toStdString());
    m_consent = std::make_unique<store::ConsentStore>((sub + "/consent.sqlite").toStdString());
    ui::MainWindowOptions options;
    options.version = "test";
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
  }

  // Every text of `window` at `size`, shown and laid out.
  static QStringList cutAt(QWidget& window, const QSize& size) {
    window.resize(size);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return {QStringLiteral("not exposed")};
    QApplication::processEvents();
    return ui::cutTexts(window);
  }

  void checkAllSizes(QWidget& window, const QString& what, const QString& language,
                     const QList<QSize>& sizes) {
    for (QSize size : sizes) {
      const QSize least = smallest(window);
      if (size.isEmpty()) size = least;  // the smallest allowed
      QVERIFY2(size.width() >= least.width() && size.height() >= least.height(),
               qPrintable(QString("%1 opens at %2x%3, below its minimum %4x%5")
                              .arg(what)
                              .arg(size.width())
                              .arg(size.height())
                              .arg(least.width())
                              .arg(least.height())));
      const QStringList problems = cutAt(window, size);
      QVERIFY2(problems.isEmpty(), qPrintable(report(what, language, size, problems)));
    }
  }

  void screenshot(QWidget& window, const QSize& size, const QString& file) {
    window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // the arm view's frames at this size (after a change of style the first takes longer)
    for (const ui::ArmView* view : window.findChildren<ui::ArmView*>())
      QTRY_VERIFY(!view->lastFrame().isNull());
    QTest::qWait(400);
    QVERIFY(window.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/" + file));
  }

  // The main and the participant's windows during a demo session, as the README shows them.
  // An empty `mainFile` draws the participant's window only.
  void screenshotsOfARun(const QString& mainFile, const QString& participantFile) {
    open();
    m_window->showParticipantWindow();
    QVERIFY(m_window->startSession());
    QTRY_VERIFY_WITH_TIMEOUT(m_window->controller().status().step >= 200, 30000);
    if (!mainFile.isEmpty()) screenshot(*m_window, QSize(1400, 860), mainFile);
    screenshot(*m_window->participantWindow(), QSize(1024, 768), participantFile);
    m_window->controller().stop();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kStopped);
    m_window.reset();
  }

 private slots:
  void initTestCase() { QVERIFY(m_dir.isValid()); }
  void cleanup() {
    m_window.reset();
    m_consent.reset();
    m_db.reset();
    QApplication::setPalette(QApplication::style()->standardPalette());
  }

  void theMainWindowFitsInEveryLanguage_data() {
    QTest::addColumn<QString>("language");
    for (const char* l : {"en", "fr", "de"}) QTest::newRow(l) << QString(l);
  }
  void theMainWindowFitsInEveryLanguage() {
    QFETCH(QString, language);
    useLanguage(language);
    open();
    // the ready message is the longest the status bar says before a run
    checkAllSizes(*m_window, "the main window", language, {QSize(1400, 860), QSize()});
  }

  void theParticipantWindowFitsInEveryLanguage_data() { theMainWindowFitsInEveryLanguage_data(); }
  void theParticipantWindowFitsInEveryLanguage() {
    QFETCH(QString, language);
    useLanguage(language);
    open();
    m_window->showParticipantWindow();
    ui::ParticipantWindow& participant = *m_window->participantWindow();
    // its budget line at its longest, and a full-screen HD display
    participant.setPressesLeft(0);
    checkAllSizes(participant, "the participant's window", language,
                  {QSize(1024, 768), QSize(1920, 1080), QSize()});
  }

  void everyRunnerPageFitsInEveryLanguage_data() { theMainWindowFitsInEveryLanguage_data(); }
  void everyRunnerPageFitsInEveryLanguage() {
    QFETCH(QString, language);
    useLanguage(language);
    open();
    ui::StudyRunner runner(*m_window, *m_consent, language);
    const std::int64_t study = runner.createStudy("Fit", 2017, {});
    QVERIFY(runner.chooseStudy(study));
    QVERIFY(runner.enrol({}));
    auto* pages = runner.findChild<QStackedWidget*>();
    QVERIFY(pages);
    for (int i = 0; i < pages->count(); ++i) {
      pages->setCurrentIndex(i);
      checkAllSizes(runner, QString("the runner's page %1").arg(i), language,
                    {QSize(620, 520), QSize()});
    }
  }

  // what the participant reads between runs: the welcome, the practice's and each part's
  // instructions, at 22 pt on the participant's window
  void theParticipantsScreensFitInEveryLanguage_data() { theMainWindowFitsInEveryLanguage_data(); }
  void theParticipantsScreensFitInEveryLanguage() {
    QFETCH(QString, language);
    useLanguage(language);
    open();
    m_window->showParticipantWindow();
    ui::StudyRunner runner(*m_window, *m_consent, language);
    QVERIFY(runner.chooseStudy(runner.createStudy("Fit", 2017, {})));
    QVERIFY(runner.enrol({}));
    store::ConsentRecord consent;
    consent.participantCode = m_db->participant(runner.participantId()).code;
    consent.fullName = "A";
    consent.formVersion = "1.0";
    consent.formSha256 = "x";
    consent.itemsAgreed = {"all"};
    consent.experimenterConfirmed = true;
    QVERIFY(runner.recordConsent(consent));
    const auto click = [&runner](const char* name) {
      auto* b = runner.currentPage()->findChild<QPushButton*>(name);
      QVERIFY2(b && b->isEnabled(), name);
      b->click();
    };
    ui::ParticipantWindow* participant = m_window->participantWindow();
    QVERIFY(participant);
    QStringList seen;
    const auto check = [&](const char* what) {
      QTRY_VERIFY(participant->showingMessage());
      seen << participant->messageText();
      checkAllSizes(*participant, QString("the participant's %1 screen").arg(what), language,
                    {QSize(1024, 768), QSize()});
    };
    check("welcome");
    click("participantNext");
    click("consentNext");
    click("armbandNext");
    check("practice");
    click("practiceContinue");
    QVERIFY(runner.showInstructions());
    check("first part's");
    QCOMPARE(seen.removeDuplicates(), qsizetype(0));  // three different screens
  }

  void theReviewWindowFitsInEveryLanguage_data() { theMainWindowFitsInEveryLanguage_data(); }
  void theReviewWindowFitsInEveryLanguage() {
    QFETCH(QString, language);
    useLanguage(language);
    ui::ReviewWindow review;
    checkAllSizes(review, "the review window", language, {QSize(1400, 860), QSize()});
  }

  // the check itself: a label too narrow for its text, a button too narrow for its label
  void theCheckFindsACutLabelAndACutButton() {
    QWidget window;
    auto* label = new QLabel(QStringLiteral("BESTRAFUNG"), &window);
    label->setObjectName("narrowLabel");
    auto* button = new QPushButton(QStringLiteral("&Abbrechen"), &window);
    button->setObjectName("narrowButton");
    window.resize(300, 100);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    label->setGeometry(0, 0, label->fontMetrics().horizontalAdvance("BESTRAFUNG") + 1, 30);
    button->setGeometry(0, 40, 200, 30);
    QVERIFY2(ui::cutTexts(window).isEmpty(), qPrintable(ui::cutTexts(window).join('\n')));
    label->setGeometry(0, 0, label->fontMetrics().horizontalAdvance("BESTRAF"), 30);
    button->setGeometry(0, 40, button->fontMetrics().horizontalAdvance("Abbr"), 30);
    const QStringList problems = ui::cutTexts(window);
    QCOMPARE(problems.size(), 2);
    QVERIFY2(problems[0].startsWith("narrowLabel \"BESTRAFUNG\""), qPrintable(problems[0]));
    QVERIFY2(problems[1].startsWith("narrowButton \"Abbrechen\""), qPrintable(problems[1]));
    // a button too low for its label
    button->setGeometry(0, 40, 200, button->fontMetrics().height() / 2);
    QVERIFY2(ui::cutTexts(window).last().startsWith("narrowButton \"Abbrechen\""),
             qPrintable(ui::cutTexts(window).join('\n')));
    // word wrap: the same label fits on two lines where it has the height
    label->setText(QStringLiteral("BESTRAFUNG BESTRAFUNG"));
    label->setWordWrap(true);
    label->setGeometry(0, 0, label->fontMetrics().horizontalAdvance("BESTRAFUNG") + 8,
                       3 * label->fontMetrics().height());
    QCOMPARE(ui::cutTexts(window).size(), 1);  // only the button
  }

  // Qt's own buttons (OK, Cancel, Yes, No, Close) and dialogs speak the application's language
  void qtsOwnButtonsAreTranslated() {
    const QString dir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
    if (!QFile::exists(dir + "/qtbase_fr.qm")) {
      if (qEnvironmentVariableIsSet("CI"))
        QFAIL(qPrintable("no qtbase_fr.qm in " + dir + ": install qt6-translations-l10n"));
      QSKIP("Qt's translations (qt6-translations-l10n) are not installed");
    }
    const std::map<QString, QStringList> expected = {
        {"fr", {"Annuler", "Oui", "Non", "Fermer"}},
        {"de", {"Abbrechen", "Ja", "Nein", "Schließen"}}};
    for (const auto& [language, words] : expected) {
      useLanguage(language);
      QDialogButtonBox box(QDialogButtonBox::Cancel | QDialogButtonBox::Yes | QDialogButtonBox::No |
                           QDialogButtonBox::Close);
      QStringList shown;
      for (QAbstractButton* b : box.buttons()) shown << b->text().remove('&');
      for (const QString& word : words)
        QVERIFY2(shown.contains(word), qPrintable(language + ": " + shown.join(", ")));
    }
  }

  // docs/main-window-{fr,de,dark}.png, docs/participant-window-{fr,de,dark}.png and the
  // README's docs/participant-window.png (its main window is test_main_window's)
  void theScreenshotsInFrenchGermanAndDarkAreDrawn() {
    for (const QString language : {"fr", "de"}) {
      useLanguage(language);
      screenshotsOfARun("main-window-" + language + ".png",
                        "participant-window-" + language + ".png");
    }
    useLanguage("en");
    screenshotsOfARun({}, "participant-window.png");
    QApplication::setStyle(QStyleFactory::create("Fusion"));
    QApplication::setPalette(darkPalette());
    QVERIFY(ui::theme::isDark(QApplication::palette()));
    screenshotsOfARun("main-window-dark.png", "participant-window-dark.png");
    for (const char* file :
         {"main-window-fr", "main-window-de", "main-window-dark", "participant-window-fr",
          "participant-window-de", "participant-window-dark", "participant-window"})
      QVERIFY(!QImage(QString(ACRL_SCREENSHOT_DIR) + "/" + file + ".png").isNull());
  }
};

QTEST_MAIN(WindowsFitTest)
#include "test_windows_fit.moc"
