#include "ui/study/study_runner.h"

#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QRandomGenerator>
#include <QStringList>
#include <QVBoxLayout>
#include <cstddef>
#include <iterator>

#include "core/human/population.h"
#include "core/study/randomizer.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/study/armband_page.h"
#include "ui/study/comments_page.h"
#include "ui/study/consent_dialog.h"
#include "ui/study/consent_page.h"
#include "ui/study/done_page.h"
#include "ui/study/new_study_dialog.h"
#include "ui/study/part_page.h"
#include "ui/study/participant_page.h"
#include "ui/study/practice_page.h"
#include "ui/study/simulated_runs.h"
#include "ui/study/study_labels.h"
#include "ui/study/study_page.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kTickMs = 250;  // the time left and the participant's screen

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString code(const Condition& c) {
  return QString::fromUtf8(c.code.data(), static_cast<int>(c.code.size()));
}

StudyRunner::Page pageFor(WorkflowState state) {
  using R = StudyRunner;
  // the page of each WorkflowState, in its order: the practice's three steps share a page, and
  // so do the four of the parts (ready, instructions, running, break)
  static constexpr R::Page kPages[] = {R::kStudy,    R::kParticipant, R::kConsent,  R::kArmband,
                                       R::kPractice, R::kPractice,    R::kPractice, R::kParts,
                                       R::kParts,    R::kParts,       R::kParts,    R::kComments,
                                       R::kDone};
  static_assert(std::size(kPages) == static_cast<std::size_t>(WorkflowState::kDone) + 1);
  const auto i = static_cast<std::size_t>(state);
  return i < std::size(kPages) ? kPages[i] : R::kParts;
}

bool live(SessionState s) { return s == SessionState::kRunning || s == SessionState::kPaused; }

}  // namespace

StudyRunner::StudyRunner(MainWindow& window, store::ConsentStore& consent, const QString& language,
                         QWidget* parent)
    : QWidget(parent, Qt::Window),
      m_window(window),
      m_db(window.database()),
      m_consent(consent),
      m_language(language),
      m_header(new QLabel(this)),
      m_pages(new QStackedWidget(this)),
      m_simulated(new SimulatedRuns(this)) {
  setWindowTitle(tr("Study runner"));
  auto* layout = new QVBoxLayout(this);
  m_header->setObjectName("runnerHeader");
  m_header->setStyleSheet(theme::textStyle(theme::quiet(palette())));
  layout->addWidget(m_header);
  layout->addWidget(m_pages, 1);
  buildPages();
  connectPages();
  SessionController& controller = m_window.controller();
  m_workflow.setOutsideRunLive(controller.hasSession() && live(controller.status().state));
  connect(&controller, &SessionController::stateChanged, this, &StudyRunner::onSessionState);
  if (EmgSourcePanel* panel = m_window.emgPanel()) {
    connect(panel, &EmgSourcePanel::healthChanged, this, &StudyRunner::sync);
    connect(panel->filePath(), &QLineEdit::textChanged, this, &StudyRunner::sync);
  }
  m_tick.setInterval(kTickMs);
  connect(&m_tick, &QTimer::timeout, this, &StudyRunner::tick);
  m_tick.start();
  refreshStudies(0);
  resize(620, 520);
  setMinimumSize(560, 480);  // every page reads in every language from this size up
}

StudyRunner::~StudyRunner() = default;

void StudyRunner::buildPages() {
  m_studyPage = new StudyPage(m_workflow, this);
  m_participantPage = new ParticipantPage(m_workflow, this);
  m_consentPage = new ConsentPage(m_workflow, this);
  m_armbandPage = new ArmbandPage(m_workflow, this);
  m_practicePage = new PracticePage(m_workflow, this);
  m_partPage = new PartPage(m_workflow, this);
  m_commentsPage = new CommentsPage(m_workflow, this);
  m_donePage = new DonePage(m_workflow, this);
  // in the order of Page
  for (RunnerPage* page : std::initializer_list<RunnerPage*>{
           m_studyPage, m_participantPage, m_consentPage, m_armbandPage, m_practicePage, m_partPage,
           m_commentsPage, m_donePage}) {
    m_pages->addWidget(page);
    connect(page, &RunnerPage::actionRequested, this, &StudyRunner::request);
  }
}

