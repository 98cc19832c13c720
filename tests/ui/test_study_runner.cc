// The study runner: the consent gate, the conditions in the participant's order with their
// instruction and break screens, resuming, withdrawal, and the consent dialog's checks.
#include <QTemporaryDir>
#include <QtTest>

#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/randomizer.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/study/consent_dialog.h"
#include "ui/study/study_runner.h"

using namespace acrl;

class StudyRunnerTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<ui::StudyRunner> m_runner;

  store::ConsentRecord consentFor(const std::string& code) {
    store::ConsentRecord c;
    c.participantCode = code;
    c.fullName = "Zebedee Quokkafeather";
    c.formVersion = "1.0";
    c.formSha256 = "x";
    c.itemsAgreed = {"all"};
    c.experimenterConfirmed = true;
    return c;
  }

  void waitUntilDone() {
    QTRY_VERIFY_WITH_TIMEOUT(m_window->controller().status().state == SessionState::kFinished,
                             30000);
    QTest::qWait(50);
  }

 private slots:
  void init() {
    QVERIFY(m_dir.isValid());
    const QString sub = m_dir.filePath(QString::number(QRandomGenerator::global()->generate()));
    m_db = std::make_unique<store::StudyDatabase>((sub + "/study.sqlite").toStdString());
    m_consent = std::make_unique<store::ConsentStore>((sub + "/consent.sqlite").toStdString());
    ui::MainWindowOptions options;
    options.version = "test";
    options.params.steps = 40;  // 1.2 s per condition
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    m_runner = std::make_unique<ui::StudyRunner>(*m_window, *m_consent, "en");
    const std::int64_t study = m_runner->createStudy("Test study", 2017, {});
    m_runner->chooseStudy(study);
  }
  void cleanup() {
    m_runner.reset();
    m_window.reset();
    m_consent.reset();
    m_db.reset();
  }

  void noConsentNoRun() {
    m_runner->enrol("morning slot");
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParticipant);
    QVERIFY(!m_runner->hasValidConsent());
    m_runner->goTo(ui::StudyRunner::kConditions);
    QCOMPARE(m_runner->page(), ui::StudyRunner::kConsent);  // the gate sends the experimenter back
    QVERIFY(!m_runner->startNextCondition());
    QVERIFY(!m_window->controller().hasSession());
    for (const store::RunRow& r : m_db->runs(m_runner->studyId()))
      QCOMPARE(r.status, std::string("planned"));
  }

  void theConditionsRunInTheParticipantsOrderWithInstructionsAndBreaks() {
    m_runner->enrol({});
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    QVERIFY(m_runner->recordConsent(consentFor(p.code)));
    m_runner->goTo(ui::StudyRunner::kConditions);
    QCOMPARE(m_runner->page(), ui::StudyRunner::kConditions);
    m_runner->show();
    QVERIFY(m_runner->grab().save(QString(ACRL_SCREENSHOT_DIR) + "/study-runner.png"));
    for (int position = 0; position < 3; ++position) {
      QVERIFY(m_runner->startNextCondition());
      const std::string expected = conditionOrders()[p.conditionOrder][position];
      QCOMPARE(std::string(m_window->controller().condition()->code), expected);
      waitUntilDone();
      QVERIFY(m_window->participantWindow()->showingMessage());  // the break screen
    }
    QCOMPARE(m_db->nextPosition(p.id), -1);
    QCOMPARE(m_runner->page(), ui::StudyRunner::kComments);
    int complete = 0;
    for (const store::RunRow& r : m_db->runs(m_runner->studyId())) {
      QCOMPARE(r.info.participantId, p.id);
      complete += r.status == "complete";
      QCOMPARE(r.stepsLogged, std::int64_t(40));
    }
    QCOMPARE(complete, 3);
  }

  void anInterruptedParticipantResumesAtTheNextUnfinishedCondition() {
    m_runner->enrol({});
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    QVERIFY(m_runner->recordConsent(consentFor(p.code)));
    m_runner->goTo(ui::StudyRunner::kConditions);
    QVERIFY(m_runner->startNextCondition());
    waitUntilDone();
    // the second part is interrupted (the application died during it)
    store::RunInfo info;
    info.softwareVersion = "test";
    info.arm = "kinematic";
    info.emgSource = "simulated";
    info.feedbackSource = "participant";
    m_db->startParticipantRun(p.id, 1, info);
    QCOMPARE(m_db->markInterruptedRuns(), 1);
    // a new runner, later: choose the participant and go on
    m_runner = std::make_unique<ui::StudyRunner>(*m_window, *m_consent, "en");
    m_runner->chooseStudy(p.studyId);
    m_runner->chooseParticipant(p.id);
    m_runner->goTo(ui::StudyRunner::kConditions);
    QVERIFY(m_runner->startNextCondition());
    QCOMPARE(std::string(m_window->controller().condition()->code),
             std::string(conditionOrders()[p.conditionOrder][1]));
    waitUntilDone();
    QCOMPARE(m_db->nextPosition(p.id), 2);
  }

  void withdrawalDeletesTheDataAndKeepsTheConsentWithItsDate() {
    m_runner->enrol({});
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    QVERIFY(m_runner->recordConsent(consentFor(p.code)));
    m_runner->goTo(ui::StudyRunner::kConditions);
    QVERIFY(m_runner->startNextCondition());
    waitUntilDone();
    QVERIFY(m_runner->withdraw(true));
    for (const store::RunRow& r : m_db->runs(m_runner->studyId()))
      QVERIFY(r.info.participantId != p.id);
    QCOMPARE(m_db->participant(p.id).status, std::string("withdrawn"));
    const auto records = m_consent->records();
    QCOMPARE(records.size(), std::size_t(1));
    QVERIFY(!records[0].withdrawnUtc.empty());
  }

  void theConsentDialogWantsEveryItemTheNameAndTheExperimenter() {
    const store::ConsentForm form = store::ConsentForm::load(store::defaultConsentFormSource("en"));
    ui::ConsentDialog dialog(form, "P-7KXR");
    dialog.show();
    QVERIFY(dialog.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/consent-dialog.png"));
    QVERIFY(!dialog.okButton()->isEnabled());
    for (QCheckBox* box : dialog.itemBoxes()) box->setChecked(true);
    QVERIFY(!dialog.okButton()->isEnabled());
    dialog.nameEdit()->setText("Zebedee Quokkafeather");
    QVERIFY(!dialog.okButton()->isEnabled());
    dialog.experimenterBox()->setChecked(true);
    QVERIFY(dialog.okButton()->isEnabled());
    dialog.itemBoxes().back()->setChecked(false);
    QVERIFY(!dialog.okButton()->isEnabled());
    dialog.itemBoxes().back()->setChecked(true);
    const store::ConsentRecord r = dialog.record();
    QCOMPARE(r.itemsAgreed.size(), form.items.size());
    QCOMPARE(r.formSha256, form.sha256);
    QCOMPARE(r.participantCode, std::string("P-7KXR"));
  }

  void simulatedConditionsAreStoredWithTheStudy() {
    QCOMPARE(m_runner->runSimulated(2), 4);
    int simulated = 0;
    for (const store::RunRow& r : m_db->runs(m_runner->studyId())) {
      QCOMPARE(r.info.kind, std::string("simulated"));
      QCOMPARE(r.status, std::string("complete"));
      QCOMPARE(r.stepsLogged, std::int64_t(40));
      ++simulated;
    }
    QCOMPARE(simulated, 4);
  }
};

QTEST_MAIN(StudyRunnerTest)
#include "test_study_runner.moc"
