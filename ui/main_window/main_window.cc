#include "ui/main_window/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QGridLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/session/agent_intent.h"
#include "ui/about/about_dialog.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/live_plots/live_plots.h"
#include "ui/main_window/note_bar.h"
#include "ui/preferences/preferences_dialog.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

QString clock(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  return QString("%1:%2").arg(s / 60, 2, 10, QChar('0')).arg(s % 60, 2, 10, QChar('0'));
}

QString conditionName(const Condition& c) {
  return QString::fromUtf8(c.label.data(), int(c.label.size()));
}

}  // namespace

MainWindow::MainWindow(store::StudyDatabase& database, EmgSourcePanel* emgPanel,
                       const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      m_options(options),
      m_database(database),
      m_controller(database, this),
      m_emgPanel(emgPanel),
      m_armView(new ArmView(ArmModel::nao(), this)),
      m_plots(new LivePlots(this)),
      m_pad(new FeedbackPad(this)),
      m_noteBar(new NoteBar(this)),
      m_condition(new QComboBox(this)) {
  setWindowTitle(tr("ACRL Studio"));
  m_pad->setShortcuts(options.rewardKey, options.punishKey);
  m_plots->setTask(options.params.task);
  for (const Condition& c : allConditions())
    m_condition->addItem(conditionName(c), QString::fromUtf8(c.code.data(), int(c.code.size())));
  m_condition->setCurrentIndex(std::max(0, m_condition->findData(options.conditionCode)));
  m_condition->setToolTip(tr("The condition of the next session"));

  buildActions();
  buildLayout();

  connect(&m_controller, &SessionController::batch, this, &MainWindow::onBatch);
  connect(&m_controller, &SessionController::stateChanged, this, &MainWindow::onState);
  connect(m_pad, &FeedbackPad::pressed, this, &MainWindow::onPress);
  connect(m_noteBar, &NoteBar::noteEntered, this, &MainWindow::saveNote);
  connect(m_condition, &QComboBox::currentIndexChanged, this, &MainWindow::conditionChanged);
  if (m_emgPanel) {
    connect(m_emgPanel, &EmgSourcePanel::healthChanged, this, &MainWindow::refreshStatus);
    // the armband's raw samples go into the study database with the run they are the control of
    connect(m_emgPanel, &EmgSourcePanel::rawSamples, &m_controller, &SessionController::pushEmg);
  }
  m_statusTimer.setInterval(250);
  connect(&m_statusTimer, &QTimer::timeout, this, &MainWindow::refreshStatus);
  m_statusTimer.start();

  conditionChanged();  // says what Start will run
  onState(SessionState::kReady);
  resize(1400, 860);
  // a 1024 x 768 laptop's screen, less its panel: every language fits from this size up
  setMinimumSize(1024, 720);
}

MainWindow::~MainWindow() {
  if (m_participant) m_participant->close();
}

void MainWindow::buildActions() {
  m_start = new QAction(tr("&Start"), this);
  m_start->setShortcut(Qt::Key_F5);
  m_start->setToolTip(tr("Start a new session (F5)"));
  connect(m_start, &QAction::triggered, this, &MainWindow::startSession);

  m_pause = new QAction(tr("&Pause"), this);
  m_pause->setShortcut(Qt::Key_F6);
  connect(m_pause, &QAction::triggered, this, &MainWindow::togglePause);

  m_stop = new QAction(tr("S&top"), this);
  m_stop->setShortcut(Qt::SHIFT | Qt::Key_F5);
  m_stop->setToolTip(tr("End the session early (Shift+F5)"));
  connect(m_stop, &QAction::triggered, this, &MainWindow::stopSession);

  m_participantAction = new QAction(tr("&Participant window"), this);
  m_participantAction->setObjectName("participantWindowAction");
  m_participantAction->setShortcut(Qt::Key_F11);
  connect(m_participantAction, &QAction::triggered, this, &MainWindow::showParticipantWindow);

  QMenu* session = menuBar()->addMenu(tr("&Session"));
  session->addAction(m_start);
  session->addAction(m_pause);
  session->addAction(m_stop);
  session->addAction(m_noteBar->focusAction());  // Ctrl+N, during a run
  session->addSeparator();
  QAction* quit = session->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  buildStudyMenu();
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(m_participantAction);
  QMenu* settings = menuBar()->addMenu(tr("S&ettings"));
  settings->addAction(tr("&Preferences…"), this, &MainWindow::editPreferences)
      ->setObjectName("preferencesAction");
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About ACRL Studio"), this,
                  [this] { AboutDialog(m_options.version, this).exec(); });

  QToolBar* bar = addToolBar(tr("Session"));
  bar->setObjectName("sessionToolBar");
  bar->setMovable(false);
  bar->addWidget(new QLabel(tr("Condition: "), this));
  bar->addWidget(m_condition);
  bar->addSeparator();
  bar->addAction(m_start);
  bar->addAction(m_pause);
  bar->addAction(m_stop);
  bar->addSeparator();
  bar->addAction(m_participantAction);
}