void StudyRunner::connectPages() {
  connect(m_studyPage, &StudyPage::studySelected, this, &StudyRunner::onStudySelected);
  connect(m_participantPage, &ParticipantPage::participantChosen, this,
          &StudyRunner::chooseParticipant);
  connect(m_consentPage, &ConsentPage::consentRequested, this, &StudyRunner::takeConsent);
  connect(m_simulated, &SimulatedRuns::finished, this, &StudyRunner::onSimulatedFinished);
}

RunnerPage* StudyRunner::runnerPage() const {
  return static_cast<RunnerPage*>(m_pages->currentWidget());
}

// ---- showing the workflow ----

void StudyRunner::sync() {
  if (m_participant && !m_workflow.participant()) {  // let go of: back, withdrawn, done
    m_participant.reset();
    refreshParticipants();
  }
  refreshFacts();
  const WorkflowState state = m_workflow.state();
  if (state == WorkflowState::kArmband && m_shownState != WorkflowState::kArmband)
    selectArmbandCondition();
  m_shownState = state;
  m_pages->setCurrentIndex(pageFor(state));
  m_header->setText(headerText());
  if (EmgSourcePanel* panel = m_window.emgPanel())
    m_armbandPage->setHealth(panel->healthText(), m_armbandProblem);
  runnerPage()->refresh();
  showParticipantScreen();
  emit workflowChanged();
}

void StudyRunner::refreshFacts() {
  m_workflow.setConsentValid(hasValidConsent());
  // the source cannot change under a live run (the panel locks it), and the run holds it
  if (!m_workflow.runLive()) m_workflow.setArmband(probeArmband(&m_armbandProblem));
}

ArmbandFacts StudyRunner::probeArmband(QString* problem) const {
  EmgSourcePanel* panel = m_window.emgPanel();
  if (!panel) {
    *problem = tr("This window has no EMG source panel.");
    return {};
  }
  // the panel says whether a session could start with its source by filling a scratch setup
  SessionSetup probe;
  probe.params = m_window.parameters();
  try {
    if (m_studyId) probe.params = studyParameters();
  } catch (const std::exception&) {  // an unreadable study: the main window's step period
  }
  problem->clear();
  const bool ready = panel->fillSetup(probe, problem);
  return {ready, ready && panel->myoChoice()->isChecked()};
}

void StudyRunner::selectArmbandCondition() {
  const Condition* c = m_workflow.armbandCondition();
  QComboBox* box = m_window.conditionBox();
  const int index = c ? box->findData(code(*c)) : -1;
  if (index < 0 || !box->isEnabled()) {
    m_armbandPage->setSelectedCondition({});
    return;
  }
  box->setCurrentIndex(index);  // the main window's EMG source panel is in use for it
  m_armbandPage->setSelectedCondition(StudyLabels::condition(*c));
}

void StudyRunner::showParticipantScreen() {
  const ParticipantScreen screen = m_workflow.participantScreen();
  ParticipantWindow* participant = m_window.participantWindow();
  const QString text = screen == ParticipantScreen::kRobot ? QString() : screenText(screen);
  const bool changed = screen != m_shownScreen || text != m_shownText;
  m_shownScreen = screen;
  m_shownText = text;
  if (screen == ParticipantScreen::kRobot) {  // whenever a run is live, whatever else happened
    if (participant && participant->showingMessage()) participant->showRobot();
    return;
  }
  if (!participant) {
    if (!changed || screen == ParticipantScreen::kWelcome) return;  // opened when it has news
    m_window.showParticipantWindow();
    participant = m_window.participantWindow();
  }
  if (!participant->showingMessage() || participant->messageText() != text)
    participant->showMessage(screenTitle(screen), text);
}

void StudyRunner::tick() {
  if (m_workflow.runLive()) runnerPage()->showProgress(m_window.controller().status().step);
  if (m_workflow.state() == WorkflowState::kArmband)
    if (EmgSourcePanel* panel = m_window.emgPanel())
      m_armbandPage->setHealth(panel->healthText(), m_armbandProblem);
  showParticipantScreen();
}

QString StudyRunner::headerText() const {
  const std::optional<ParticipantFacts>& p = m_workflow.participant();
  QString text;
  if (m_workflow.study()) text = tr("Study: %1").arg(m_studyName);
  if (p)
    text +=
        tr("   Participant: %1, order %2").arg(qs(p->code), StudyLabels::order(p->conditionOrder));
  return text;
}

