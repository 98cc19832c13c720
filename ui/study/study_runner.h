#pragma once

#include <QLabel>
#include <QStackedWidget>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <optional>

#include "core/session/session_runner.h"
#include "core/store/consent_form.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/study/parameters.h"
#include "core/study/study_workflow.h"

namespace acrl {
namespace human {
struct Population;
}
namespace ui {

class MainWindow;
class RunnerPage;
class StudyPage;
class ParticipantPage;
class ConsentPage;
class ArmbandPage;
class PracticePage;
class PartPage;
class CommentsPage;
class DonePage;
class SimulatedRuns;

/// The experimenter's guided sequence through a study, one page per step: choose or create
/// the study, enrol (or resume) a participant, take consent, get the EMG source ready, an
/// optional practice, the three parts in the participant's order, the closing comments, done.
/// Sessions run in the main window; the participant's window shows what the workflow says.
///
/// Every rule is StudyWorkflow's: the runner feeds it facts (from the study database, the
/// consent store, the EMG source panel and the session controller), does the work of an
/// action the workflow allows, and shows the workflow's state. Buttons carry object names for
/// tests: newStudy, runSimulated, studyNext; enrol, withdraw, participantNext; consentShow,
/// consentNext; armbandNext; practiceRun, practiceAgain, practiceContinue; showInstructions,
/// startPart; saveComments; nextParticipant; and back on every page that has one.
///
/// GUI thread only.
class StudyRunner : public QWidget {
  Q_OBJECT

 public:
  /// The pages, in order. kParts holds each part's instructions, run and break.
  enum Page { kStudy, kParticipant, kConsent, kArmband, kPractice, kParts, kComments, kDone };

  StudyRunner(MainWindow& window, store::ConsentStore& consent, const QString& language,
              QWidget* parent = nullptr);
  ~StudyRunner() override;

  const StudyWorkflow& workflow() const { return m_workflow; }
  Page page() const { return static_cast<Page>(m_pages->currentIndex()); }
  /// The page shown (for tests that click its buttons).
  QWidget* currentPage() const { return m_pages->currentWidget(); }
  std::int64_t studyId() const { return m_studyId; }
  std::int64_t participantId() const { return m_participant ? m_participant->id : 0; }

  /// Selects a study and goes on to the participant step (the study page's Next); false when
  /// the workflow refuses.
  bool chooseStudy(std::int64_t studyId);
  /// Creates a study with the main window's parameters and the arm `arm` ("simbody" or
  /// "kinematic"), selects it and returns its id. Throws for a name already taken or an
  /// unreadable consent form.
  std::int64_t createStudy(const QString& name, quint64 seed, const QString& consentForm,
                           const QString& arm = "simbody");
  /// Creates a study with `params` (the new study dialog's choices over the main window's).
  std::int64_t createStudy(const QString& name, quint64 seed, const QString& consentForm,
                           const Parameters& params);
  /// Enrols a new participant (a note without identity) and selects them; false when refused.
  bool enrol(const QString& note);
  /// Selects an enrolled participant (to resume them); false when refused.
  bool chooseParticipant(std::int64_t participantId);
  /// Records a consent given in a ConsentDialog (or by a test).
  bool recordConsent(const store::ConsentRecord& record);
  bool hasValidConsent() const;
  /// Does `action` as its button does, with its work (a run started, the database written,
  /// dialogs for a new study, enrolment and withdrawal); false when the workflow refuses it or
  /// the work failed.
  bool request(WorkflowAction action);
  /// Shows the next part's instructions on the participant's window.
  bool showInstructions() { return request(WorkflowAction::kShowInstructions); }
  /// Starts the next part; refused until its instructions were shown.
  bool startNextCondition() { return request(WorkflowAction::kStartPart); }
  /// Withdraws the selected participant: study data deleted, consent marked withdrawn. Asks
  /// twice unless `confirmed`.
  bool withdraw(bool confirmed = false);
  /// Starts the study's simulated conditions (sim(C+F) and sim(C), `seeds` each) on a worker,
  /// with a progress dialog; simulatedRunsStored() reports. False when refused or busy.
  bool runSimulated(int seeds);
  /// Pilots the study in simulation (README.md, Piloting a study in simulation): enrols
  /// `participants` simulated participants of `population` and takes each through C, C+F and F
  /// in their order, as acrl-cli demo-study does, on a worker with a progress dialog; once they
  /// are all stored, starts the simulated conditions (`seeds` each). 0 participants: the
  /// simulated conditions alone. simulatedParticipantsStored(), then simulatedRunsStored()
  /// report; the study page says what was stored. False when refused or busy.
  bool runPilot(int seeds, const human::Population& population, int participants);
  /// Simulated runs or a pilot are going (one batch at a time).
  bool simulating() const;