void MainWindow::buildStudyMenu() {
  QMenu* study = menuBar()->addMenu(tr("S&tudy"));
  study->addAction(tr("&Run a study…"), this, &MainWindow::studyRunnerRequested)
      ->setObjectName("runStudyAction");
  study->addAction(tr("Re&view this database"), this,
                   [this] { emit reviewRequested(QString::fromStdString(m_database.path())); });
  study->addAction(tr("Review &another database…"), this, [this] { emit reviewRequested({}); });
  study->addAction(tr("&Export to CSV…"), this, &MainWindow::exportRequested);
}

void MainWindow::buildLayout() {
  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(8, 8, 8, 8);
  leftLayout->addWidget(m_armView, 3);
  leftLayout->addWidget(m_pad, 1);
  leftLayout->addWidget(m_noteBar);
  if (m_emgPanel) {
    m_emgPanel->setParent(left);
    leftLayout->addWidget(m_emgPanel);
  }

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(m_plots);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  setCentralWidget(split);

  m_conditionLabel = new QLabel(this);
  m_stepLabel = new QLabel(this);
  m_timeLabel = new QLabel(this);
  m_maeLabel = new QLabel(this);
  m_feedbackLabel = new QLabel(this);
  m_feedbackLabel->setObjectName("feedbackLabel");
  m_emgLabel = new QLabel(this);
  m_storeLabel = new QLabel(this);
  m_storeLabel->setWordWrap(true);  // NOT SAVED says what happened in full
  // the message wraps where the figures leave it too little room, in every language: it is
  // the status bar's own (showMessage), shown by a label that takes the room left
  m_message = new QLabel(this);
  m_message->setObjectName("statusMessage");
  m_message->setWordWrap(true);
  m_message->setAccessibleName(tr("Session message"));
  connect(statusBar(), &QStatusBar::messageChanged, m_message, &QLabel::setText);
  statusBar()->addPermanentWidget(m_message, 1);
  // the session's figures in two rows, so that the window may be narrow in German too
  auto* figures = new QWidget(this);
  figures->setObjectName("sessionFigures");
  auto* grid = new QGridLayout(figures);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(14);
  grid->setVerticalSpacing(0);
  grid->addWidget(m_conditionLabel, 0, 0);
  grid->addWidget(m_stepLabel, 0, 1);
  grid->addWidget(m_timeLabel, 0, 2);
  grid->addWidget(m_maeLabel, 0, 3);
  grid->addWidget(m_feedbackLabel, 1, 0);
  grid->addWidget(m_emgLabel, 1, 1);
  grid->addWidget(m_storeLabel, 1, 2, 1, 2);
  statusBar()->addPermanentWidget(figures);
}

bool MainWindow::startSession() {
  SessionSetup setup;
  setup.params = m_options.params;
  setup.condition = findCondition(m_condition->currentData().toString().toStdString());
  setup.seed = m_options.seed;
  if (!launch(std::move(setup))) return false;
  ++m_options.seed;  // the next session learns from scratch with a fresh seed
  return true;
}