// ---- facts from the database ----

std::optional<StudyFacts> StudyRunner::studyFacts(std::int64_t studyId, QString* name) {
  std::optional<StudyFacts> facts;
  attempt([&] {
    const store::StudyRow row = m_db.study(studyId);
    *name = qs(row.name);
    const Parameters params = Parameters::fromJson(parseJson(row.parametersJson));
    facts = StudyFacts{row.seed, params.steps, params.stepMs, params.arm};
  });
  return facts;
}

ParticipantFacts StudyRunner::participantFacts(const store::ParticipantRow& row) const {
  ParticipantFacts f;
  f.code = row.code;
  f.enrolIndex = row.enrolIndex;
  f.conditionOrder = row.conditionOrder;
  f.withdrawn = row.status == "withdrawn";
  f.nextPosition = f.withdrawn ? -1 : m_db.nextPosition(row.id);
  // the latest run at each position holds the planned seed (a rerun keeps it)
  for (const store::RunRow& r : m_db.participantRuns(row.id))
    if (r.info.orderPosition >= 0 && r.info.orderPosition < StudyWorkflow::kParts)
      f.partSeeds[static_cast<std::size_t>(r.info.orderPosition)] = r.info.seed;
  return f;
}

Parameters StudyRunner::studyParameters() const {
  return Parameters::fromJson(parseJson(m_db.study(m_studyId).parametersJson));
}

bool StudyRunner::attempt(const std::function<void()>& action) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {  // a full disk, a locked or damaged file: say so, keep going
    QMessageBox::warning(this, tr("Study database"), qs(e.what()));
    return false;
  }
}

void StudyRunner::refreshStudies(std::int64_t selectId) {
  std::vector<store::StudyRow> studies;
  attempt([&] { studies = m_db.studies(); });
  m_studyPage->setStudies(studies, selectId);  // selects one, which syncs
}

void StudyRunner::refreshParticipants() {
  std::vector<ParticipantEntry> entries;
  attempt([&] {
    for (const store::ParticipantRow& p : m_db.participants(m_studyId))
      entries.push_back({p, p.status == "withdrawn" ? -1 : m_db.nextPosition(p.id)});
  });
  m_participantPage->setParticipants(entries, participantId());
}

// ---- actions ----

bool StudyRunner::request(WorkflowAction action) {
  refreshFacts();
  if (!m_workflow.allowed(action)) {
    sync();  // the page shows why
    return false;
  }
  // these record themselves, being also called directly
  if (action == WorkflowAction::kWithdraw) return withdraw(false);
  if (action == WorkflowAction::kEnrol) return askEnrol();
  if (action == WorkflowAction::kRunSimulated) return askSimulated();
  const bool done = work(action);
  if (done) m_workflow.apply(action);
  sync();
  return done;
}

// The work an allowed action needs before the workflow records it.
bool StudyRunner::work(WorkflowAction action) {
  switch (action) {
    case WorkflowAction::kNext:
      return m_workflow.state() != WorkflowState::kStudy || openStudy();
    case WorkflowAction::kNewStudy:
      return newStudy();
    case WorkflowAction::kRunPractice:
      return launchRun(m_workflow.plannedPractice());
    case WorkflowAction::kStartPart:
      return launchRun(m_workflow.plannedPart());
    case WorkflowAction::kSaveComments:
      return saveComments();
    default:  // back, continue, instructions, next participant: the workflow's own
      return true;
  }
}

void StudyRunner::onStudySelected(std::int64_t studyId) {
  QString name;
  const std::optional<StudyFacts> facts = studyId ? studyFacts(studyId, &name) : std::nullopt;
  if (m_workflow.selectStudy(facts) == Refusal::kNone) {
    if (m_studyId != (facts ? studyId : 0)) m_studyPage->setNote({});  // another study's news
    m_studyId = facts ? studyId : 0;
    m_studyName = name;
  }
  sync();
}

bool StudyRunner::chooseStudy(std::int64_t studyId) {
  refreshStudies(studyId);
  return m_studyId == studyId && request(WorkflowAction::kNext);
}

