#include "ui/session/session_controller.h"

#include <chrono>

#include "core/signals/control_source.h"
#include "core/study/run.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kGuiPeriodMs = 33;  // at most 30 batches a second

}  // namespace

SessionController::SessionController(store::StudyDatabase& database, QObject* parent)
    : QObject(parent), m_database(database) {
  m_timer.setInterval(kGuiPeriodMs);
  connect(&m_timer, &QTimer::timeout, this, &SessionController::poll);
}

SessionController::~SessionController() {
  if (m_runner) {
    m_runner->stop();
    end();
  }
}

bool SessionController::prepare(SessionSetup setup, QString* error) {
  if (m_runner) {
    m_runner->stop();
    end();
  }
  if (setup.condition == nullptr) {
    *error = tr("No condition chosen.");
    return false;
  }
  try {
    m_params = setup.params;
    m_condition = setup.condition;
    m_control = std::move(setup.control);
    m_presses = std::make_unique<PressQueue>();
    m_log = std::make_unique<SessionLog>(m_params.steps);
    m_runner = std::make_unique<SessionRunner>(m_params, *m_condition, setup.seed, m_control.get(),
                                               *m_presses, *m_log);
  } catch (const std::exception& e) {
    m_runner.reset();
    *error = QString::fromStdString(e.what());
    return false;
  }
  m_guiReader = m_log->addReader();
  m_metrics.reset();
  m_runInfo = {};
  m_runInfo.condition = std::string(m_condition->code);
  m_runInfo.seed = setup.seed;
  m_runInfo.parametersJson = m_params.toJson().dump();
  m_runInfo.softwareVersion = setup.softwareVersion;
  m_runInfo.arm = m_runner->armName();
  m_runInfo.emgSource =
      m_condition->control == ControlKind::kSimulated ? "simulated" : setup.emgSourceName;
  m_runInfo.feedbackSource = m_runner->feedbackName();
  m_runInfo.deviceFirmware = setup.deviceFirmware;
  m_runInfo.deviceBatteryPercent = setup.deviceBatteryPercent;
  m_runInfo.stepsPlanned = m_params.steps;
  m_calibrationJson = setup.calibrationJson;
  m_runInfo.kind = setup.kind;
  m_runInfo.studyId = setup.studyId;
  m_participantId = setup.participantId;
  m_orderPosition = setup.orderPosition;
  m_runId = 0;
  m_endedWriterStatus = {};
  m_unsavedNotes.clear();
  m_lastState = SessionState::kReady;
  emit stateChanged(m_lastState);
  return true;
}

bool SessionController::start(QString* error) {
  if (!m_runner || m_runner->status().state != SessionState::kReady) return false;
  // the run enters the database when it starts, so an unstarted setup leaves nothing behind
  // a run in a participant's order starts their planned run; a practice run is a run of its own
  m_runInfo.participantId = m_participantId;
  try {
    m_runId = m_orderPosition >= 0
                  ? m_database.startParticipantRun(m_participantId, m_orderPosition, m_runInfo)
                  : m_database.createRun(m_runInfo);
    if (!m_calibrationJson.empty()) m_database.addCalibration(m_runId, m_calibrationJson);
  } catch (const std::exception& e) {  // a full disk, a locked or damaged file
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  m_writer = std::make_unique<store::DatabaseWriter>(m_database.path(), m_runId, *m_log);
  m_presses->restartClock();
  m_runner->start();
  m_timer.start();
  poll();
  return true;
}

void SessionController::pause() {
  if (m_runner) m_runner->pause();
  poll();
}

bool SessionController::resume() {
  const bool ok = m_runner && m_runner->resume();
  poll();
  return ok;
}

void SessionController::stop() {
  if (m_runner) m_runner->stop();
  poll();
}

PressOutcome SessionController::press(double value, qint64 steadyNs) {
  if (!m_presses) return PressOutcome::kRefusedNoSession;
  const PressQueue::Clock::time_point at{std::chrono::nanoseconds(steadyNs)};
  // the queue decides, atomically with the runner's state: no press made while paused can wait
  // for the resume
  const PressOutcome outcome = m_presses->push(value, at);
  const bool live = m_writer != nullptr;  // the run is in the database and not ended
  if (live &&
      (outcome == PressOutcome::kRefusedPaused || outcome == PressOutcome::kRefusedNoFeedback)) {
    m_unsavedNotes.push_back(refusedPressNote(outcome, value, m_presses->sessionTimeS(at)));
    saveNotes();
  }
  return outcome;
}

void SessionController::saveNotes() {
  try {
    while (!m_unsavedNotes.empty()) {
      m_database.addNote(m_runId, m_unsavedNotes.front());
      m_unsavedNotes.erase(m_unsavedNotes.begin());
    }
  } catch (const std::exception&) {
    // a locked or full disk: the notes wait for the next poll, as the writer's rows do
  }
}

void SessionController::pushEmg(const std::vector<store::EmgRow>& samples) {
  // a simulated control signal (F, the simulated conditions) has no raw EMG of its own
  if (m_writer && m_condition && m_condition->control == ControlKind::kHuman)
    m_writer->pushEmg(samples);
}

SessionStatus SessionController::status() const {
  return m_runner ? m_runner->status() : SessionStatus{};
}

store::WriterStatus SessionController::writerStatus() const {
  return m_writer ? m_writer->status() : m_endedWriterStatus;
}

StepTimingSummary SessionController::timing() const {
  return m_runner ? m_runner->timing() : StepTimingSummary{};
}

std::string SessionController::controlName() const {
  return m_runner ? m_runner->controlName() : std::string();
}

void SessionController::poll() {
  if (!m_runner) return;
  if (!m_unsavedNotes.empty()) saveNotes();
  SessionBatch fresh = m_log->read(m_guiReader);
  for (const StepRecord& r : fresh.records) m_metrics.add(r);
  if (!fresh.records.empty() || !fresh.presses.empty()) emit batch(fresh.records, fresh.presses);
  const SessionState state = m_runner->status().state;
  if (state != m_lastState) {
    m_lastState = state;
    if (state == SessionState::kFinished || state == SessionState::kStopped ||
        state == SessionState::kFailed)
      end();
    emit stateChanged(state);
  }
}

void SessionController::end() {
  m_timer.stop();
  if (!m_writer) return;
  saveNotes();
  const SessionStatus s = m_runner->status();
  if (s.state == SessionState::kFinished)
    m_writer->finish("complete");
  else if (s.state == SessionState::kFailed)
    m_writer->finish("aborted", s.error);
  else
    m_writer->finish("aborted", "stopped by the experimenter at step " + std::to_string(s.step));
  m_endedWriterStatus = m_writer->status();  // what the ended run left in the database
  m_writer.reset();
}

}  // namespace ui
}  // namespace acrl
