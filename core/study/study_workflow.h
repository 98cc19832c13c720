#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/study/conditions.h"

namespace acrl {

/// The steps of one participant's session, in the order the experimenter meets them.
enum class WorkflowState {
  kStudy,            ///< choose or create the study
  kParticipant,      ///< enrol a participant, or choose one to resume
  kConsent,          ///< consent for the study's form version
  kArmband,          ///< the EMG source: a calibrated Myo (or, for piloting, another source)
  kPractice,         ///< the optional practice, not run yet
  kPracticeRunning,  ///< a practice run is live (running or paused)
  kPracticeDone,     ///< after a practice: run it again, or continue
  kPartReady,        ///< the next part, its instructions not shown yet
  kInstructions,     ///< the part's instructions are on the participant's window
  kPartRunning,      ///< the part's run is live (running or paused)
  kBreak,            ///< a part is complete and another is left
  kComments,         ///< every part complete: the participant's closing comments
  kDone,
};

/// What the experimenter can do. Each has one button in the study runner.
enum class WorkflowAction {
  kNext,              ///< on from the study, participant, consent or armband step
  kBack,              ///< to the step before, where that is safe
  kNewStudy,          ///< a new study
  kRunSimulated,      ///< the study's simulated conditions (headless, no participant)
  kEnrol,             ///< a new participant
  kRunPractice,       ///< a practice run (again, after one)
  kContinue,          ///< from the practice step to the first part left
  kShowInstructions,  ///< the part's instructions on the participant's window
  kStartPart,         ///< the part's run
  kSaveComments,      ///< the closing comments are saved: the session is done
  kNextParticipant,   ///< from done to a new participant
  kWithdraw,          ///< the participant withdraws: their data is deleted
};

/// Why an action or a fact was refused. kNone: it was not.
enum class Refusal {
  kNone,
  kNotInThisState,        ///< the action belongs to another step
  kAtFirstStep,           ///< nothing comes before the study
  kNoStudy,               ///< no study chosen
  kNoParticipant,         ///< no participant chosen
  kParticipantWithdrawn,  ///< the chosen participant has withdrawn
  kNoConsent,             ///< no valid consent for the study's form version
  kArmbandNotReady,       ///< the EMG source is not ready for a condition with human control
  kRunLive,               ///< a run is live (running or paused)
  kNoRunLive,             ///< a run ended that the workflow did not start
  kInstructionsNotShown,  ///< a part starts only after its instructions were shown
  kPartRecorded,          ///< going back would pass a part that is already recorded
  kSessionComplete,       ///< the session is over; only a new participant follows
};

/// What the participant's window shows.
enum class ParticipantScreen {
  kWelcome,               ///< a welcome screen: nothing to do yet
  kPracticeInstructions,  ///< what the practice is (it is C+F)
  kInstructions,          ///< the instructions of the part's condition (screenCondition())
  kRobot,                 ///< the robot and the buttons: whenever a run is live, the study's
                          ///< or one started outside it
  kPracticeOver,          ///< a practice ended
  kBreak,                 ///< a part ended and another is left
  kThanks,                ///< every part is done
};

/// What closing the application (or the study runner) would cost in the current state.
enum class QuitMeaning {
  kNothingToLose,                ///< no participant's session is under way
  kLeavesParticipantUnfinished,  ///< no run is live, but the participant has steps left; they
                                 ///< can resume later at their next unfinished part
  kAbortsLiveRun,                ///< a run is live: quitting stops it, saved as aborted
};

/// How a live run ended.
enum class RunEnd { kFinished, kStopped, kFailed };

/// What the workflow needs to know of the chosen study.
struct StudyFacts {
  std::uint64_t seed = 0;          ///< the study seed
  std::int64_t partSteps = 10400;  ///< steps in each part (the study's parameters)
  double stepMs = 30.0;            ///< control period (the study's parameters), > 0
  std::string arm = "simbody";     ///< the arm the study runs: "simbody" or "kinematic"
};

/// What the workflow needs to know of the chosen participant.
struct ParticipantFacts {
  std::string code;             ///< the pseudonymous code, for display
  std::int64_t enrolIndex = 0;  ///< 0, 1, ... in the order of enrolment
  int conditionOrder = 0;       ///< index into conditionOrders(), 0..5
  /// The first part (0..2) without a complete run; -1 when all three are complete.
  int nextPosition = 0;
  std::array<std::uint64_t, 3> partSeeds{};  ///< the planned runs' seeds, by position
  bool withdrawn = false;
};

/// Whether the EMG source can give a participant's control signal.
struct ArmbandFacts {
  bool ready = false;       ///< a source that a session can start with
  bool realSignal = false;  ///< a Myo; false for a simulated or recorded (piloting) source
};

/// A run the workflow asks for: what the runner hands to the session.
struct PlannedRun {
  const Condition* condition = nullptr;
  std::uint64_t seed = 0;
  std::int64_t steps = 0;
  int orderPosition = -1;  ///< 0..2 for a part; -1 for a practice
  bool practice = false;
};

/// The rules of one participant's session, with no I/O and no Qt: study, participant,
/// consent, armband, an optional practice (repeatable), then for each of the three parts in
/// the participant's counterbalanced order its instructions, its run and a break, then the
/// closing comments, done.
///
/// It takes facts (the study and participant chosen, consent, the armband, how a run ended)
/// and answers what may happen next and why not (refusal()), what the participant's window
/// shows, what a quit would cost, and the runs to start. Actions are applied once they have
/// happened: the runner asks refusal(), does the work (starts the run, writes the database),
/// then calls apply(). No run of any kind starts without valid consent; the participant's
/// window shows the robot whenever a run is live and never instructions during one.
///
/// Not thread-safe: one owner (the study runner, on the GUI thread).
class StudyWorkflow {
 public:
  static constexpr int kParts = 3;
  static constexpr double kPracticeSeconds = 120.0;