// The study's Next: its consent form, and its participants.
bool StudyRunner::openStudy() {
  store::StudyRow study;
  if (!attempt([&] { study = m_db.study(m_studyId); })) return false;
  const std::string source = study.consentForm == "builtin"
                                 ? store::defaultConsentFormSource(m_language.toStdString())
                                 : study.consentForm;
  try {
    m_form = store::ConsentForm::load(source);
  } catch (const std::exception& e) {
    m_form.reset();  // no consent can be taken: the consent page says so
    QMessageBox::warning(this, tr("Consent form"), qs(e.what()));
  }
  m_consentPage->setFormVersion(m_form ? qs(m_form->version) : QString());
  m_participant.reset();
  refreshParticipants();
  return true;
}

std::int64_t StudyRunner::createStudy(const QString& name, quint64 seed, const QString& consentForm,
                                      const QString& arm) {
  Parameters params = m_window.parameters();
  params.arm = arm.toStdString();
  return createStudy(name, seed, consentForm, params);
}

std::int64_t StudyRunner::createStudy(const QString& name, quint64 seed, const QString& consentForm,
                                      const Parameters& params) {
  const std::string form =
      consentForm.isEmpty() ? std::string("builtin") : consentForm.toStdString();
  if (form != "builtin") store::ConsentForm::load(form);  // refuse an unreadable form now
  const std::int64_t id = m_db.createStudy(name.toStdString(), seed, params.toJson().dump(), form);
  refreshStudies(id);
  return id;
}

bool StudyRunner::newStudy() {
  NewStudyDialog dialog(QRandomGenerator::global()->bounded(1, 1000000), this);
  dialog.setParameters(m_window.parameters());
  if (dialog.exec() != QDialog::Accepted) return false;
  try {
    // the main window's parameters, with the arm, the display and the budget chosen
    Parameters params = m_window.parameters();
    dialog.applyTo(params);
    createStudy(dialog.name(), dialog.seed(), dialog.consentForm(), params);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("New study"), qs(e.what()));
    return false;
  }
  return true;
}

bool StudyRunner::askSimulated() {
  bool ok = false;
  const int seeds = QInputDialog::getInt(
      this, tr("Simulated conditions"), tr("Runs of sim(C+F) and of sim(C):"), 30, 1, 1000, 1, &ok);
  if (!ok) return false;
  const int participants = QInputDialog::getInt(
      this, tr("Simulated participants"),
      tr("Simulated participants to pilot first, each through C, C+F and F (0: none):"), 0, 0, 1000,
      1, &ok);
  if (!ok) return false;
  if (participants == 0) return runSimulated(seeds);
  // cancelled, or a refused population file (its message said why): nothing is stored
  const std::optional<human::Population> population = SimulatedRuns::askPopulation(this);
  return population && runPilot(seeds, *population, participants);
}

bool StudyRunner::simulating() const { return m_simulated->running(); }

bool StudyRunner::runSimulated(int seeds) {
  if (!m_workflow.allowed(WorkflowAction::kRunSimulated) || simulating()) return false;
  store::StudyRow study;
  if (!attempt([&] { study = m_db.study(m_studyId); })) return false;
  if (!m_simulated->start(m_db.path(), study,
                          StudyWorkflow::plannedSimulatedRuns(*m_workflow.study(), seeds)))
    return false;
  m_workflow.apply(WorkflowAction::kRunSimulated);
  return true;
}

bool StudyRunner::runPilot(int seeds, const human::Population& population, int participants) {
  if (participants <= 0) return runSimulated(seeds);
  if (!m_workflow.allowed(WorkflowAction::kRunSimulated) || simulating()) return false;
  store::StudyRow study;
  if (!attempt([&] { study = m_db.study(m_studyId); })) return false;
  if (!m_simulated->startParticipants(m_db.path(), study, population, participants)) return false;
  m_pilot = Pilot{seeds, participants, qs(population.name)};
  m_pilotResult.clear();
  m_studyPage->setNote({});
  m_workflow.apply(WorkflowAction::kRunSimulated);
  return true;
}