bool MainWindow::launch(SessionSetup setup) {
  const SessionState state = m_controller.status().state;
  if (m_controller.hasSession() &&
      (state == SessionState::kRunning || state == SessionState::kPaused))
    return false;
  if (setup.condition)
    m_condition->setCurrentIndex(m_condition->findData(QString::fromUtf8(
        setup.condition->code.data(), static_cast<int>(setup.condition->code.size()))));
  setup.softwareVersion = m_options.version.toStdString();
  QString error;
  if (setup.condition && setup.condition->control == ControlKind::kHuman) {
    if (!m_emgPanel || !m_emgPanel->fillSetup(setup, &error)) {
      QMessageBox::warning(this, tr("Cannot start"),
                           error.isEmpty() ? tr("No EMG source is ready.") : error);
      return false;
    }
  }
  if (!m_controller.prepare(std::move(setup), &error)) {
    QMessageBox::warning(this, tr("Cannot start"), error);
    return false;
  }
  m_plots->setTask(m_controller.params().task);
  m_plots->clear();
  m_learnerBeforeRad = m_controller.params().task.initialAngleRad;
  applyDisplay(m_controller.params());
  if (m_participant) m_participant->showRobot();
  if (!m_controller.start(&error)) {
    QMessageBox::warning(this, tr("Cannot start"),
                         tr("The study database refused the run:\n%1").arg(error));
    return false;
  }
  return true;
}

void MainWindow::togglePause() {
  const SessionState state = m_controller.status().state;
  if (state == SessionState::kRunning) {
    m_controller.pause();
  } else if (state == SessionState::kPaused && !m_controller.resume()) {
    QMessageBox::information(this, tr("Still paused"),
                             tr("The EMG source is not back yet: %1")
                                 .arg(QString::fromStdString(m_controller.status().pauseReason)));
  }
}

void MainWindow::stopSession() {
  const SessionState state = m_controller.status().state;
  if (state != SessionState::kRunning && state != SessionState::kPaused) return;
  // the run waits while the experimenter reads the question
  if (state == SessionState::kRunning) m_controller.pause();
  if (QMessageBox::question(this, tr("Stop the session?"),
                            tr("The run is paused while you decide. Stopping saves it as aborted, "
                               "with every step taken so far. Stop it?")) == QMessageBox::Yes)
    m_controller.stop();
  else if (state == SessionState::kRunning)
    m_controller.resume();
}

void MainWindow::showParticipantWindow() {
  if (!m_participant) {
    m_participant = new ParticipantWindow(ArmModel::nao());
    m_participant->setAttribute(Qt::WA_DeleteOnClose);
    m_participant->pad()->setShortcuts(m_options.rewardKey, m_options.punishKey);
    connect(m_participant->pad(), &FeedbackPad::pressed, this, &MainWindow::onPress);
    applyDisplay(m_controller.hasSession() ? m_controller.params() : m_options.params);
    conditionChanged();
    refreshPressesLeft();
  }
  m_participant->showOnBestScreen();
}

void MainWindow::onPress(FeedbackPad::Button button, qint64 steadyNs) {
  const FeedbackConfig& f =
      m_controller.hasSession() ? m_controller.params().feedback : m_options.params.feedback;
  const PressOutcome outcome = m_controller.press(
      button == FeedbackPad::Button::kReward ? f.rewardValue : f.punishValue, steadyNs);
  // only a press that counts lights the pads, on both windows; a refused one (paused, no
  // live run, the feedback budget spent) leaves them dark, and a live run's record lists it
  refreshPressesLeft();
  if (outcome != PressOutcome::kAccepted) return;
  m_pad->flash(button);
  if (m_participant) m_participant->pad()->flash(button);
}

void MainWindow::applyDisplay(const Parameters& params) {
  if (!m_participant) return;
  m_participant->setDisplay(params.display);
  m_participant->plots()->setTask(params.task);
  m_participant->plots()->clear();
}

void MainWindow::refreshPressesLeft() {
  const std::int64_t left = m_controller.pressesLeft();
  if (m_participant) m_participant->setPressesLeft(left);
}

