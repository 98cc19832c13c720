// The study runner, driven by its buttons: the consent gate, the parts in the participant's
// order with their instruction and break screens, the robot on the participant's window for
// as long as a run is live, practice, Back, the reasons of disabled buttons, the labels, the
// armband page and the EMG panel, the study's arm, resuming, withdrawal, the simulated
// conditions on a worker, and a screenshot of every page.
#include <QApplication>
#include <QComboBox>
#include <QInputDialog>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/i18n/translations.h"
#include "ui/main_window/main_window.h"
#include "ui/study/consent_dialog.h"
#include "ui/study/new_study_dialog.h"
#include "ui/study/part_page.h"
#include "ui/study/runner_page.h"
#include "ui/study/study_runner.h"

using namespace acrl;
using S = WorkflowState;

class StudyRunnerTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<ui::StudyRunner> m_runner;
  std::int64_t m_study = 0;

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

  QPushButton* button(const char* name) {
    auto* b = m_runner->currentPage()->findChild<QPushButton*>(name);
    if (!b) qWarning("no button %s on this page", name);
    return b;
  }

  // Clicks a button of the page shown; it must be there, visible and enabled.
  bool click(const char* name) {
    QPushButton* b = button(name);
    if (!b || !b->isVisibleTo(m_runner->currentPage()) || !b->isEnabled()) return false;
    b->click();  // as a mouse click does, on a shown or hidden runner
    return true;
  }

  QString why() { return static_cast<ui::RunnerPage*>(m_runner->currentPage())->whyText(); }

  void waitFor(S state) { QTRY_VERIFY_WITH_TIMEOUT(m_runner->workflow().state() == state, 30000); }

  ui::ParticipantWindow* participant() { return m_window->participantWindow(); }

  void screenshot(const char* page) {
    m_runner->show();
    QVERIFY(m_runner->grab().save(QString(ACRL_SCREENSHOT_DIR) + "/runner-" + page + ".png"));
  }

  // A new participant, with consent, on the parts page (no practice).
  store::ParticipantRow toParts() {
    m_runner->enrol({});
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    m_runner->recordConsent(consentFor(p.code));
    click("participantNext");
    click("consentNext");
    click("armbandNext");
    click("practiceContinue");
    return p;
  }

  // A study with the given parameters, chosen.
  void chooseStudyWith(const Parameters& params) {
    const std::int64_t id = m_db->createStudy("Long study", 7, params.toJson().dump(), "builtin");
    m_runner->request(WorkflowAction::kBack);  // back to the study page, if not on it
    QVERIFY(m_runner->chooseStudy(id));
  }

 private slots:
  void init() {
    QVERIFY(m_dir.isValid());
    const QString sub = m_dir.filePath(QString::number(QRandomGenerator::global()->generate()));
    m_db = std::make_unique<store::StudyDatabase>((sub + "/study.sqlite").toStdString());
    m_consent = std::make_unique<store::ConsentStore>((sub + "/consent.sqlite").toStdString());
    ui::MainWindowOptions options;
    options.version = "test";
    options.params.steps = 40;  // 1.2 s per part
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    m_runner = std::make_unique<ui::StudyRunner>(*m_window, *m_consent, "en");
    m_study = m_runner->createStudy("Test study", 2017, {});
    QVERIFY(m_runner->chooseStudy(m_study));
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
    QVERIFY(click("participantNext"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kConsent);
    QVERIFY(!button("consentNext")->isEnabled());
    QVERIFY(why().contains("consent"));
    QVERIFY(!m_runner->request(WorkflowAction::kNext));
    QVERIFY(!m_runner->startNextCondition());
    QVERIFY(!m_window->controller().hasSession());
    for (const store::RunRow& r : m_db->runs(m_runner->studyId()))
      QCOMPARE(r.status, store::RunStatus::kPlanned);
  }

  void thePartsRunInTheParticipantsOrderWithInstructionsAndBreaks() {
    const store::ParticipantRow p = toParts();
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParts);
    // a phrase of each condition's instructions
    const std::map<std::string, QString> phrase = {
        {"C", "The buttons are off"}, {"CF", "as before"}, {"F", "keep your wrist relaxed"}};
    for (int position = 0; position < 3; ++position) {
      QVERIFY(click("showInstructions"));
      const Condition* condition = findCondition(conditionOrders()[p.conditionOrder][position]);
      QVERIFY(participant()->showingMessage());
      QVERIFY(participant()->messageText().contains(phrase.at(std::string(condition->code))));
      QVERIFY(click("startPart"));
      QCOMPARE(m_window->controller().condition(), condition);
      waitFor(position < 2 ? S::kBreak : S::kComments);
      QVERIFY(participant()->showingMessage());  // the break, then the thanks
    }
    QCOMPARE(m_db->nextPosition(p.id), -1);
    QCOMPARE(m_runner->page(), ui::StudyRunner::kComments);
    int complete = 0;
    for (const store::RunRow& r : m_db->runs(m_runner->studyId())) {
      QCOMPARE(r.info.participantId, p.id);
      complete += r.status == store::RunStatus::kComplete;
      QCOMPARE(r.stepsLogged, std::int64_t(40));
    }
    QCOMPARE(complete, 3);
  }

  // item 1: instructions during a live run left the participant without the robot
  void theParticipantSeesTheRobotThroughoutARunAndNoInstructions() {
    chooseStudyWith([] {
      Parameters params;
      params.steps = 300;  // 9 s
      params.arm = "kinematic";
      return params;
    }());
    toParts();
    QVERIFY(click("showInstructions"));
    QVERIFY(click("startPart"));
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kRunning);
    QVERIFY(!participant()->showingMessage());
    QVERIFY(!button("showInstructions")->isEnabled());
    QVERIFY(button("showInstructions")->toolTip().contains("run is live"));
    QVERIFY(!m_runner->showInstructions());
    m_window->togglePause();
    QTRY_VERIFY(m_window->controller().status().state == SessionState::kPaused);
    QTest::qWait(300);  // a tick of the runner
    QVERIFY(!participant()->showingMessage());
    m_window->togglePause();
    // something else puts text on the participant's window: the runner brings the robot back
    participant()->showMessage("x", "y");
    QTRY_VERIFY_WITH_TIMEOUT(!participant()->showingMessage(), 1000);
    m_window->controller().stop();
    waitFor(S::kInstructions);  // stopped: the same part again, after its instructions
    QVERIFY(participant()->showingMessage());
  }

  // item 6: after a practice, again or continue; no practice during a live run
  void aPracticeCanBeRepeatedButNotDuringARun() {
    m_runner->enrol({});
    m_runner->recordConsent(consentFor(m_db->participant(m_runner->participantId()).code));
    QVERIFY(click("participantNext"));
    QVERIFY(click("consentNext"));
    QVERIFY(click("armbandNext"));
    QVERIFY(button("practiceRun")->isVisibleTo(m_runner->currentPage()));
    QVERIFY(!button("practiceAgain")->isVisibleTo(m_runner->currentPage()));
    QVERIFY(participant()->showingMessage());  // the practice instructions
    QVERIFY(click("practiceRun"));
    QVERIFY(!participant()->showingMessage());
    const std::int64_t run = m_window->controller().runId();
    QVERIFY(!button("practiceAgain")->isEnabled());
    QVERIFY(!button("practiceContinue")->isEnabled());
    QVERIFY(!m_runner->request(WorkflowAction::kRunPractice));
    QCOMPARE(m_window->controller().runId(), run);
    QVERIFY(!participant()->showingMessage());
    screenshot("practice-running");
    m_window->controller().stop();
    waitFor(S::kPracticeDone);
    QVERIFY(button("practiceAgain")->isVisibleTo(m_runner->currentPage()));
    QVERIFY(!button("practiceRun")->isVisibleTo(m_runner->currentPage()));
    QVERIFY(click("practiceAgain"));
    QVERIFY(m_window->controller().runId() != run);
    m_window->controller().stop();
    waitFor(S::kPracticeDone);
    QCOMPARE(m_runner->workflow().practicesRun(), 2);
    QVERIFY(click("practiceContinue"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParts);
  }

  // the practice lasts two minutes at the study's step period (it was 4000 steps whatever it was)
  void thePracticeLengthFollowsTheStepPeriod() {
    Parameters params;
    params.stepMs = 20.0;
    params.arm = "kinematic";
    chooseStudyWith(params);
    m_runner->enrol({});
    m_runner->recordConsent(consentFor(m_db->participant(m_runner->participantId()).code));
    click("participantNext");
    click("consentNext");
    click("armbandNext");
    QVERIFY(click("practiceRun"));
    QCOMPARE(m_window->controller().params().steps, std::int64_t(6000));
    QCOMPARE(m_window->controller().params().stepMs, 20.0);
    m_window->controller().stop();
    waitFor(S::kPracticeDone);
  }

  // item 6: Next with no study, OK on an empty name: disabled, and they say why
  void nextAndOkAreDisabledWithAReason() {
    const QString sub = m_dir.filePath("empty");
    m_runner.reset();
    m_window.reset();
    m_db = std::make_unique<store::StudyDatabase>((sub + "/study.sqlite").toStdString());
    m_window = std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"),
                                                ui::MainWindowOptions{});
    m_runner = std::make_unique<ui::StudyRunner>(*m_window, *m_consent, "en");
    m_runner->show();
    QCOMPARE(m_runner->page(), ui::StudyRunner::kStudy);
    QVERIFY(!button("studyNext")->isEnabled());
    QCOMPARE(button("studyNext")->toolTip(), QString("Choose a study first, or create one."));
    QVERIFY(why().contains("Choose a study first"));
    QVERIFY(!button("runSimulated")->isEnabled());
    screenshot("study-empty");

    ui::NewStudyDialog dialog(42);
    dialog.show();
    QVERIFY(!dialog.okButton()->isEnabled());
    QCOMPARE(dialog.whyText(), QString("Type a name for the study."));
    QTest::keyClicks(dialog.nameEdit(), "Pilot");
    QVERIFY(dialog.okButton()->isEnabled());
    QVERIFY(dialog.whyText().isEmpty());
    dialog.seedEdit()->setText("forty-two");
    QVERIFY(!dialog.okButton()->isEnabled());
    QVERIFY(dialog.whyText().contains("whole number"));
    dialog.seedEdit()->setText("42");
    QVERIFY(dialog.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/runner-new-study.png"));
  }

  // item 6: Start part N only after its instructions were on the participant's window
  void aPartStartsOnlyAfterItsInstructions() {
    toParts();
    QVERIFY(!button("startPart")->isEnabled());
    QVERIFY(why().contains("instructions"));
    QVERIFY(!m_runner->startNextCondition());
    QVERIFY(!m_window->controller().hasSession());
    screenshot("part-ready");
    QVERIFY(click("showInstructions"));
    QVERIFY(participant()->showingMessage());
    QVERIFY(button("startPart")->isEnabled());
    QCOMPARE(button("startPart")->text(), QString("Start part 1"));
    screenshot("part-instructions");
    QVERIFY(click("startPart"));
    QVERIFY(!participant()->showingMessage());  // the robot as soon as the part starts
    waitFor(S::kBreak);
    screenshot("part-break");
  }

  // item 6: the part's length, and the time left while it runs
  void thePartsLengthAndTimeLeftAreShown() {
    Parameters params;  // 10400 steps of 30 ms
    params.arm = "kinematic";
    chooseStudyWith(params);
    const store::ParticipantRow p = toParts();
    auto* page = static_cast<ui::PartPage*>(m_runner->currentPage());
    const Condition* first = findCondition(conditionOrders()[p.conditionOrder][0]);
    QCOMPARE(page->titleText(),
             QString("Part 1 of 3: %1, 5:12").arg(QString::fromUtf8(first->label.data())));
    click("showInstructions");
    click("startPart");
    QTRY_VERIFY_WITH_TIMEOUT(m_window->controller().status().step >= 40, 5000);
    // 5:11 or less left (10360 steps of 30 ms, or fewer), of 5:12
    QTRY_VERIFY2_WITH_TIMEOUT(
        page->stateText().contains(QRegularExpression("5:(0\\d|1[01]) left of 5:12")),
        qPrintable(page->stateText()), 3000);
    screenshot("part-running");
    m_window->controller().stop();
    waitFor(S::kInstructions);
  }

  // item 6: C+F, never CF
  void conditionsAreNamedWithThePapersLabels() {
    const store::ParticipantRow p = toParts();
    const QString order = QString::fromStdString(conditionOrderLabels(p.conditionOrder));
    QVERIFY(order.contains("C+F"));
    auto* page = static_cast<ui::PartPage*>(m_runner->currentPage());
    QVERIFY(page->titleText().contains(QRegularExpression("^Part 1 of 3: (C|C\\+F|F), ")));
    const QString shown = m_runner->findChild<QLabel*>("runnerHeader")->text();
    QVERIFY(shown.contains(order));
    QVERIFY(!shown.contains("CF"));
    for (QLabel* label : m_runner->findChildren<QLabel*>())
      QVERIFY2(!label->text().contains(QRegularExpression("\\bCF\\b")), qPrintable(label->text()));
    QVERIFY(m_runner->request(WorkflowAction::kBack));  // to the practice page
    QVERIFY(m_runner->request(WorkflowAction::kBack));
    QVERIFY(m_runner->request(WorkflowAction::kBack));
    QVERIFY(m_runner->request(WorkflowAction::kBack));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParticipant);
    auto* list = m_runner->currentPage()->findChild<QListWidget*>("participants");
    QVERIFY(list->item(0)->text().contains(order));
  }

  // item 5: the armband page puts the main window on a condition whose EMG panel is in use
  void theArmbandPageEnablesTheEmgPanel() {
    ui::EmgSourcePanel* panel = m_window->emgPanel();
    QCOMPARE(m_window->conditionBox()->currentData().toString(), QString("simCF"));
    // the default condition simulates the control signal: the panel's choices are greyed out
    QVERIFY(!panel->myoChoice()->isEnabled());
    m_runner->enrol({});
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    m_runner->recordConsent(consentFor(p.code));
    click("participantNext");
    QVERIFY(click("consentNext"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kArmband);
    QVERIFY(panel->myoChoice()->isEnabled());
    const ConditionOrder& order = conditionOrders()[p.conditionOrder];
    const std::string expected = std::string(order[0]) == "F" ? order[1] : order[0];
    QCOMPARE(m_window->conditionBox()->currentData().toString(), QString::fromStdString(expected));
    auto* health = m_runner->currentPage()->findChild<QLabel*>("armbandHealth");
    QCOMPARE(health->text(), panel->healthText());
    // a simulated participant is ready, but flagged: not a real participant's signal
    QVERIFY(button("armbandNext")->isEnabled());
    QVERIFY(m_runner->currentPage()
                ->findChild<QLabel*>("armbandPilot")
                ->isVisibleTo(m_runner->currentPage()));
    screenshot("armband");
    // a recording that is not there: not ready, and the page says what is wrong
    panel->fileChoice()->setChecked(true);
    panel->filePath()->setText(m_dir.filePath("missing.txt"));
    QVERIFY(!button("armbandNext")->isEnabled());
    QVERIFY(why().contains("missing.txt"));
    QVERIFY(health->text().contains("missing.txt"));
  }

  // the Simbody item: a study offers the arm, stores it, and its pages show it
  void theStudysArmIsChosenAndStored() {
    const auto armOf = [this](std::int64_t id) {
      return Parameters::fromJson(parseJson(m_db->study(id).parametersJson)).arm;
    };
    QCOMPARE(armOf(m_study), std::string("simbody"));  // the default for studies
    QCOMPARE(ui::NewStudyDialog(1).arm(), QString("simbody"));
    m_runner->request(WorkflowAction::kBack);
    // New study…: the dialog, filled in as the experimenter would, with the kinematic arm
    QTimer::singleShot(0, this, [] {
      auto* dialog = qobject_cast<ui::NewStudyDialog*>(QApplication::activeModalWidget());
      QVERIFY(dialog);
      QTest::keyClicks(dialog->nameEdit(), "Fast study");
      dialog->armBox()->setCurrentIndex(dialog->armBox()->findData("kinematic"));
      // what the participant sees, and a feedback budget
      dialog->showBandBox()->setChecked(false);
      dialog->showIntentBox()->setChecked(true);
      dialog->budgetBox()->setValue(25);
      dialog->okButton()->click();
    });
    QVERIFY(click("newStudy"));
    const std::int64_t fast =
        m_runner->currentPage()->findChild<QComboBox*>("studies")->currentData().toLongLong();
    QCOMPARE(m_db->study(fast).name, std::string("Fast study"));
    QCOMPARE(armOf(fast), std::string("kinematic"));
    const Parameters stored = Parameters::fromJson(parseJson(m_db->study(fast).parametersJson));
    QVERIFY(stored.display.showTarget);
    QVERIFY(!stored.display.showBand);
    QVERIFY(stored.display.showIntent);
    QVERIFY(!stored.display.showPlots);
    QCOMPARE(stored.feedback.budget, std::int64_t(25));
    QVERIFY(click("studyNext"));
    toParts();
    bool shown = false;
    for (QLabel* label : m_runner->currentPage()->findChildren<QLabel*>())
      shown = shown || label->text().contains("Arm: kinematic ideal servo");
    QVERIFY(shown);
    click("showInstructions");
    click("startPart");
    QCOMPARE(m_window->controller().params().arm, std::string("kinematic"));
    // the run records the study's display, and the participant's window follows it
    QVERIFY(m_window->controller().params().display.showIntent);
    ui::ParticipantWindow* participant = m_window->participantWindow();
    QVERIFY(participant);
    QVERIFY(participant->display().showIntent);
    QVERIFY(participant->armView()->options().ghost);
    QVERIFY(!participant->armView()->options().band);
    waitFor(S::kBreak);
  }

  // the task variants: a study records the punishment and the target motion chosen, and set
  // points the validator refuses are refused in the dialog, with its message
  void theStudysTaskIsChosenAndStored() {
    m_runner->request(WorkflowAction::kBack);
    const std::size_t before = m_db->studies().size();
    QTimer::singleShot(0, this, [] {
      auto* dialog = qobject_cast<ui::NewStudyDialog*>(QApplication::activeModalWidget());
      QVERIFY(dialog);
      QTest::keyClicks(dialog->nameEdit(), "Bad study");
      dialog->trajectoryBox()->setCurrentIndex(dialog->trajectoryBox()->findData("multi"));
      QVERIFY(dialog->okButton()->isEnabled());  // the given 0.35,0.8,1.22
      dialog->setPointsEdit()->setText("0.4");
      QVERIFY(!dialog->okButton()->isEnabled());
      QCOMPARE(dialog->whyText(), QString("The parameters are refused: setPoints: must name at "
                                          "least 2 set points for trajectory=multi, or the "
                                          "target never moves"));
      dialog->setPointsEdit()->setText("0.4,up");
      QVERIFY(!dialog->okButton()->isEnabled());
      QCOMPARE(dialog->whyText(),
               QString("The parameters are refused: parameter setPoints: cannot read \"0.4,up\""));
      dialog->setPointsEdit()->setText("0.4,3");  // past the joint's 1.5446 rad
      QVERIFY(!dialog->okButton()->isEnabled());
      QVERIFY(
          dialog->whyText().contains("setPoints: must be 1 to 1000 finite angles in the "
                                     "joint range"));
      QVERIFY(dialog->grab().save(QString(ACRL_SCREENSHOT_DIR) + "/new-study-refused.png"));
      dialog->okButton()->click();  // disabled: nothing happens
      QVERIFY(dialog->isVisible());
      dialog->reject();
    });
    QVERIFY(click("newStudy"));
    QCOMPARE(m_db->studies().size(), before);

    QTimer::singleShot(0, this, [] {
      auto* dialog = qobject_cast<ui::NewStudyDialog*>(QApplication::activeModalWidget());
      QVERIFY(dialog);
      QTest::keyClicks(dialog->nameEdit(), "Harder study");
      dialog->punishmentBox()->setCurrentIndex(dialog->punishmentBox()->findData("constant"));
      dialog->constantPunishmentBox()->setValue(0.5);
      dialog->trajectoryBox()->setCurrentIndex(dialog->trajectoryBox()->findData("multi"));
      dialog->setPointsEdit()->setText("0.4,1.1,0.7");
      QVERIFY(dialog->okButton()->isEnabled());
      QVERIFY(dialog->grab().save(QString(ACRL_SCREENSHOT_DIR) + "/new-study-task-en.png"));
      dialog->okButton()->click();
    });
    QVERIFY(click("newStudy"));
    QCOMPARE(m_db->studies().size(), before + 1);
    const std::int64_t harder =
        m_runner->currentPage()->findChild<QComboBox*>("studies")->currentData().toLongLong();
    QCOMPARE(m_db->study(harder).name, std::string("Harder study"));
    const Parameters stored = Parameters::fromJson(parseJson(m_db->study(harder).parametersJson));
    QCOMPARE(stored.get("punishment"), std::string("constant"));
    QCOMPARE(stored.task.reward.constantPunishment, 0.5);
    QCOMPARE(stored.get("trajectory"), std::string("multi"));
    QCOMPARE(stored.task.trajectory.setPoints, (std::vector<double>{0.4, 1.1, 0.7}));
    QCOMPARE(stored.steps, std::int64_t(40));  // the rest is the main window's

    // the dialog in German (the new strings' translations may still be missing); the German
    // translators are taken out again after, for the tests that follow
    const QList<QTranslator*> english = qApp->findChildren<QTranslator*>();
    QVERIFY(ui::installTranslations("de"));
    {
      ui::NewStudyDialog german(42);
      german.setParameters(stored);
      QTest::keyClicks(german.nameEdit(), "Schwerere Studie");
      german.show();
      QVERIFY(german.okButton()->isEnabled());
      QVERIFY(german.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/new-study-task-de.png"));
      QCOMPARE(german.windowTitle(), QString("Neue Studie"));
    }
    for (QTranslator* t : qApp->findChildren<QTranslator*>())
      if (!english.contains(t)) {
        QCoreApplication::removeTranslator(t);
        delete t;
      }
    QCOMPARE(ui::NewStudyDialog(1).windowTitle(), QString("New study"));
  }

  // item 6: Back where it is safe, never out of a live run
  void backGoesOneStepWhereItIsSafe() {
    toParts();
    QVERIFY(click("back"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kPractice);
    QVERIFY(click("back"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kArmband);
    QVERIFY(click("back"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kConsent);
    QVERIFY(click("consentNext"));
    QVERIFY(click("armbandNext"));
    QVERIFY(click("practiceContinue"));
    QVERIFY(click("showInstructions"));
    QVERIFY(click("startPart"));
    QVERIFY(!button("back")->isEnabled());
    QVERIFY(!m_runner->request(WorkflowAction::kBack));
    waitFor(S::kBreak);
    QVERIFY(!button("back")->isEnabled());  // the part is recorded
    QVERIFY(button("back")->toolTip().contains("recorded"));
  }

  void anInterruptedParticipantResumesAtTheNextUnfinishedPart() {
    const store::ParticipantRow p = toParts();
    click("showInstructions");
    click("startPart");
    waitFor(S::kBreak);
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
    QVERIFY(m_runner->chooseStudy(p.studyId));
    QVERIFY(m_runner->chooseParticipant(p.id));
    QVERIFY(click("participantNext"));
    QVERIFY(click("consentNext"));  // the consent given before holds
    QVERIFY(click("armbandNext"));
    QVERIFY(click("practiceContinue"));
    QCOMPARE(m_runner->workflow().position(), 1);
    QVERIFY(click("showInstructions"));
    QVERIFY(click("startPart"));
    QCOMPARE(std::string(m_window->controller().condition()->code),
             std::string(conditionOrders()[p.conditionOrder][1]));
    waitFor(S::kBreak);
    QCOMPARE(m_db->nextPosition(p.id), 2);
  }

  void withdrawalDeletesTheDataAndKeepsTheConsentWithItsDate() {
    const store::ParticipantRow p = toParts();
    click("showInstructions");
    click("startPart");
    QVERIFY(!m_runner->withdraw(true));  // never during a live run
    waitFor(S::kBreak);
    QVERIFY(m_runner->withdraw(true));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParticipant);
    for (const store::RunRow& r : m_db->runs(m_runner->studyId()))
      QVERIFY(r.info.participantId != p.id);
    QCOMPARE(m_db->participant(p.id).status, std::string("withdrawn"));
    const auto records = m_consent->records();
    QCOMPARE(records.size(), std::size_t(1));
    QVERIFY(!records[0].withdrawnUtc.empty());
  }

  // every page, clicked through, with a screenshot of each
  void aWholeParticipantByTheButtonsWithAScreenshotOfEachPage() {
    m_runner->request(WorkflowAction::kBack);
    m_runner->show();
    QCOMPARE(m_runner->page(), ui::StudyRunner::kStudy);
    screenshot("study");
    QVERIFY(click("studyNext"));
    QTimer::singleShot(0, this, [] {  // the enrolment's note
      auto* note = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
      QVERIFY(note);
      note->setTextValue("afternoon slot");
      note->accept();
    });
    QVERIFY(click("enrol"));
    QVERIFY(m_runner->participantId() != 0);
    QCOMPARE(m_db->participant(m_runner->participantId()).note, std::string("afternoon slot"));
    screenshot("participant");
    const store::ParticipantRow p = m_db->participant(m_runner->participantId());
    QVERIFY(click("participantNext"));
    screenshot("consent");
    m_runner->recordConsent(consentFor(p.code));
    screenshot("consent-given");
    QVERIFY(click("consentNext"));
    QVERIFY(click("armbandNext"));
    screenshot("practice");
    QVERIFY(click("practiceContinue"));
    for (int position = 0; position < 3; ++position) {
      QVERIFY(click("showInstructions"));
      QVERIFY(click("startPart"));
      waitFor(position < 2 ? S::kBreak : S::kComments);
    }
    auto* comments = m_runner->currentPage()->findChild<QPlainTextEdit*>("comments");
    QTest::keyClicks(comments, "Easier with the buttons.");
    screenshot("comments");
    QVERIFY(click("saveComments"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kDone);
    QCOMPARE(m_db->participant(p.id).comments, std::string("Easier with the buttons."));
    QCOMPARE(m_db->participant(p.id).status, std::string("complete"));
    screenshot("done");
    QVERIFY(click("nextParticipant"));
    QCOMPARE(m_runner->page(), ui::StudyRunner::kParticipant);
    QCOMPARE(m_runner->participantId(), std::int64_t(0));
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

  // runs on a worker: the GUI thread keeps handling events meanwhile
  void simulatedConditionsAreStoredWithTheStudy() {
    m_runner->request(WorkflowAction::kBack);
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    QVERIFY(m_runner->runSimulated(2));
    QVERIFY(!m_runner->runSimulated(2));  // one batch at a time
    QVERIFY(stored.wait(60000));
    QCOMPARE(stored.at(0).at(0).toInt(), 4);
    int simulated = 0;
    for (const store::RunRow& r : m_db->runs(m_runner->studyId())) {
      QCOMPARE(r.info.kind, store::RunKind::kSimulated);
      QCOMPARE(r.status, store::RunStatus::kComplete);
      QCOMPARE(r.stepsLogged, std::int64_t(40));
      ++simulated;
    }
    QCOMPARE(simulated, 4);
  }
};

QTEST_MAIN(StudyRunnerTest)
#include "test_study_runner.moc"