// A batch ended: a pilot's participants (then its simulated conditions start), or the
// simulated conditions. The study page says what was stored; an error is told at once.
void StudyRunner::onSimulatedFinished(int stored, const QString& error) {
  if (m_pilot) {
    const Pilot pilot = *m_pilot;
    m_pilot.reset();
    if (m_studyId) refreshParticipants();  // the participant page lists them
    emit simulatedParticipantsStored(stored);
    const QString piloted = tr("%n run(s) of simulated participants (%1) stored.", nullptr, stored)
                                .arg(pilot.population);
    if (!error.isEmpty()) {
      QMessageBox::warning(this, tr("Simulated participants"),
                           tr("The pilot stopped after %n run(s): %1", nullptr, stored).arg(error));
      m_studyPage->setNote(piloted + " " + tr("The simulated conditions were not started."));
      return;
    }
    if (stored < 3 * pilot.participants) {  // cancelled
      m_studyPage->setNote(tr("Pilot cancelled.") + " " + piloted + " " +
                           tr("The simulated conditions were not started."));
      return;
    }
    m_pilotResult = tr("%n simulated participant(s) of %1 piloted through C, C+F and F (%2 runs).",
                       nullptr, pilot.participants)
                        .arg(pilot.population)
                        .arg(stored);
    m_studyPage->setNote(m_pilotResult);
    if (!runSimulated(pilot.seeds))
      m_studyPage->setNote(m_pilotResult + " " + tr("The simulated conditions were not started."));
    return;
  }
  if (!error.isEmpty())
    QMessageBox::warning(this, tr("Simulated conditions"),
                         tr("Stopped after %1 runs: %2").arg(stored).arg(error));
  const QString conditions = tr("%n run(s) of sim(C+F) and sim(C) stored.", nullptr, stored);
  m_studyPage->setNote(m_pilotResult.isEmpty() ? conditions : m_pilotResult + " " + conditions);
  m_pilotResult.clear();
  emit simulatedRunsStored(stored);
}

bool StudyRunner::askEnrol() {
  bool ok = false;
  const QString note = QInputDialog::getText(
      this, tr("Enrol participant"),
      tr("Optional note for the experimenter (for example the session slot).\n"
         "Never write a name, initials or anything that identifies the person."),
      QLineEdit::Normal, {}, &ok);
  return ok && enrol(note);
}

bool StudyRunner::enrol(const QString& note) {
  if (!m_workflow.allowed(WorkflowAction::kEnrol)) return false;
  store::ParticipantRow p;
  if (!attempt([&] { p = m_db.enrolParticipant(m_studyId, note.trimmed().toStdString()); }))
    return false;
  m_workflow.apply(WorkflowAction::kEnrol);
  return chooseParticipant(p.id);
}

bool StudyRunner::chooseParticipant(std::int64_t participantId) {
  std::optional<ParticipantFacts> facts;
  store::ParticipantRow row;
  if (!attempt([&] {
        row = m_db.participant(participantId);
        facts = participantFacts(row);
      }))
    return false;
  if (m_workflow.selectParticipant(facts) != Refusal::kNone) return false;
  m_participant = row;
  refreshParticipants();
  sync();
  return true;
}

bool StudyRunner::hasValidConsent() const {
  return m_participant && m_form &&
         m_consent.validConsent(m_participant->code, m_form->version).has_value();
}

void StudyRunner::takeConsent() {
  if (!m_participant || !m_form) return;
  ConsentDialog dialog(*m_form, qs(m_participant->code), this);
  if (dialog.exec() == QDialog::Accepted) recordConsent(dialog.record());
}

bool StudyRunner::recordConsent(const store::ConsentRecord& record) {
  try {
    m_consent.record(record);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Consent"), qs(e.what()));
    return false;
  }
  sync();
  return true;
}

bool StudyRunner::launchRun(const PlannedRun& run) {
  SessionSetup setup;
  if (!attempt([&] { setup.params = studyParameters(); })) return false;
  setup.params.steps = run.steps;
  setup.condition = run.condition;
  setup.seed = run.seed;
  setup.participantId = m_participant->id;
  setup.orderPosition = run.orderPosition;
  if (run.practice) {
    setup.kind = store::RunKind::kPractice;
    setup.studyId = m_studyId;
  }
  // the run's first states are the study's own, not a session from outside it
  m_launching = true;
  const bool started = m_window.launch(std::move(setup));  // it tells the experimenter why not
  m_launching = false;
  return started;
}