void MainWindow::onBatch(const std::vector<StepRecord>& records,
                         const std::vector<PressEvent>& presses) {
  m_plots->append(records, presses);
  if (m_participant && m_participant->display().showPlots)
    m_participant->plots()->append(records, presses);
  for (const PressEvent& p : presses) {
    if (!p.simulated) continue;  // the participant's own presses flashed when made
    const auto button = p.value > 0 ? FeedbackPad::Button::kReward : FeedbackPad::Button::kPunish;
    m_pad->flash(button);
    if (m_participant) m_participant->pad()->flash(button);
  }
  if (!presses.empty()) refreshPressesLeft();  // the simulated trainer's spend the budget too
  if (records.empty()) return;
  const StepRecord& last = records.back();
  // the agent's intent at the step shown starts from the learner's angle before it
  const double before =
      records.size() > 1 ? records[records.size() - 2].learnerRad : m_learnerBeforeRad;
  m_learnerBeforeRad = last.learnerRad;
  const AgentIntent a = agentIntent(m_controller.params().task, before, last.mu, last.sigma);
  const ArmIntent intent{true, a.meanRad, a.lowRad, a.highRad};
  if (m_emgPanel && m_controller.condition()->control == ControlKind::kHuman)
    if (const auto envelope = m_emgPanel->envelope()) m_plots->appendEnvelope(last.step, *envelope);
  ArmScene scene;
  scene.leftFlexionRad = last.learnerRad;
  scene.rightFlexionRad = last.targetRad;
  scene.targetFlexionRad = last.targetRad;
  scene.thresholdRad = m_controller.params().task.reward.thresholdRad;
  ArmOverlay overlay;
  overlay.step = last.step + 1;
  overlay.totalSteps = m_controller.params().steps;
  overlay.condition = m_condition->currentText();
  m_armView->setScene(scene);
  m_armView->setOverlay(overlay);
  m_armView->setIntent(intent);  // the experimenter's window shows everything
  if (m_participant) {
    m_participant->armView()->setScene(scene);
    m_participant->setIntent(intent);  // drawn if the run's display shows it
  }
}

void MainWindow::onState(SessionState state) {
  const bool live = state == SessionState::kRunning || state == SessionState::kPaused;
  m_start->setEnabled(!live);
  m_pause->setEnabled(live);
  m_pause->setText(state == SessionState::kPaused ? tr("&Resume") : tr("&Pause"));
  m_pause->setToolTip(state == SessionState::kPaused ? tr("Resume the session (F6)")
                                                     : tr("Pause the session (F6)"));
  m_stop->setEnabled(live);
  m_condition->setEnabled(!live);
  m_noteBar->setLive(live);
  if (m_emgPanel) m_emgPanel->setSessionLive(live, state == SessionState::kPaused);
  const SessionStatus s = m_controller.status();
  switch (state) {
    case SessionState::kPaused:
      // beside its figures the status bar has room for a few words only: the EMG source
      // panel, whose source paused the run, says why in full and what to do
      if (s.emgStaleS > 0)  // the runner's own check: the panel may still say streaming
        statusBar()->showMessage(
            tr("Paused: no EMG for %1 s. Resume (F6) once the armband streams again.")
                .arg(s.emgStaleS, 0, 'f', 2));
      else
        statusBar()->showMessage(s.pauseReason.empty() ? tr("Paused.")
                                                       : tr("Paused: see the EMG panel."));
      break;
    case SessionState::kFinished:
      statusBar()->showMessage(tr("Session complete: saved."));
      break;
    case SessionState::kStopped:
      statusBar()->showMessage(tr("Session stopped: saved as aborted."));
      break;
    case SessionState::kFailed:
      statusBar()->showMessage(
          s.diverged ? tr("Session stopped, the agent diverged: %1. Saved as diverged.")
                           .arg(QString::fromStdString(s.error))
                     : tr("Session failed: %1").arg(QString::fromStdString(s.error)));
      break;
    case SessionState::kRunning:
      statusBar()->clearMessage();
      break;
    case SessionState::kReady:
      break;
  }
  refreshStatus();
}

void MainWindow::conditionChanged() {
  const Condition* c = findCondition(m_condition->currentData().toString().toStdString());
  // sim(C+F): the simulated trainer gives feedback, and the person at the screen may join in
  const bool feedback = c && c->feedback != FeedbackKind::kNone;
  const QString why = tr("This condition takes no feedback.");
  m_pad->setFeedbackEnabled(feedback, why);
  if (m_participant) m_participant->pad()->setFeedbackEnabled(feedback, why);
  const bool human = c && c->control == ControlKind::kHuman;
  if (m_emgPanel) m_emgPanel->setNeeded(human);
  // the ready message names the condition Start will run (a session's messages replace it)
  const SessionState state = m_controller.status().state;
  if (c && state != SessionState::kRunning && state != SessionState::kPaused)
    statusBar()->showMessage(
        human ? tr("Ready: set up the EMG source, then press Start (F5) to run a %1 session.")
                    .arg(conditionName(*c))
              : tr("Ready: press Start (F5) to run a %1 session.").arg(conditionName(*c)));
  refreshStatus();
}

