// The study runner's "Run simulated conditions…" with simulated participants (README.md,
// Piloting a study in simulation): through its dialogs, a number of participants and a
// population (built-in or a file), then the pilot on a worker with its progress, the
// participants each through C, C+F and F, then the simulated conditions; a refused population
// file says why (file, line, key) and stores nothing. Screenshots of each dialog.
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <map>
#include <set>

#include "core/human/population.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "modal_answer.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/study/runner_page.h"
#include "ui/study/simulated_runs.h"
#include "ui/study/study_runner.h"

using namespace acrl;
using test::whenModal;

class SimulatedPilotTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  QString m_sub;
  std::unique_ptr<store::StudyDatabase> m_db;
  std::unique_ptr<store::ConsentStore> m_consent;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<ui::StudyRunner> m_runner;
  std::int64_t m_study = 0;

  void save(QWidget& widget, const char* name) {
    QVERIFY(widget.grab().save(QString(ACRL_SCREENSHOT_DIR) + "/pilot-" + name + ".png"));
  }

  // Answers an integer dialog of the runner with `value`, after checking its label says `about`.
  static void answerInt(QWidget& modal, const QString& about, int value, const char* shot,
                        SimulatedPilotTest* self) {
    auto* dialog = qobject_cast<QInputDialog*>(&modal);
    QVERIFY(dialog);
    QVERIFY2(dialog->labelText().contains(about), qPrintable(dialog->labelText()));
    if (shot) self->save(*dialog, shot);
    dialog->setIntValue(value);
    dialog->accept();
  }

  // The next three dialogs of "Run simulated conditions…": `seeds`, `participants`, then, with
  // participants, the population `choice` (a built-in name or "Population file…"); `after`
  // then says what to do with the dialogs that follow.
  void answerRunSimulated(int seeds, int participants, const QString& choice = {},
                          bool shots = false, std::function<void()> after = {}) {
    whenModal([=](QWidget& seedsDialog) {
      answerInt(seedsDialog, "sim(C+F)", seeds, shots ? "seeds" : nullptr, this);
      whenModal([=](QWidget& countDialog) {
        answerInt(countDialog, "0: none", participants, shots ? "participants" : nullptr, this);
        if (participants == 0) return;
        whenModal([=](QWidget& populationDialog) {
          auto* dialog = qobject_cast<QInputDialog*>(&populationDialog);
          QVERIFY(dialog);
          // the built-ins, the default paper2017 first, then a file
          const QStringList items = dialog->comboBoxItems();
          QCOMPARE(items, ui::SimulatedRuns::populationChoices());
          QCOMPARE(items.first(), QString("paper2017"));
          QVERIFY(items.contains("even"));
          QCOMPARE(items.last(), QString("Population file…"));
          if (shots) save(*dialog, "population");
          dialog->setTextValue(choice);
          dialog->accept();
          if (after) after();
        });
      });
    });
  }

  // Types `path` as the file's name and presses Open.
  static void typeFileName(QFileDialog& dialog, const QString& path) {
    auto* name = dialog.findChild<QLineEdit*>("fileNameEdit");
    QVERIFY(name);
    name->setText(path);
    static_cast<QDialog&>(dialog).accept();  // QFileDialog's own, which checks the file is there
  }

  void answerFileDialog(const QString& path) {
    whenModal([path](QWidget& modal) {
      auto* dialog = qobject_cast<QFileDialog*>(&modal);
      QVERIFY(dialog);
      typeFileName(*dialog, path);
    });
  }

  QString writeFile(const char* name, const QByteArray& text) {
    const QString path = m_sub + "/" + name;
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(text);
    return path;
  }

  std::vector<store::RunRow> simulatedConditionRuns() {
    std::vector<store::RunRow> out;
    for (const store::RunRow& r : m_db->runs(m_study))
      if (r.info.kind == store::RunKind::kSimulated) out.push_back(r);
    return out;
  }

  QString note() { return static_cast<ui::RunnerPage*>(m_runner->currentPage())->noteText(); }

  // Each of `population`'s `count` participants through C, C+F and F, complete, named after it.
  void checkParticipants(const std::string& population, std::size_t count) {
    const std::vector<store::ParticipantRow> people = m_db->participants(m_study);
    QCOMPARE(people.size(), count);
    std::set<std::string> codes;
    for (const store::ParticipantRow& p : people) {
      codes.insert(p.code);
      QCOMPARE(p.status, std::string("complete"));
      const std::vector<store::RunRow> runs = m_db->participantRuns(p.id);
      QCOMPARE(runs.size(), std::size_t(3));
      std::map<std::string, store::RunRow> byCondition;
      for (const store::RunRow& r : runs) {
        QCOMPARE(r.status, store::RunStatus::kComplete);
        QCOMPARE(r.stepsLogged, std::int64_t(40));
        byCondition[r.info.condition] = r;
      }
      QCOMPARE(byCondition.size(), std::size_t(3));
      const std::string person = "simulated participant (" + population + ")";
      const std::string trainer = "simulated trainer (" + population + ")";
      QCOMPARE(byCondition.at("C").info.emgSource, person);
      QCOMPARE(byCondition.at("C").info.feedbackSource, std::string("none"));
      QCOMPARE(byCondition.at("CF").info.emgSource, person);
      QCOMPARE(byCondition.at("CF").info.feedbackSource, trainer);
      QCOMPARE(byCondition.at("F").info.emgSource, std::string("simulated"));
      QCOMPARE(byCondition.at("F").info.feedbackSource, trainer);
    }
    QCOMPARE(codes.size(), count);  // so many people, not one enrolled again
  }

 private slots:
  void init() {
    QVERIFY(m_dir.isValid());
    m_sub = m_dir.filePath(QString::number(QRandomGenerator::global()->generate()));
    m_db = std::make_unique<store::StudyDatabase>((m_sub + "/study.sqlite").toStdString());
    m_consent = std::make_unique<store::ConsentStore>((m_sub + "/consent.sqlite").toStdString());
    ui::MainWindowOptions options;
    options.version = "test";
    options.params.steps = 40;
    m_window =
        std::make_unique<ui::MainWindow>(*m_db, new ui::EmgSourcePanel("simulated"), options);
    m_runner = std::make_unique<ui::StudyRunner>(*m_window, *m_consent, "en");
    m_study = m_runner->createStudy("Pilot study", 2017, {});
    QVERIFY(m_runner->chooseStudy(m_study));
    m_runner->request(WorkflowAction::kBack);  // the study page, where the button is
    QCOMPARE(m_runner->page(), ui::StudyRunner::kStudy);
    m_runner->show();
  }
  void cleanup() {
    QCOMPARE(test::pendingModalAnswers(), 0);  // every dialog expected came
    m_runner.reset();
    m_window.reset();
    m_consent.reset();
    m_db.reset();
  }

  void participantsOfPaper2017ThenTheSimulatedConditions() {
    QSignalSpy piloted(m_runner.get(), &ui::StudyRunner::simulatedParticipantsStored);
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    answerRunSimulated(2, 3, "paper2017", true);
    auto* button = m_runner->currentPage()->findChild<QPushButton*>("runSimulated");
    QVERIFY(button && button->isEnabled());
    button->click();
    // the progress, window-modal over the runner, while the worker pilots
    auto* progress = m_runner->findChild<QProgressDialog*>();
    QVERIFY(progress);
    QVERIFY(progress->isVisible());
    // (the plural's English forms come with the translations, which tests do not load)
    QVERIFY2(progress->labelText().startsWith("Piloting 3 simulated participant") &&
                 progress->labelText().endsWith("of paper2017…"),
             qPrintable(progress->labelText()));
    QCOMPARE(progress->maximum(), 9);
    save(*progress, "progress");
    // one batch at a time
    QVERIFY(m_runner->simulating());
    QVERIFY(!m_runner->runSimulated(2));
    QVERIFY(!m_runner->runPilot(2, human::loadPopulation("paper2017"), 1));
    QVERIFY(piloted.wait(120000));
    QCOMPARE(piloted.at(0).at(0).toInt(), 9);
    // the simulated conditions follow on their own
    QVERIFY(stored.wait(60000));
    QCOMPARE(stored.at(0).at(0).toInt(), 4);
    QVERIFY(!m_runner->simulating());

    checkParticipants("paper2017", 3);
    std::map<std::string, int> conditions;
    for (const store::RunRow& r : simulatedConditionRuns()) {
      QCOMPARE(r.status, store::RunStatus::kComplete);
      ++conditions[r.info.condition];
    }
    QCOMPARE(conditions, (std::map<std::string, int>{{"simC", 2}, {"simCF", 2}}));
    QCOMPARE(m_db->runs(m_study).size(), std::size_t(9 + 4));
    // the study page says what was stored
    QCOMPARE(m_runner->page(), ui::StudyRunner::kStudy);
    QVERIFY2(note().startsWith("3 simulated participant") &&
                 note().contains("of paper2017 piloted through C, C+F and F (9 runs).") &&
                 note().contains(" 4 run") && note().endsWith("of sim(C+F) and sim(C) stored."),
             qPrintable(note()));
    QVERIFY(m_runner->currentPage()->findChild<QLabel*>("note")->isVisible());
    QTest::qWait(50);  // the page lays itself out again for the note, as it does when shown
    save(*m_runner, "done");
    // and the participant page lists them
    QVERIFY(m_runner->request(WorkflowAction::kNext));
    auto* list = m_runner->currentPage()->findChild<QListWidget*>();
    QVERIFY(list);
    QCOMPARE(list->count(), 3);
  }

  void aSecondPilotBringsNewPeople() {
    QVERIFY(m_runner->runPilot(1, human::loadPopulation("paper2017"), 2));
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    QVERIFY(stored.wait(120000));
    QVERIFY(m_runner->runPilot(1, human::loadPopulation("paper2017"), 1));
    QVERIFY(stored.wait(120000));
    checkParticipants("paper2017", 3);
    QCOMPARE(simulatedConditionRuns().size(), std::size_t(4));
  }

  // cancelled in its progress dialog: what was stored stays, the simulated conditions never start
  void aCancelledPilotStartsNoSimulatedConditions() {
    QSignalSpy piloted(m_runner.get(), &ui::StudyRunner::simulatedParticipantsStored);
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    QVERIFY(m_runner->runPilot(2, human::loadPopulation("paper2017"), 200));
    auto* progress = m_runner->findChild<QProgressDialog*>();
    QVERIFY(progress);
    auto* cancel = progress->findChild<QPushButton*>();
    QVERIFY(cancel);
    QCOMPARE(cancel->text(), QString("Cancel"));
    cancel->click();
    QVERIFY(piloted.wait(60000));
    const int runs = piloted.at(0).at(0).toInt();
    QVERIFY(runs < 600);
    QTest::qWait(200);
    QCOMPARE(stored.count(), 0);
    QVERIFY(!m_runner->simulating());
    QVERIFY(simulatedConditionRuns().empty());
    QVERIFY2(note().startsWith("Pilot cancelled.") &&
                 note().endsWith("The simulated conditions were not started."),
             qPrintable(note()));
  }

  void noParticipantsRunsTheSimulatedConditionsAlone() {
    QSignalSpy piloted(m_runner.get(), &ui::StudyRunner::simulatedParticipantsStored);
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    answerRunSimulated(1, 0);  // no population is asked
    QVERIFY(m_runner->request(WorkflowAction::kRunSimulated));
    QVERIFY(stored.wait(60000));
    QCOMPARE(stored.at(0).at(0).toInt(), 2);
    QCOMPARE(piloted.count(), 0);
    QVERIFY(m_db->participants(m_study).empty());
    QCOMPARE(simulatedConditionRuns().size(), std::size_t(2));
    QVERIFY2(note().startsWith("2 run") && note().endsWith("of sim(C+F) and sim(C) stored."),
             qPrintable(note()));
  }

  void aPopulationFileIsPilotedUnderItsName() {
    const QString path = writeFile("lab.json", R"({
      "name": "lab",
      "control": {"delayMeanSteps": {"mean": 18, "sd": 2, "min": 10, "max": 30}},
      "feedbackStyles": [
        {"name": "all", "feedback": {"pressesPerStep": {"from": 0.01, "span": 0.02}}}
      ]
    })");
    QSignalSpy stored(m_runner.get(), &ui::StudyRunner::simulatedRunsStored);
    answerRunSimulated(1, 2, "Population file…", false, [this, path] { answerFileDialog(path); });
    QVERIFY(m_runner->request(WorkflowAction::kRunSimulated));
    QVERIFY(stored.wait(120000));
    checkParticipants("lab", 2);
    QCOMPARE(simulatedConditionRuns().size(), std::size_t(2));
  }

  void aRefusedPopulationFileSaysWhyAndStoresNothing() {
    const QString path = writeFile("bad.json",
                                   "{\"name\": \"x\",\n \"control\": {\"delay\": 3},\n"
                                   " \"feedbackStyles\": [{}]}");
    QString message;
    answerRunSimulated(1, 2, "Population file…", false, [this, path, &message] {
      whenModal([this, path, &message](QWidget& fileDialog) {
        auto* dialog = qobject_cast<QFileDialog*>(&fileDialog);
        QVERIFY(dialog);
        typeFileName(*dialog, path);
        whenModal([this, &message](QWidget& modal) {  // the refusal
          auto* box = qobject_cast<QMessageBox*>(&modal);
          QVERIFY(box);
          message = box->text();
          save(*box, "refused");
          QVERIFY(test::clickBoxButton(modal, QMessageBox::AcceptRole));
        });
      });
    });
    QVERIFY(!m_runner->request(WorkflowAction::kRunSimulated));
    QCOMPARE(message, path + " line 2, column 23: control.delay: unknown key");
    QVERIFY(!m_runner->simulating());
    QVERIFY(!m_runner->findChild<QProgressDialog*>());
    QVERIFY(m_db->participants(m_study).empty());
    QVERIFY(m_db->runs(m_study).empty());
    QVERIFY(note().isEmpty());
  }
};

QTEST_MAIN(SimulatedPilotTest)
#include "test_simulated_pilot.moc"
