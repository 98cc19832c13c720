// Preferences: the feedback keys' rule (one key each, different, none of the application's),
// the one-key capture field (no chords, Esc cancels, Tab moves on), and settings that store only
// what the user changed, so a database given on the command line never becomes a default.
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "core/store/study_database.h"
#include "ui/application/studio_options.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/preferences/feedback_keys.h"
#include "ui/preferences/preferences_dialog.h"
#include "ui/preferences/studio_settings.h"

using namespace acrl;
using acrl::ui::FeedbackKeys;
using acrl::ui::KeyClash;
using acrl::ui::PreferencesDialog;
using acrl::ui::ReservedKey;
using acrl::ui::StudioSettings;
using Button = acrl::ui::FeedbackPad::Button;

namespace {

const QList<ReservedKey> kStart = {{QKeySequence(Qt::Key_F5), "Start"},
                                   {QKeySequence(Qt::Key_F6), "Pause"}};

QKeySequence key(int k) { return QKeySequence(k); }

}  // namespace

class PreferencesTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  StudioSettings* m_settings = nullptr;

  std::unique_ptr<PreferencesDialog> dialog(const QString& inUse = "/data/cli.sqlite",
                                            const QList<ReservedKey>& reserved = kStart) {
    auto d = std::make_unique<PreferencesDialog>(*m_settings, inUse, reserved);
    d->show();
    d->activateWindow();
    if (!QTest::qWaitForWindowActive(d.get())) qWarning("the dialog did not become active");
    return d;
  }

  static QStringList storedKeys() { return QSettings().allKeys(); }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("acrl-test");
    QCoreApplication::setApplicationName("preferences-test");
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.path());
  }
  void init() {
    QSettings().clear();
    m_settings = new StudioSettings;
  }
  void cleanup() {
    delete m_settings;
    QSettings().clear();
  }

  // --- the rule, without a widget ---

  void theDefaultKeysPassTheRule() {
    QVERIFY(!FeedbackKeys::check(key(Qt::Key_F), key(Qt::Key_D), kStart));
  }

  void oneKeyForBothButtonsIsRefused() {
    const auto clash = FeedbackKeys::check(key(Qt::Key_D), key(Qt::Key_D), kStart);
    QVERIFY(clash);
    QCOMPARE(clash->kind, KeyClash::Kind::kSameKey);
    QCOMPARE(clash->key, key(Qt::Key_D));
    QVERIFY(FeedbackKeys::message(*clash).contains("REWARD and PUNISH cannot share D"));
  }

  void aKeyOfTheApplicationIsRefusedNamingItsAction() {
    const auto clash = FeedbackKeys::check(key(Qt::Key_F5), key(Qt::Key_D), kStart);
    QVERIFY(clash);
    QCOMPARE(clash->kind, KeyClash::Kind::kApplicationKey);
    QCOMPARE(clash->button, Button::kReward);
    QCOMPARE(clash->owner, QString("Start"));
    QCOMPARE(FeedbackKeys::message(*clash),
             QString("F5 is already the shortcut of \"Start\": choose another key for REWARD."));
    // PUNISH's clash is found too
    const auto punish = FeedbackKeys::check(key(Qt::Key_F), key(Qt::Key_F6), kStart);
    QVERIFY(punish);
    QCOMPARE(punish->button, Button::kPunish);
    QCOMPARE(punish->owner, QString("Pause"));
  }

  void theFirstKeyOfAnApplicationChordIsRefused() {
    const QList<ReservedKey> chord = {{QKeySequence("Ctrl+K, Ctrl+C"), "Comment"}};
    const auto clash = FeedbackKeys::check(QKeySequence("Ctrl+K"), key(Qt::Key_D), chord);
    QVERIFY(clash);
    QCOMPARE(clash->kind, KeyClash::Kind::kApplicationKey);
    QVERIFY(!FeedbackKeys::check(QKeySequence("Ctrl+C"), key(Qt::Key_D), chord));
  }

  void onlyOneUsableKeyPasses() {
    QVERIFY(FeedbackKeys::isOneKey(key(Qt::Key_F)));
    QVERIFY(FeedbackKeys::isOneKey(QKeySequence("Ctrl+A")));
    QVERIFY(FeedbackKeys::isOneKey(key(Qt::Key_Space)));
    QVERIFY(!FeedbackKeys::isOneKey(QKeySequence("Ctrl+A, B")));  // a chord
    QVERIFY(!FeedbackKeys::isOneKey(key(Qt::Key_Escape)));
    QVERIFY(!FeedbackKeys::isOneKey(key(Qt::Key_Tab)));
    QVERIFY(!FeedbackKeys::isOneKey(key(Qt::Key_Control)));  // a modifier alone
    QVERIFY(!FeedbackKeys::isOneKey(QKeySequence()));
    const auto clash = FeedbackKeys::check(key(Qt::Key_Escape), key(Qt::Key_D), {});
    QVERIFY(clash);
    QCOMPARE(clash->kind, KeyClash::Kind::kNotOneKey);
  }

  void theMainWindowsActionKeysAreReserved() {
    store::StudyDatabase db(m_dir.filePath("study.sqlite").toStdString());
    ui::MainWindowOptions options;
    ui::MainWindow window(db, new ui::EmgSourcePanel("simulated"), options);
    const QList<ReservedKey> reserved = FeedbackKeys::reservedBy(window);
    auto owner = [&](const QKeySequence& k) {
      for (const ReservedKey& r : reserved)
        if (r.key == k) return r.owner;
      return QString();
    };
    QCOMPARE(owner(key(Qt::Key_F5)), QString("Start"));
    QCOMPARE(owner(QKeySequence(Qt::SHIFT | Qt::Key_F5)), QString("Stop"));
    QCOMPARE(owner(key(Qt::Key_F6)), QString("Pause"));
    QCOMPARE(owner(key(Qt::Key_F11)), QString("Participant window"));
    // Ctrl+Q where the platform binds Quit (X11, GNOME, KDE; the offscreen platform has none)
    for (const QKeySequence& quit : QKeySequence::keyBindings(QKeySequence::Quit))
      QCOMPARE(owner(quit), QString("Quit"));
    // and one added later, as the study menu is
    auto* extra = new QAction("&Run a study…", &window);
    extra->setShortcut(QKeySequence("Ctrl+R"));
    QCOMPARE(FeedbackKeys::check(QKeySequence("Ctrl+R"), key(Qt::Key_D),
                                 FeedbackKeys::reservedBy(window))
                 ->owner,
             QString("Run a study"));
  }

  void theMainWindowsPreferencesRefuseItsKeysAndStoreOnlyTheChange() {
    store::StudyDatabase db(m_dir.filePath("in-use.sqlite").toStdString());
    ui::MainWindow window(db, new ui::EmgSourcePanel("simulated"), ui::MainWindowOptions{});
    QAction* preferences = nullptr;
    for (QAction* a : window.findChildren<QAction*>())
      if (a->text().startsWith("&Preferences")) preferences = a;
    QVERIFY(preferences);
    bool refused = false, shown = false;
    QTimer::singleShot(0, &window, [&] {
      auto* d = qobject_cast<PreferencesDialog*>(QApplication::activeModalWidget());
      if (!d) return;
      shown = true;
      QTest::keyClick(d->punishEdit(), Qt::Key_F6);
      QTest::mouseClick(d->okButton(), Qt::LeftButton);
      refused = d->isVisible() && d->problemLabel()->text().contains("\"Pause\"");
      QTest::keyClick(d->punishEdit(), Qt::Key_K);
      QTest::mouseClick(d->okButton(), Qt::LeftButton);
      if (d->isVisible()) d->reject();
    });
    preferences->trigger();  // runs the modal dialog until the lambda closes it
    QVERIFY(shown);
    QVERIFY2(refused, "F6, the window's Pause, was taken as PUNISH's key");
    QCOMPARE(window.pad()->punishShortcut()->key(), key(Qt::Key_K));
    QCOMPARE(window.pad()->rewardShortcut()->key(), key(Qt::Key_F));
    QCOMPARE(storedKeys(), QStringList{"feedback/punishKey"});  // not the database in use
  }

  // --- the dialog ---

  void okRefusesTheSameKeyForBothButtons() {
    auto d = dialog();
    QVERIFY(d->problemLabel()->isHidden());
    QTest::keyClick(d->rewardEdit(), Qt::Key_D);  // PUNISH keeps its default, D
    QCOMPARE(d->rewardKey(), key(Qt::Key_D));
    QVERIFY(!d->problemLabel()->isHidden());
    QVERIFY(d->problemLabel()->text().contains("cannot share D"));
    QTest::mouseClick(d->okButton(), Qt::LeftButton);
    QVERIFY2(d->isVisible(), "OK took two buttons on one key");
    QVERIFY(storedKeys().isEmpty());
    // another key mends it, and OK stores that one only
    QTest::keyClick(d->rewardEdit(), Qt::Key_G);
    QVERIFY(d->problemLabel()->isHidden());
    QTest::mouseClick(d->okButton(), Qt::LeftButton);
    QCOMPARE(d->result(), int(QDialog::Accepted));
    QCOMPARE(storedKeys(), QStringList{"feedback/rewardKey"});
    QCOMPARE(m_settings->rewardKey(), key(Qt::Key_G));
  }

  void okRefusesAKeyOfTheApplication() {
    auto d = dialog();
    QTest::keyClick(d->punishEdit(), Qt::Key_F5);
    QVERIFY(d->problemLabel()->text().contains("\"Start\""));
    QTest::mouseClick(d->okButton(), Qt::LeftButton);
    QVERIFY(d->isVisible());
    QVERIFY(storedKeys().isEmpty());
  }

  void aSecondKeyReplacesTheFirstInsteadOfMakingAChord() {
    auto d = dialog();
    QTest::keyClick(d->rewardEdit(), Qt::Key_A, Qt::ControlModifier);
    QCOMPARE(d->rewardEdit()->key(), QKeySequence("Ctrl+A"));
    QTest::keyClick(d->rewardEdit(), Qt::Key_B);
    QCOMPARE(d->rewardEdit()->key(), key(Qt::Key_B));
    QCOMPARE(d->rewardEdit()->key().count(), 1);
    QCOMPARE(d->rewardEdit()->text(), QString("B"));
  }

  void aModifierAloneWaitsForItsKey() {
    auto d = dialog();
    QTest::keyClick(d->rewardEdit(), Qt::Key_Shift, Qt::ShiftModifier);
    QVERIFY(d->rewardEdit()->key().isEmpty());
    QTest::keyClick(d->rewardEdit(), Qt::Key_R, Qt::ShiftModifier);
    QCOMPARE(d->rewardEdit()->key(), QKeySequence("Shift+R"));
  }

  void escCancelsTheDialogAndIsNeverAShortcut() {
    auto d = dialog();
    d->rewardEdit()->setFocus();
    QTest::keyClick(d->rewardEdit(), Qt::Key_Escape);
    QVERIFY(d->rewardEdit()->key().isEmpty());
    QVERIFY(!d->isVisible());
    QCOMPARE(d->result(), int(QDialog::Rejected));
    QVERIFY(storedKeys().isEmpty());
  }

  void tabMovesOnWithoutTakingAKey() {
    auto d = dialog();
    d->rewardEdit()->setFocus();
    QTRY_VERIFY(d->rewardEdit()->hasFocus());
    QTest::keyClick(d->rewardEdit(), Qt::Key_Tab);
    QVERIFY(d->rewardEdit()->key().isEmpty());
    QTRY_VERIFY(d->punishEdit()->hasFocus());
  }

  void backspaceReturnsAKeyToItsDefault() {
    m_settings->setRewardKey(key(Qt::Key_J));
    auto d = dialog();
    QCOMPARE(d->rewardEdit()->key(), key(Qt::Key_J));
    QTest::keyClick(d->rewardEdit(), Qt::Key_Backspace);
    QVERIFY(d->rewardEdit()->key().isEmpty());
    QCOMPARE(d->rewardKey(), key(Qt::Key_F));  // the default
    d->accept();
    QVERIFY(!storedKeys().contains("feedback/rewardKey"));
  }

  void theDialogExplainsWhichKeysMayBeChosen() {
    auto d = dialog();
    bool found = false;
    for (const QLabel* l : d->findChildren<QLabel*>())
      found |= l->text().contains("press one key") && l->text().contains("F5, F6");
    QVERIFY2(found, "no line says which keys are allowed");
    QCOMPARE(d->rewardEdit()->placeholderText(), QString("the default: F"));
    QCOMPARE(d->punishEdit()->placeholderText(), QString("the default: D"));
  }

  void okOnAnUntouchedFormStoresNothing() {
    auto d = dialog("/data/given-on-the-command-line.sqlite");
    // the field shows the setting (none), the database in use stands apart
    QVERIFY(d->databaseEdit()->text().isEmpty());
    QVERIFY(d->databaseEdit()->placeholderText().contains(StudioSettings::defaultDatabasePath()));
    bool inUseShown = false;
    for (const QLabel* l : d->findChildren<QLabel*>())
      inUseShown |= l->text().contains("/data/given-on-the-command-line.sqlite");
    QVERIFY(inUseShown);
    QTest::mouseClick(d->okButton(), Qt::LeftButton);
    QCOMPARE(d->result(), int(QDialog::Accepted));
    QVERIFY2(!QSettings().contains("storage/database"), "the database in use became a default");
    QVERIFY(storedKeys().isEmpty());
  }

  void aChosenDatabaseStaysWhileAnotherIsInUse() {
    m_settings->setDatabasePath("/data/chosen.sqlite");
    auto d = dialog("/data/given-on-the-command-line.sqlite");
    QCOMPARE(d->databaseEdit()->text(), QString("/data/chosen.sqlite"));
    d->accept();
    QCOMPARE(QSettings().value("storage/database").toString(), QString("/data/chosen.sqlite"));
  }

  void aChangedDatabaseIsStoredAndAnEmptiedOneForgotten() {
    auto d = dialog();
    d->databaseEdit()->setText("  /data/new.sqlite ");
    d->accept();
    QCOMPARE(m_settings->databasePath(), QString("/data/new.sqlite"));
    auto again = dialog();
    again->databaseEdit()->clear();
    again->accept();
    QVERIFY(!QSettings().contains("storage/database"));
    QCOMPARE(m_settings->databasePathOrDefault(), StudioSettings::defaultDatabasePath());
  }

  void aChosenLanguageIsStoredAndTheSystemsForgetsIt() {
    QCOMPARE(dialog()->languageBox()->currentData().toString(), QString());  // the system's
    {
      auto d = dialog();
      d->languageBox()->setCurrentIndex(d->languageBox()->findData(QString("de")));
      d->accept();
    }
    QCOMPARE(m_settings->language(), QString("de"));
    QCOMPARE(acrl::ui::chosenLanguage(acrl::ui::StudioOptions{}), QString("de"));
    {
      auto d = dialog();
      QCOMPARE(d->languageBox()->currentText(), QString("Deutsch"));  // shown as stored
      d->languageBox()->setCurrentIndex(0);
      d->accept();
    }
    QCOMPARE(m_settings->language(), QString());
    QVERIFY(!storedKeys().contains("ui/language"));
  }

  void aStoredChordIsShownAndRefusedUntilMended() {
    QSettings().setValue("feedback/rewardKey", "Ctrl+A, B");  // as the old dialog saved it
    auto d = dialog();
    QCOMPARE(d->rewardEdit()->key(), QKeySequence("Ctrl+A, B"));
    QVERIFY(!d->problemLabel()->isHidden());
    d->accept();
    QVERIFY(d->isVisible());
  }

  // --- the settings ---

  void theSettingsKeepTheKeysTheApplicationAlwaysUsed() {
    // users' existing settings read the same after the switch to this class
    m_settings->setDatabasePath("/a.sqlite");
    m_settings->setConsentPath("/c.sqlite");
    m_settings->setRewardKey(key(Qt::Key_J));
    m_settings->setPunishKey(key(Qt::Key_K));
    m_settings->setLanguage("fr");
    m_settings->setRecentReviews({"/r1.sqlite", "/r2.sqlite"});
    const QSettings raw;
    QCOMPARE(raw.value("storage/database").toString(), QString("/a.sqlite"));
    QCOMPARE(raw.value("storage/consent").toString(), QString("/c.sqlite"));
    QCOMPARE(raw.value("feedback/rewardKey").toString(), QString("J"));
    QCOMPARE(raw.value("feedback/punishKey").toString(), QString("K"));
    QCOMPARE(raw.value("ui/language").toString(), QString("fr"));
    QCOMPARE(raw.value("review/recent").toStringList(), (QStringList{"/r1.sqlite", "/r2.sqlite"}));
    m_settings->setLanguage({});
    QVERIFY(!QSettings().contains("ui/language"));
  }

  void unusableStoredKeysStartWithTheDefaults() {
    QCOMPARE(m_settings->feedbackKeysOrDefault(), std::make_pair(key(Qt::Key_F), key(Qt::Key_D)));
    m_settings->setRewardKey(key(Qt::Key_D));  // both on D, as the old dialog allowed
    QCOMPARE(m_settings->feedbackKeysOrDefault(), std::make_pair(key(Qt::Key_F), key(Qt::Key_D)));
    m_settings->setRewardKey(QKeySequence("Ctrl+A, B"));
    m_settings->setPunishKey(key(Qt::Key_K));
    QCOMPARE(m_settings->feedbackKeysOrDefault(), std::make_pair(key(Qt::Key_F), key(Qt::Key_K)));
    m_settings->setRewardKey(key(Qt::Key_J));
    QCOMPARE(m_settings->feedbackKeysOrDefault(), std::make_pair(key(Qt::Key_J), key(Qt::Key_K)));
  }
};

QTEST_MAIN(PreferencesTest)
#include "test_preferences.moc"
