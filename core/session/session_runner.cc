#include "core/session/session_runner.h"

#include <time.h>
#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/robot/arm.h"
#include "core/signals/control_source.h"
#include "core/signals/simulated_emg.h"
#include "core/signals/simulated_trainer.h"
#include "core/stats/descriptive.h"
#include "core/study/run.h"

namespace acrl {

SessionRunner::SessionRunner(const Parameters& params, const Condition& condition,
                             std::uint64_t seed, ControlSource* control, PressQueue& presses,
                             SessionLog& log)
    : m_params(params),
      m_condition(condition),
      m_period(std::chrono::microseconds(std::llround(params.stepMs * 1000.0))),
      m_takesFeedback(condition.feedback != FeedbackKind::kNone),
      m_presses(presses),
      m_log(log),
      m_control(control) {
  if (const std::vector<std::string> errors = params.validate(); !errors.empty())
    throw RunError("invalid parameters: " + errors.front());
  if (condition.control == ControlKind::kSimulated) {
    m_ownedControl = std::make_unique<SimulatedEmg>(params.emg, params.task.trajectory, seed);
    m_control = m_ownedControl.get();
  } else if (m_control == nullptr) {
    throw RunError("condition " + std::string(condition.label) +
                   " needs the participant's control signal (a Myo or a recording)");
  }
  std::unique_ptr<FeedbackSource> trainer;
  if (condition.feedback == FeedbackKind::kSimulatedTrainer)
    trainer = std::make_unique<SimulatedTrainer>(params.trainer, params.feedback,
                                                 params.task.reward.thresholdRad, seed);
  // the queue refuses presses beyond the run's feedback budget as they are made, so the
  // participant knows at once; none is spent yet
  presses.setBudget(m_takesFeedback ? params.feedback.budget : 0);
  // in sim(C+F) the person at the screen may click along with the simulated trainer
  m_feedback = std::make_unique<SessionFeedback>(presses, m_takesFeedback, std::move(trainer),
                                                 params.stepMs / 1000.0, params.feedback);
  m_arm = makeArm(params);
  m_run = std::make_unique<Run>(m_params, *m_arm, *m_control, *m_feedback, seed);
  m_deviationMs.resize(static_cast<std::size_t>(params.steps));
  m_status.steps = params.steps;
}

SessionRunner::~SessionRunner() {
  stop();
  if (m_thread.joinable()) m_thread.join();
}

namespace {

#ifdef __linux__
// sched_setattr(2)'s argument (glibc has no wrapper; <linux/sched/types.h> clashes with
// <sched.h>)
struct SchedAttr {
  std::uint32_t size = sizeof(SchedAttr);
  std::uint32_t policy = 0;
  std::uint64_t flags = 0;
  std::int32_t nice = 0;
  std::uint32_t priority = 0;
  std::uint64_t runtimeNs = 0, deadlineNs = 0, periodNs = 0;
};
#endif

// The step thread's deadlines come before everything else the process does (the arm view's
// renderer, the plots, the GUI), and a step takes well under 1 ms of its 30 ms, so it asks for
// a real-time policy: SCHED_FIFO at priority 10, below the kernel's interrupt threads (50).
// That needs root, CAP_SYS_NICE or an RLIMIT_RTPRIO of 10. Without it, what an unprivileged
// thread may do: a 0.1 ms time slice (the least Linux allows; from 6.12 on, a short slice lets
// a waking thread preempt the one running instead of waiting out its slice), a 1 ns timer slack
// (instead of 50 µs added to each sleep), and the lowest nice value RLIMIT_NICE allows, down to
// -10. Whatever is refused stays as it was. Linux-specific; elsewhere nothing changes.
void raiseStepThreadPriority() {
#ifdef __linux__
  sched_param fifo{};
  fifo.sched_priority = 10;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &fifo) == 0) return;
  SchedAttr attr;
  attr.policy = SCHED_OTHER;
  attr.runtimeNs = 100000;
  syscall(SYS_sched_setattr, 0, &attr, 0U);
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  for (int nice = -10; nice < 0; ++nice)
    if (setpriority(PRIO_PROCESS, tid, nice) == 0) return;
#endif
}

}  // namespace