  WorkflowState state() const { return m_state; }

  // ---- facts ----

  /// The study chosen in the study step (nullopt: none). Refused outside that step.
  Refusal selectStudy(const std::optional<StudyFacts>& study);
  /// The participant chosen in the participant step (nullopt: none); resets the consent fact
  /// and the practice count. Refused outside that step.
  Refusal selectParticipant(const std::optional<ParticipantFacts>& participant);
  /// Whether the chosen participant has valid consent for the study's form version.
  void setConsentValid(bool valid) { m_consentValid = valid; }
  void setArmband(const ArmbandFacts& armband) { m_armband = armband; }
  /// A run the workflow did not start (a session from the main window) is live: no run of
  /// the study can start until it ends.
  void setOutsideRunLive(bool live) { m_outsideRunLive = live; }

  // ---- actions ----

  /// Why `action` cannot happen now; Refusal::kNone when it can.
  Refusal refusal(WorkflowAction action) const;
  bool allowed(WorkflowAction action) const { return refusal(action) == Refusal::kNone; }
  /// Records that `action` happened and moves on; returns the refusal (and changes nothing)
  /// when it may not happen.
  Refusal apply(WorkflowAction action);
  /// The live run (practice or part) ended. A finished part counts as done; a stopped or
  /// failed one is run again after its instructions. Refused when no run of the workflow is
  /// live.
  Refusal runEnded(RunEnd end);

  // ---- what the state means ----

  const std::optional<StudyFacts>& study() const { return m_study; }
  const std::optional<ParticipantFacts>& participant() const { return m_participant; }
  bool consentValid() const { return m_consentValid; }
  const ArmbandFacts& armband() const { return m_armband; }
  bool runLive() const;
  /// How the last run of the step at hand ended: the practice's while practising, the parts'
  /// after it; nullopt before the first run of either.
  std::optional<RunEnd> lastRunEnd() const { return m_lastRunEnd; }

  /// The part at hand (0..2): the one to run next or running. -1 without a participant or
  /// when every part is done.
  int position() const;
  /// Parts with a complete run (0..3); 0 without a participant.
  int partsDone() const;
  /// The condition of part `position` (0..2) in the participant's order. Requires a
  /// participant; throws std::out_of_range for a position outside 0..2.
  const Condition& partCondition(int position) const;
  /// The next part's run: its condition, planned seed and length. Requires a participant
  /// with a part left; throws std::logic_error otherwise.
  PlannedRun plannedPart() const;
  /// The next practice run: C+F for two minutes, with a seed of its own per repetition.
  /// Requires a study and a participant; throws std::logic_error otherwise.
  PlannedRun plannedPractice() const;
  int practicesRun() const { return m_practicesRun; }
  /// The study's simulated conditions: `seeds` runs of sim(C+F), then as many of sim(C), the
  /// k-th of each (k = 0, 1, ...) with seed studySeed * 1000 + k + 1, so that the two pair up.
  static std::vector<PlannedRun> plannedSimulatedRuns(const StudyFacts& study, int seeds);

  /// Whether a part left needs the participant's control signal (C or C+F): the armband
  /// step asks for a ready source only then. The practice, optional, asks for its own.
  bool armbandNeeded() const;
  /// The condition to select in the main window while the armband is set up, so that its
  /// EMG source panel is in use: the first part left with human control (C or C+F), or C+F
  /// (the practice's) when none is left. nullptr without a participant.
  const Condition* armbandCondition() const;

  /// What the participant's window shows now: the robot whenever a run is live (the study's
  /// or an outside one), so never instructions then.
  ParticipantScreen participantScreen() const;
  /// The condition the instructions on the participant's window are for: the part's, or C+F
  /// for the practice instructions; nullptr on the other screens.
  const Condition* screenCondition() const;

  /// What quitting would cost now. The application asks this before it closes the study
  /// runner or the main window, and words its question after it.
  QuitMeaning quitMeaning() const;

  // ---- lengths ----

  /// Steps of a two-minute practice at `stepMs` (> 0): 4000 at 30 ms.
  static std::int64_t practiceSteps(double stepMs);
  /// "m:ss" for a duration, rounded up to the whole second; "5:12" for 312 s.
  static std::string clockText(std::int64_t milliseconds);
  /// Duration of `steps` steps of `stepMs`, in whole milliseconds.
  static std::int64_t durationMs(std::int64_t steps, double stepMs);
  /// The length of each part, "5:12" for 10400 steps of 30 ms. Requires a study.
  std::string partLengthText() const;
  /// Time left of the live run (the practice's or the part's length) after `stepsTaken`;
  /// the part's length when no run is live. Requires a study.
  std::string timeLeftText(std::int64_t stepsTaken) const;

 private:
  Refusal runRefusal(const Condition& condition) const;
  Refusal nextRefusal() const;
  Refusal backRefusal() const;
  void next();
  void back();
  void clearParticipant();

  WorkflowState m_state = WorkflowState::kStudy;
  std::optional<StudyFacts> m_study;
  std::optional<ParticipantFacts> m_participant;
  bool m_consentValid = false;
  ArmbandFacts m_armband;
  bool m_outsideRunLive = false;
  int m_next = 0;  // first part without a complete run, 0..3
  int m_practicesRun = 0;
  std::optional<RunEnd> m_lastRunEnd;
};

/// The enumerator's name ("kNoConsent"), for logs and test messages.
std::string_view refusalName(Refusal refusal);
/// The enumerator's name ("kPartRunning").
std::string_view stateName(WorkflowState state);

}  // namespace acrl