void MainWindow::refreshStatus() {
  const SessionStatus s = m_controller.status();
  const Condition* c = m_controller.hasSession()
                           ? m_controller.condition()
                           : findCondition(m_condition->currentData().toString().toStdString());
  m_conditionLabel->setText(c ? tr("Condition: %1").arg(conditionName(*c)) : QString());
  const std::int64_t steps = m_controller.hasSession() ? s.steps : m_options.params.steps;
  m_stepLabel->setText(tr("Step %1/%2").arg(s.step).arg(steps));
  const double stepS = m_options.params.stepMs / 1000.0;
  m_timeLabel->setText(
      tr("%1 elapsed, %2 left").arg(clock(s.step * stepS), clock((steps - s.step) * stepS)));
  const LiveMetrics& m = m_controller.metrics();
  m_maeLabel->setText(tr("MAE %1 rad (last window %2)")
                          .arg(m.maeSoFar(), 0, 'f', 3)
                          .arg(m.maeLastWindow(), 0, 'f', 3));
  const std::int64_t left = m_controller.pressesLeft();
  // with a feedback budget, the presses it still allows, as the participant sees them
  m_feedbackLabel->setText(
      left < 0 ? tr("Feedback: %1").arg(m.feedbackCount())
               : tr("Feedback: %1, budget: %2 left").arg(m.feedbackCount()).arg(left));
  m_feedbackLabel->setStyleSheet(left == 0 ? theme::textStyle(theme::alert(palette())) : QString());
  refreshPressesLeft();
  const bool simulated = !c || c->control == ControlKind::kSimulated;
  m_emgLabel->setText(simulated ? tr("EMG: simulated")
                                : (m_emgPanel ? m_emgPanel->healthText() : tr("EMG: none")));
  const store::WriterStatus w = m_controller.writerStatus();
  const std::optional<UnsavedRun> unsaved = m_controller.unsaved();
  if (unsaved)  // the run ended, and the database took not all of it: nothing retries now
    m_storeLabel->setText(tr("NOT SAVED: %n step(s) of the last run (%1); kept until you quit, "
                             "which asks what to do with them",
                             nullptr, static_cast<int>(unsaved->steps))
                              .arg(QString::fromStdString(unsaved->error)));
  else
    m_storeLabel->setText(w.lastError.empty() ? tr("Saved: %1 steps").arg(w.stepsCommitted)
                                              : tr("NOT SAVING: %1 (retrying; nothing is lost)")
                                                    .arg(QString::fromStdString(w.lastError)));
  const bool bad = unsaved || !w.lastError.empty();
  m_storeLabel->setStyleSheet(bad ? theme::textStyle(theme::alert(palette())) +
                                        QStringLiteral(" font-weight: bold;")
                                  : QString());
}

void MainWindow::saveNote(const QString& text) {
  const std::optional<store::RunNote> note = m_controller.addExperimenterNote(text.toStdString());
  if (!note) return;  // no live run: the field is disabled then
  m_noteBar->clearNote();
  const double stepS = m_controller.params().stepMs / 1000.0;
  statusBar()->showMessage(tr("Note saved at %1 (step %2).")
                               .arg(clock(static_cast<double>(note->step) * stepS))
                               .arg(note->step),
                           5000);
}

void MainWindow::editPreferences() {
  StudioSettings settings;
  PreferencesDialog dialog(settings, QString::fromStdString(m_database.path()),
                           FeedbackKeys::reservedBy(*this), this);
  if (dialog.exec() != QDialog::Accepted) return;
  m_options.rewardKey = dialog.rewardKey();
  m_options.punishKey = dialog.punishKey();
  m_pad->setShortcuts(m_options.rewardKey, m_options.punishKey);
  if (m_participant) m_participant->pad()->setShortcuts(m_options.rewardKey, m_options.punishKey);
}

}  // namespace ui
}  // namespace acrl
