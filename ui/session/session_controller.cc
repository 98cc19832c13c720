#include "ui/session/session_controller.h"

#include <algorithm>
#include <chrono>

#include "core/signals/control_source.h"
#include "core/study/run.h"
#include "core/task/trajectory.h"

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
  // the last run's unsaved steps go nowhere while another run starts
  if (m_unsaved && !retrySaving()) {
    const std::optional<UnsavedRun> u = unsaved();
    *error = tr("The previous run's last %n step(s) are not saved yet: the study database "
                "cannot be written (%1). Free some space, or quit to save them elsewhere.",
                nullptr, static_cast<int>(u ? u->steps : 0))
                 .arg(QString::fromStdString(u ? u->error : std::string()));
    return false;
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
  // the last window is one cycle of the target (trajectoryPeriod): a multi trajectory's is
  // longer than the paper's 800 steps; never longer than the run, which it could not fill
  m_metrics = LiveMetrics(static_cast<int>(std::min(trajectoryPeriod(m_params.task.trajectory),
                                                    std::max<std::int64_t>(m_params.steps, 1))));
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
  m_allNotes.clear();
  m_finalStatus = store::RunStatus::kAborted;
  m_finalReason.clear();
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
  if (runLive() &&
      (outcome == PressOutcome::kRefusedPaused || outcome == PressOutcome::kRefusedNoFeedback ||
       outcome == PressOutcome::kRefusedBudget))
    addNote(refusedPressNote(outcome, value, m_presses->sessionTimeS(at), m_params.feedback.budget),
            m_runner->status().step);
  return outcome;
}

std::int64_t SessionController::pressesLeft() const {
  return m_presses ? m_presses->pressesLeft() : -1;
}

bool SessionController::runLive() const {
  // the run is in the database and not ended
  if (!m_writer || !m_runner) return false;
  const SessionState state = m_runner->status().state;
  return state == SessionState::kRunning || state == SessionState::kPaused;
}

store::RunNote SessionController::addNote(std::string note, std::int64_t step) {
  store::RunNote n;
  n.createdUtc = store::utcNow();  // when it was made, not when the writer's tick stores it
  n.step = step;
  n.note = std::move(note);
  m_allNotes.push_back(n);
  m_writer->pushNote(n);
  return n;
}

std::optional<store::RunNote> SessionController::addExperimenterNote(const std::string& text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  if (!runLive() || std::all_of(text.begin(), text.end(), blank)) return std::nullopt;
  return addNote(text, m_runner->status().step);
}

void SessionController::pushEmg(const std::vector<store::EmgRow>& samples) {
  // a simulated control signal (F, the simulated conditions) has no raw EMG of its own
  if (runLive() && m_condition && m_condition->control == ControlKind::kHuman)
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
  if (m_writer)
    for (SessionNote& n : m_runner->takeNotes()) addNote(std::move(n.note), n.step);
  // the state before the records: a run that has ended logged every step before it said so,
  // so the batch of its last poll holds its last steps (read after, they could be missed)
  const SessionState state = m_runner->status().state;
  SessionBatch fresh = m_log->read(m_guiReader);
  for (const StepRecord& r : fresh.records) m_metrics.add(r);
  if (!fresh.records.empty() || !fresh.presses.empty()) emit batch(fresh.records, fresh.presses);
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
  if (!m_writer || m_unsaved) return;
  for (SessionNote& n : m_runner->takeNotes()) addNote(std::move(n.note), n.step);
  const SessionStatus s = m_runner->status();
  m_finalReason.clear();
  if (s.state == SessionState::kFinished) {
    m_finalStatus = store::RunStatus::kComplete;
  } else if (s.state == SessionState::kFailed) {
    m_finalStatus = s.diverged ? store::RunStatus::kDiverged : store::RunStatus::kAborted;
    m_finalReason = s.error;
  } else {
    m_finalStatus = store::RunStatus::kAborted;
    m_finalReason = "stopped by the experimenter at step " + std::to_string(s.step);
  }
  m_unsaved = true;
  if (m_writer->finish(m_finalStatus, m_finalReason)) settled();
}

void SessionController::settled() {
  m_endedWriterStatus = m_writer->status();  // what the ended run left in the database
  m_writer.reset();
  m_unsaved = false;
}

std::optional<UnsavedRun> SessionController::unsaved() const {
  if (!m_unsaved || !m_writer) return std::nullopt;
  const store::WriterStatus w = m_writer->status();
  UnsavedRun u;
  u.runId = m_runId;
  u.steps = w.stepsUnsaved;
  u.presses = w.pressesUnsaved;
  u.emgSamples = w.emgUnsaved;
  u.notes = w.notesUnsaved;
  u.stepsTaken = m_log ? m_log->size() : 0;
  u.error = w.lastError.empty() ? "the run's final status was not written" : w.lastError;
  return u;
}

bool SessionController::retrySaving() {
  if (!m_unsaved) return true;
  if (!m_writer->finish(m_finalStatus, m_finalReason)) return false;
  settled();
  return true;
}

std::string SessionController::lostText() const {
  const std::optional<UnsavedRun> u = unsaved();
  if (!u) return {};
  return std::to_string(u->steps) + " of " + std::to_string(u->stepsTaken) + " steps, " +
         std::to_string(u->presses) + " presses, " + std::to_string(u->emgSamples) +
         " EMG samples and " + std::to_string(u->notes) + " notes";
}

std::int64_t SessionController::saveRunElsewhere(const std::string& path, bool* statusWritten) {
  const std::optional<UnsavedRun> u = unsaved();
  if (!u) return 0;
  store::RunCopy copy;
  copy.info = m_runInfo;
  copy.calibrationJson = m_calibrationJson;
  SessionBatch all = m_log->all();
  copy.steps = std::move(all.records);
  copy.presses = std::move(all.presses);
  copy.emg = m_writer->allEmg();
  std::string origin = "copied from run " + std::to_string(m_runId) + " of " + m_database.path();
  try {
    const store::RunRow row = m_database.run(m_runId);
    if (!row.participantCode.empty())
      origin += " (participant " + row.participantCode + ", part " +
                std::to_string(row.info.orderPosition + 1) + ")";
  } catch (const std::exception&) {  // the database cannot even be read: the path says enough
  }
  copy.notes.push_back({{}, -1, origin + ", which could not take it: " + u->error});
  copy.notes.insert(copy.notes.end(), m_allNotes.begin(), m_allNotes.end());
  copy.status = m_finalStatus;
  copy.statusReason = m_finalReason;
  const std::int64_t id = store::saveRunCopy(path, copy);  // throws: nothing is dropped
  const bool written = m_writer->discard(
      store::RunStatus::kAborted, "not saved here (" + u->error + "): the whole run, " +
                                      std::to_string(u->stepsTaken) + " steps, was saved as run " +
                                      std::to_string(id) + " of " + path);
  if (statusWritten) *statusWritten = written;
  settled();
  return id;
}

bool SessionController::discardUnsaved() {
  if (!m_unsaved) return true;
  const std::string lost = lostText();
  const std::string reason = (m_finalReason.empty() ? std::string() : m_finalReason + "; ") + lost +
                             " were not saved and were discarded at quit";
  const bool written = m_writer->discard(store::RunStatus::kAborted, reason);
  settled();
  return written;
}

}  // namespace ui
}  // namespace acrl