 signals:
  /// The simulated runs ended, `stored` of them in the database.
  void simulatedRunsStored(int stored);
  /// The pilot's participants ended (done, cancelled or stopped), `runs` of theirs stored.
  void simulatedParticipantsStored(int runs);
  /// The workflow moved on or its facts changed (quitMeaning() may differ).
  void workflowChanged();

 private:
  void buildPages();
  void connectPages();
  void sync();
  void refreshFacts();
  ArmbandFacts probeArmband(QString* problem) const;
  void selectArmbandCondition();
  void showParticipantScreen();
  void tick();
  QString headerText() const;
  RunnerPage* runnerPage() const;

  void onStudySelected(std::int64_t studyId);
  void onSessionState(SessionState state);
  bool work(WorkflowAction action);
  bool openStudy();
  bool newStudy();
  bool askEnrol();
  bool askSimulated();
  void onSimulatedFinished(int stored, const QString& error);
  void takeConsent();
  bool launchRun(const PlannedRun& run);
  bool saveComments();
  void refreshStudies(std::int64_t selectId);
  void refreshParticipants();
  std::optional<StudyFacts> studyFacts(std::int64_t studyId, QString* name);
  ParticipantFacts participantFacts(const store::ParticipantRow& row) const;
  Parameters studyParameters() const;
  /// Runs a database action; on failure tells the experimenter and returns false.
  bool attempt(const std::function<void()>& action);

  QString screenTitle(ParticipantScreen screen) const;
  QString screenText(ParticipantScreen screen) const;
  QString instructions(const Condition& condition) const;

  MainWindow& m_window;
  store::StudyDatabase& m_db;
  store::ConsentStore& m_consent;
  QString m_language;
  StudyWorkflow m_workflow;
  std::int64_t m_studyId = 0;
  QString m_studyName;
  std::optional<store::ParticipantRow> m_participant;
  std::optional<store::ConsentForm> m_form;
  WorkflowState m_shownState = WorkflowState::kStudy;
  ParticipantScreen m_shownScreen = ParticipantScreen::kWelcome;
  QString m_shownText;
  QString m_armbandProblem;
  bool m_launching = false;  // while launchRun() starts the study's run
  QTimer m_tick;

  QLabel* m_header;
  QStackedWidget* m_pages;
  StudyPage* m_studyPage;
  ParticipantPage* m_participantPage;
  ConsentPage* m_consentPage;
  ArmbandPage* m_armbandPage;
  PracticePage* m_practicePage;
  PartPage* m_partPage;
  CommentsPage* m_commentsPage;
  DonePage* m_donePage;
  SimulatedRuns* m_simulated;
  /// The pilot under way: its simulated conditions start once its participants are stored.
  struct Pilot {
    int seeds = 0;
    int participants = 0;
    QString population;
  };
  std::optional<Pilot> m_pilot;
  QString m_pilotResult;  // what the pilot stored, for the study page's note
};

}  // namespace ui
}  // namespace acrl
