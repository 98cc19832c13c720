#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/session/press_queue.h"
#include "core/session/session_feedback.h"
#include "core/session/session_log.h"
#include "core/study/conditions.h"
#include "core/study/parameters.h"

namespace acrl {

class Arm;
class ControlSource;
class Run;

enum class SessionState {
  kReady,  ///< built, not started
  kRunning,
  kPaused,    ///< by the experimenter, or by itself when the control source failed
  kFinished,  ///< every step taken
  kStopped,   ///< stopped early by the experimenter
  kFailed,    ///< a step threw; `error` says why
};

/// A live step is stale when the newest EMG sample it saw is older than this. The Myo streams
/// 200 Hz, two samples a notification (one every 10 ms), and a step lasts 30 ms: 150 ms
/// without a sample is 30 samples and five steps missed, far beyond the Bluetooth link's
/// jitter, yet seven times sooner than the Myo client's watchdog (1 s), during which a stalled
/// link used to pass as 39 steps of real data with EMG frozen. Not 100 ms: the samples reach
/// the session through the GUI thread, which, on a loaded 2-core machine, went 116 ms without
/// delivering any while the walk-through grabbed its windows over a healthy link.
inline constexpr std::chrono::milliseconds kEmgStaleLimit{150};

/// What the GUI shows of a session.
struct SessionStatus {
  SessionState state = SessionState::kReady;
  std::int64_t step = 0;    ///< steps taken
  std::int64_t steps = 0;   ///< steps in the run
  std::string pauseReason;  ///< why the runner paused itself; empty for the experimenter's pause
  /// > 0 while paused for stale EMG: how old the newest sample was, in seconds (for the GUI to
  /// say in its own language; pauseReason says it in English for the record)
  double emgStaleS = 0.0;
  std::string error;
  /// With kFailed: the agent produced a non-finite value; `error` names the step and the value.
  bool diverged = false;
};

/// Something that happened to the session, for the run's record: a pause, a resume, a refused
/// resume, each with its reason. `step` is the steps taken by then, the index of the step that
/// comes next: a pause and its resume share it.
struct SessionNote {
  std::int64_t step = 0;
  std::string note;
};

/// How far each step started from its deadline, for the timing report.
struct StepTimingSummary {
  std::int64_t steps = 0;
  double p50Ms = 0.0, p99Ms = 0.0, maxMs = 0.0;  ///< |start - deadline|
  double runnerCpuS = 0.0;                       ///< CPU time of the runner thread (user + system)
  double wallS = 0.0;                            ///< from start() to the last step
  std::int64_t presses = 0;                      ///< presses counted (participant's only)
  double pressLatencyMaxMs = 0.0;  ///< the longest time from a press to the step that took it
};

/// A live session: one Run stepped on its own thread at the control period (30 ms), on a
/// drift-free clock. Deadlines are start + k·period on steady_clock, and the thread sleeps
/// until each one, so neither GUI load nor the step's own cost stretches the period.
///
/// Each step reads the control source, takes the presses made since the previous step, steps
/// the environment and the agent, and appends the record to the SessionLog.
///
/// Presses: the runner sets the PressQueue's admission with every change of its state, under
/// its mutex: the queue accepts presses only while the session is running in a condition with
/// human feedback, and refuses them (kRefusedPaused, kRefusedNoFeedback, kRefusedNoSession)
/// otherwise. The runner gives the queue the run's feedback budget, so a press beyond it is
/// refused as it is made (kRefusedBudget). A press made while paused is therefore never applied,
/// not even after resume. A press accepted just before a pause counts on the first step after
/// resume: the pause froze the environment, so that is the step that follows the moment it judged.
///
/// A pause freezes the step counter, and with it the target trajectory and the environment
/// clock: resuming continues at the next step, one period after resume(). If the control source
/// reports a fault (a lost Myo link), the runner pauses itself and says why; resume() is refused
/// until the source is healthy again. A step whose newest EMG sample is older than
/// kEmgStaleLimit is marked emgStale in its record and the runner pauses after it ("no EMG for
/// 0.12 s"); resume() is refused while the EMG is still stale. Every pause, resume and refused
/// resume is kept as a SessionNote for the run's record (takeNotes()).
///
/// Divergence: a step whose agent values are not finite ends the session (kFailed, with
/// status().diverged); that step is not appended to the log.
///
/// Thread contract: start/pause/resume/stop/status/timing may be called from any thread (the
/// GUI's); they take one mutex briefly. The control source and the arm are used only on the
/// runner thread once start() is called; the caller must keep `control`, `presses` and `log`
/// alive until the runner is destroyed. The destructor stops and joins the thread.
class SessionRunner {
 public:
  /// `control` is the participant's signal for conditions with human control; conditions that
  /// simulate it get SimulatedEmg from the seed, and `control` may then be null. Throws
  /// RunError for invalid parameters or a missing control source.
  SessionRunner(const Parameters& params, const Condition& condition, std::uint64_t seed,
                ControlSource* control, PressQueue& presses, SessionLog& log);
  ~SessionRunner();
  SessionRunner(const SessionRunner&) = delete;
  SessionRunner& operator=(const SessionRunner&) = delete;

