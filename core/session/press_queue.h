#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "core/signals/feedback_source.h"

namespace acrl {

/// One REWARD or PUNISH press, as logged: when it was made and the step it counted on.
struct PressEvent {
  double value = 0.0;       ///< +1 REWARD, -0.5 PUNISH by default (docs/design.md section 3.5)
  double pressTimeS = 0.0;  ///< seconds since the session started, steady clock
  std::int64_t appliedStep = -1;
  bool simulated = false;     ///< made by the simulated trainer, not a person
  double appliedTimeS = 0.0;  ///< when the step that counted it took it (same clock)
};

/// What became of a participant's press.
enum class PressOutcome {
  kAccepted,           ///< queued: it counts on the next step the runner takes
  kRefusedPaused,      ///< the session was paused: the press is dropped, not kept for resume
  kRefusedNoFeedback,  ///< the condition takes no human feedback (C, sim(C))
  kRefusedNoSession,   ///< no run was live: not started yet, or already ended
  /// the run's feedback budget (Parameters::feedbackBudget) is spent: the press is dropped
  /// (the paper's future work, docs/design.md section 3.5, Reward and human feedback)
  kRefusedBudget,
};

/// Presses crossing from the GUI thread to the session runner. The queue takes a press only
/// while it is admitting presses (setAdmission(kAccepted)); otherwise push() refuses it and
/// says why, so a refused press can never reach a step. The runner switches the admission
/// together with its own state (running, paused, ended), so "was the session running when the
/// press was made" is decided once, under this queue's mutex, with the enqueue.
///
/// A feedback budget (setBudget()) caps the presses the queue accepts in a run: a press beyond
/// it is refused at once (kRefusedBudget), so the participant can be told while pressing, and
/// is counted as refused on the next step taken (take()'s Presses::refused), as the Run counts
/// the presses it refuses itself (Run::withinBudget).
///
/// Thread contract: push(), sessionTimeS(), pressesLeft() and setAdmission() from any thread (the
/// GUI's and the runner's); take() from the runner thread only. One mutex guards every member; each
/// call holds it for a copy of a few entries.
class PressQueue {
 public:
  using Clock = std::chrono::steady_clock;

  /// A new queue refuses presses (kRefusedNoSession) until the runner admits them.
  explicit PressQueue(Clock::time_point sessionStart = Clock::now()) : m_start(sessionStart) {}

  /// Press times count from `sessionStart` from now on (the moment the session starts).
  void restartClock(Clock::time_point sessionStart = Clock::now());

  /// Every press pushed from now on gets `outcome`; only kAccepted queues presses. Opening
  /// the queue (kAccepted after a refusal) at `since` also refuses, with the refusal that was
  /// in force, any later-pushed press stamped before `since`: a press made while paused stays
  /// refused however late it arrives.
  void setAdmission(PressOutcome outcome, Clock::time_point since = Clock::now());

  /// A press of `value` made at `at`. Accepted, it counts on the next step the runner takes;
  /// refused, it is dropped, and the outcome says why. While presses are admitted, one beyond
  /// the budget is refused with kRefusedBudget.
  PressOutcome push(double value, Clock::time_point at = Clock::now());

  /// The most presses the run counts (FeedbackConfig::budget; 0: unlimited); none spent yet.
  void setBudget(std::int64_t budget);
  /// Counts `presses` made by another source of the run (the simulated trainer in sim(C+F))
  /// against the budget; the budget is never overspent.
  void spend(int presses);
  /// How many more presses the budget allows; -1 when there is no budget.
  std::int64_t pressesLeft() const;

  /// `at` in seconds since the session started (the clock of PressEvent::pressTimeS).
  double sessionTimeS(Clock::time_point at) const;

  /// Every press accepted since the last call, stamped with `step` and the time `now`,
  /// appended to `applied`. Returns their sum and count, and in `refused` the presses refused
  /// for the budget since the last call. `applied` should have spare capacity, so the step
  /// does not allocate.
  Presses take(std::int64_t step, std::vector<PressEvent>& applied,
               Clock::time_point now = Clock::now());

 private:
  mutable std::mutex m_mutex;
  Clock::time_point m_start;                                              // guarded by m_mutex
  PressOutcome m_admission = PressOutcome::kRefusedNoSession;             // guarded by m_mutex
  Clock::time_point m_openedAt;                                           // guarded by m_mutex
  PressOutcome m_refusedBeforeOpening = PressOutcome::kRefusedNoSession;  // guarded by m_mutex
  std::vector<PressEvent> m_pending;                                      // guarded by m_mutex
  std::int64_t m_budget = 0;                                              // guarded by m_mutex
  std::int64_t m_spent = 0;                                               // guarded by m_mutex
  int m_refusedForBudget = 0;  // since the last take(); guarded by m_mutex
};

/// "accepted", "paused", "no feedback", "no session", "budget spent": for logs.
const char* pressOutcomeName(PressOutcome outcome);

/// The run note that records a refused press (the study database's run_notes): "press
/// refused while paused: value +1, press_time_s 77.000", "press refused: the feedback budget
/// is spent (40 presses): value +1, press_time_s 77.000". Every such note starts with
/// kRefusedPressNotePrefix; press_time_s is on the presses table's clock.
/// `budget` is the run's feedback budget, named in a kRefusedBudget note.
std::string refusedPressNote(PressOutcome outcome, double value, double pressTimeS,
                             std::int64_t budget = 0);

/// The start of every note made by refusedPressNote().
inline constexpr const char* kRefusedPressNotePrefix = "press refused";

}  // namespace acrl