void SessionRunner::start() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_status.state != SessionState::kReady) return;
  m_status.state = SessionState::kRunning;
  admitPresses();
  m_thread = std::thread([this] {
    raiseStepThreadPriority();
    loop();
  });
}

void SessionRunner::pause() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_status.state != SessionState::kRunning) return;
  m_status.state = SessionState::kPaused;
  m_status.pauseReason.clear();
  m_status.emgStaleS = 0.0;
  admitPresses();
  note("paused by the experimenter");
  m_wake.notify_all();
}

bool SessionRunner::resume() {
  std::unique_lock<std::mutex> lock(m_mutex);
  if (m_status.state != SessionState::kPaused) return m_status.state == SessionState::kRunning;
  m_resumeRequested = true;
  m_wake.notify_all();
  // the runner thread checks the control source (it owns it) and answers
  m_wake.wait(lock, [this] { return !m_resumeRequested; });
  return m_status.state == SessionState::kRunning;
}

void SessionRunner::stop() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (ended()) return;
  m_status.state = SessionState::kStopped;
  admitPresses();
  m_wake.notify_all();
}

bool SessionRunner::ended() const {
  return m_status.state == SessionState::kFinished || m_status.state == SessionState::kStopped ||
         m_status.state == SessionState::kFailed;
}

void SessionRunner::admitPresses() {
  // one place decides, with the state it follows, so no press can slip between the two
  PressOutcome outcome = PressOutcome::kRefusedNoSession;
  if (!m_takesFeedback && !ended())
    outcome = PressOutcome::kRefusedNoFeedback;
  else if (m_status.state == SessionState::kRunning)
    outcome = PressOutcome::kAccepted;
  else if (m_status.state == SessionState::kPaused)
    outcome = PressOutcome::kRefusedPaused;
  m_presses.setAdmission(outcome);
}

SessionStatus SessionRunner::status() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_status;
}

std::vector<SessionNote> SessionRunner::takeNotes() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  std::vector<SessionNote> out;
  out.swap(m_notes);
  return out;
}

void SessionRunner::note(std::string text) { m_notes.push_back({m_status.step, std::move(text)}); }

void SessionRunner::pauseItself(std::string reason, double emgStaleS) {
  m_status.state = SessionState::kPaused;
  m_status.pauseReason = std::move(reason);
  m_status.emgStaleS = emgStaleS;
  admitPresses();
  note("paused: " + m_status.pauseReason);
  m_wake.notify_all();
}

std::optional<std::string> SessionRunner::staleness(Clock::time_point now, double* ageS) const {
  const std::optional<Clock::time_point> newest = m_control->newestSampleTime();
  if (!newest || now - *newest <= kEmgStaleLimit) return std::nullopt;
  *ageS = std::chrono::duration<double>(now - *newest).count();
  char text[64];
  std::snprintf(text, sizeof text, "no EMG for %.2f s", *ageS);
  return std::string(text);
}

void SessionRunner::answerResume(Clock::time_point& deadline) {
  m_resumeRequested = false;
  double ageS = 0.0;
  std::optional<std::string> why = m_control->fault();
  if (!why) why = staleness(Clock::now(), &ageS);
  if (why) {
    m_status.pauseReason = *why;
    m_status.emgStaleS = ageS;
    note("resume refused: " + *why);
  } else {
    m_status.state = SessionState::kRunning;
    m_status.pauseReason.clear();
    m_status.emgStaleS = 0.0;
    admitPresses();
    note("resumed");
    deadline = Clock::now() + m_period;  // the frozen clock restarts one period later
  }
  m_wake.notify_all();
}

bool SessionRunner::waitUntilDone(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(m_mutex);
  return m_wake.wait_for(lock, timeout, [this] { return ended(); });
}