void StudyRunner::onSessionState(SessionState state) {
  // prepared, not started: nothing changed; or the study's own run, being launched
  if (state == SessionState::kReady || m_launching) return;
  if (!m_workflow.runLive()) {  // a session the study did not start
    m_workflow.setOutsideRunLive(live(state));
    sync();
    return;
  }
  if (state != SessionState::kFinished && state != SessionState::kStopped &&
      state != SessionState::kFailed)
    return;
  m_workflow.runEnded(state == SessionState::kFinished  ? RunEnd::kFinished
                      : state == SessionState::kStopped ? RunEnd::kStopped
                                                        : RunEnd::kFailed);
  refreshParticipants();
  sync();
}

bool StudyRunner::saveComments() {
  return attempt([this] {
    m_db.setParticipantComments(m_participant->id, m_commentsPage->comments().toStdString());
    m_db.setParticipantStatus(m_participant->id, "complete");
  });
}

bool StudyRunner::withdraw(bool confirmed) {
  refreshFacts();
  if (!m_workflow.allowed(WorkflowAction::kWithdraw)) return false;
  const QString participantCode = qs(m_participant->code);
  if (!confirmed) {
    if (QMessageBox::warning(
            this, tr("Withdraw participant"),
            tr("Withdraw %1? All of their runs, steps, presses and EMG will be deleted from the "
               "study database. Their consent record is kept with the date of withdrawal.")
                .arg(participantCode),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
      return false;
    bool ok = false;
    const QString typed = QInputDialog::getText(
        this, tr("Withdraw participant"),
        tr("This cannot be undone. Type the code %1 to confirm:").arg(participantCode),
        QLineEdit::Normal, {}, &ok);
    if (!ok || typed.trimmed() != participantCode) return false;
  }
  const std::int64_t id = m_participant->id;
  const std::string withdrawn = m_participant->code;
  std::vector<std::string> beyondDatabase;  // what the erasure did outside the file: its backups
  if (!attempt([&] {
        beyondDatabase = m_db.withdrawParticipant(id);
        m_consent.markWithdrawn(withdrawn);
      }))
    return false;
  if (!beyondDatabase.empty()) {
    QStringList lines;
    for (const std::string& line : beyondDatabase) lines << qs(line);
    QMessageBox::information(this, tr("Participant withdrawn"), lines.join("\n"));
  }
  m_workflow.apply(WorkflowAction::kWithdraw);
  sync();
  return true;
}

// ---- the participant's screens ----

QString StudyRunner::screenTitle(ParticipantScreen screen) const {
  switch (screen) {
    case ParticipantScreen::kPracticeInstructions:
      return tr("Practice");
    case ParticipantScreen::kInstructions:
      return tr("Part %1 of 3").arg(m_workflow.position() + 1);
    case ParticipantScreen::kPracticeOver:
      return tr("Practice over");
    case ParticipantScreen::kBreak:
      return tr("Well done!");
    case ParticipantScreen::kThanks:
      return tr("Thank you!");
    default:
      return tr("Welcome");
  }
}

QString StudyRunner::screenText(ParticipantScreen screen) const {
  switch (screen) {
    case ParticipantScreen::kPracticeInstructions:
    case ParticipantScreen::kInstructions:
      return instructions(*m_workflow.screenCondition());
    case ParticipantScreen::kPracticeOver:
      return tr("The practice is over. The experimenter will tell you what comes next.");
    case ParticipantScreen::kBreak:
      return tr(
          "This part is over. Take a short break; the experimenter will start the next "
          "part when you are ready.");
    case ParticipantScreen::kThanks:
      return tr("All three parts are done. Thank you for taking part!");
    default:
      return tr("The experimenter will start in a moment.");
  }
}

QString StudyRunner::instructions(const Condition& condition) const {
  if (condition.code == "C")
    return tr(
        "Move the robot's left arm with your wrist. When the robot's right arm goes up, flex your "
        "wrist; when it goes down, relax. The robot learns to follow you. The buttons are off in "
        "this part.");
  if (condition.code == "CF")
    return tr(
        "Move the robot's left arm with your wrist, as before, and tell it how it is doing: press "
        "REWARD when it does well and PUNISH when it does badly.");
  return tr(
      "This time the robot gets its signal by itself: keep your wrist relaxed. Watch the robot and "
      "teach it with the buttons: REWARD when it does well, PUNISH when it does badly.");
}

}  // namespace ui
}  // namespace acrl