  void start();
  void pause();
  /// Returns false, and stays paused, while the control source reports a fault.
  bool resume();
  /// Ends the session early (state kStopped); the steps taken stay in the log.
  void stop();

  SessionStatus status() const;
  /// The notes since the previous call, in order.
  std::vector<SessionNote> takeNotes();
  StepTimingSummary timing() const;
  const Condition& condition() const { return m_condition; }
  std::string controlName() const;
  std::string feedbackName() const;
  std::string armName() const;

  /// Blocks until the session has finished, stopped or failed, or `timeout` passed.
  bool waitUntilDone(std::chrono::milliseconds timeout) const;

 private:
  using Clock = std::chrono::steady_clock;
  void loop();
  bool ended() const;           // m_mutex held
  void admitPresses();          // m_mutex held: the press queue's admission for m_status.state
  void note(std::string text);  // m_mutex held
  void pauseItself(std::string reason, double emgStaleS = 0.0);  // m_mutex held
  void answerResume(Clock::time_point& deadline);                // m_mutex held, runner thread
  /// "no EMG for 0.12 s" when the newest sample is older than kEmgStaleLimit; its age in `ageS`
  std::optional<std::string> staleness(Clock::time_point now, double* ageS) const;

  const Parameters m_params;
  const Condition m_condition;
  const std::chrono::microseconds m_period;
  const bool m_takesFeedback;  // the condition counts the participant's presses
  PressQueue& m_presses;
  SessionLog& m_log;

  // used only on the runner thread after start()
  std::unique_ptr<Arm> m_arm;
  std::unique_ptr<ControlSource> m_ownedControl;
  ControlSource* m_control;
  std::unique_ptr<SessionFeedback> m_feedback;
  std::unique_ptr<Run> m_run;
  std::vector<float> m_deviationMs;  // per step, preallocated; read under m_mutex after join

  mutable std::mutex m_mutex;
  mutable std::condition_variable m_wake;
  SessionStatus m_status;            // guarded by m_mutex
  std::vector<SessionNote> m_notes;  // guarded by m_mutex
  bool m_resumeRequested = false;    // guarded by m_mutex
  std::int64_t m_timedSteps = 0;     // guarded by m_mutex
  double m_runnerCpuS = 0.0;         // guarded by m_mutex
  double m_wallS = 0.0;              // guarded by m_mutex
  std::int64_t m_pressCount = 0;     // guarded by m_mutex
  double m_pressLatencyMaxMs = 0.0;  // guarded by m_mutex
  std::thread m_thread;
};

/// "running", "paused", ... for logs and the database.
const char* sessionStateName(SessionState state);

}  // namespace acrl