std::string SessionRunner::controlName() const { return m_control->name(); }
std::string SessionRunner::feedbackName() const { return m_feedback->name(); }
std::string SessionRunner::armName() const { return m_arm->name(); }

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

void SessionRunner::loop() {
  std::unique_lock<std::mutex> lock(m_mutex);
  const Clock::time_point begun = Clock::now();
  Clock::time_point deadline = begun;
  while (true) {
    // paused: wait for resume() or stop(); a resume is granted only with a healthy source
    while (m_status.state == SessionState::kPaused) {
      m_wake.wait(lock,
                  [this] { return m_resumeRequested || m_status.state != SessionState::kPaused; });
      if (m_resumeRequested) answerResume(deadline);
    }
    if (m_status.state != SessionState::kRunning) break;

    // sleep to the deadline; pause() and stop() wake the thread early
    if (m_wake.wait_until(lock, deadline,
                          [this] { return m_status.state != SessionState::kRunning; }))
      continue;
    const Clock::time_point started = Clock::now();

    if (const auto fault = m_control->fault()) {
      pauseItself(*fault);
      continue;
    }
    double staleS = 0.0;
    const std::optional<std::string> stale = staleness(started, &staleS);

    lock.unlock();
    std::string error, diverged;
    try {
      StepRecord record = m_run->step();
      record.emgStale = stale.has_value();
      // a step whose agent produced a non-finite value is the run's last (Run::divergence): it
      // is logged, as in a batch, so the record shows the value, and the session ends diverged
      m_log.append(record, m_feedback->lastStepPresses());
      if (m_run->divergence().happened()) diverged = m_run->divergence().text();
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();

    if (!error.empty() || !diverged.empty()) {
      m_status.state = SessionState::kFailed;
      m_status.error = error.empty() ? diverged : error;
      m_status.diverged = !diverged.empty();
      admitPresses();
      break;
    }
    for (const PressEvent& p : m_feedback->lastStepPresses()) {
      if (p.simulated) continue;
      ++m_pressCount;
      m_pressLatencyMaxMs = std::max(m_pressLatencyMaxMs, 1000.0 * (p.appliedTimeS - p.pressTimeS));
    }
    m_runnerCpuS = threadCpuSeconds();
    m_wallS = std::chrono::duration<double>(Clock::now() - begun).count();
    const std::int64_t t = m_status.step++;
    m_deviationMs[static_cast<std::size_t>(t)] =
        static_cast<float>(std::chrono::duration<double, std::milli>(started - deadline).count());
    m_timedSteps = m_status.step;
    deadline += m_period;
    if (m_run->done()) {
      m_status.state = SessionState::kFinished;
      admitPresses();
      break;
    }
    // the stale step is on the record; the next one waits for the experimenter's resume
    if (stale && m_status.state == SessionState::kRunning) pauseItself(*stale, staleS);
  }
  m_wake.notify_all();
}

StepTimingSummary SessionRunner::timing() const {
  std::vector<double> deviations;
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    deviations.assign(m_deviationMs.begin(), m_deviationMs.begin() + m_timedSteps);
  }
  StepTimingSummary out;
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    out.runnerCpuS = m_runnerCpuS;
    out.wallS = m_wallS;
    out.presses = m_pressCount;
    out.pressLatencyMaxMs = m_pressLatencyMaxMs;
  }
  out.steps = static_cast<std::int64_t>(deviations.size());
  if (deviations.empty()) return out;
  for (double& d : deviations) d = std::abs(d);
  out.p50Ms = quantile(deviations, 0.5);
  out.p99Ms = quantile(deviations, 0.99);
  out.maxMs = *std::max_element(deviations.begin(), deviations.end());
  return out;
}

const char* sessionStateName(SessionState state) {
  // in the order of SessionState
  static constexpr const char* kNames[] = {"ready",    "running", "paused",
                                           "finished", "stopped", "failed"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(SessionState::kFailed) + 1);
  const auto i = static_cast<std::size_t>(state);
  return i < std::size(kNames) ? kNames[i] : "unknown";
}

}  // namespace acrl
