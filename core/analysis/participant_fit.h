#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/study_loader.h"
#include "core/human/human_params.h"
#include "core/study/step_record.h"

namespace acrl::store {
class StudyDatabase;
}

namespace acrl::analysis {

/// One logged run of a participant: its steps and the band its feedback was judged by.
struct LoggedRun {
  std::int64_t runId = 0;
  std::vector<StepRecord> steps;
  double thresholdRad = 0.05;  ///< the run's task.reward.thresholdRad
  int windowSteps = 800;       ///< the run's trajectory window
};

/// A participant's complete runs, by condition (docs/design.md section 4, A twin from data).
struct ParticipantRuns {
  std::string code;
  std::vector<LoggedRun> control;   ///< C
  std::vector<LoggedRun> dualTask;  ///< C+F
  std::vector<LoggedRun> feedback;  ///< F
};

/// The control signal's style, estimated from runs of one condition (C, or C+F).
struct ControlFit {
  int changes = 0;              ///< usable set-point changes (setPointResponses())
  double delayMeanSteps = 0.0;  ///< median of the changes' delays
  double delaySdSteps = 0.0;    ///< their spread: 1.4826 · median absolute deviation
  /// The answer's size at the run's start: a line fitted (least squares) to each change's
  /// (toSignal - fromSignal) / (toIdeal - fromIdeal) against its step, in windows.
  double amplitude = 0.0;
  double fatiguePerWindow = 0.0;  ///< minus that line's slope, at least 0
  /// Robust sd of the signal around each settled plateau's median (ChangeResponse): on the
  /// side away from the nearer end of [0, 1], where clipping does not cut the noise off, the
  /// median distance divided by 0.6745 (a half-normal's median), so spikes and drop-outs
  /// hardly move it.
  double noiseSd = 0.0;
  /// Artefacts, counted from kSettleSteps after each answer to the end of its plateau. A spike:
  /// one step past half-way between the signal's levels where it rests (after a fall), its
  /// neighbours not; a drop-out: a stretch below half-way on a flexed plateau (after a rise),
  /// its length known when it ends within the plateau. Their rates are per step looked at.
  std::int64_t restStepsSeen = 0;
  std::int64_t flexedStepsSeen = 0;
  int spikes = 0;
  int dropouts = 0;
  double spikeRate = 0.0;
  double dropoutRate = 0.0;
  std::optional<int> dropoutSteps;  ///< the median length of the drop-outs seen whole
};

/// Steps after an answer before fitControl() looks for artefacts: the answer's own edge.
inline constexpr int kSettleSteps = 5;

/// Estimates the control style from `runs`; nullopt when none has a usable set-point change.
std::optional<ControlFit> fitControl(const std::vector<LoggedRun>& runs);

/// Whether step i of a run is judged REWARD by the trainer's rule (docs/design.md section 3.6):
/// the error is inside the band, or the step made it smaller. Step 0 compares with no error.
bool deservesReward(const std::vector<StepRecord>& steps, std::size_t i, double thresholdRad);

/// The feedback style, estimated from runs of one condition (F, or C+F). A step's presses are
/// its REWARD, PUNISH and refused presses; the target moves on a step whose targetRad differs
/// from the step before's.
struct FeedbackFit {
  std::int64_t presses = 0;      ///< every press of the runs
  std::int64_t restSteps = 0;    ///< steps with the target at rest
  std::int64_t movingSteps = 0;  ///< steps with the target moving
  double pressesPerStep = 0.0;   ///< presses per step at rest
  double movingFactor = 0.0;     ///< presses per step while moving / pressesPerStep
  double pressesPerRun = 0.0;    ///< mean presses per run
  int pressDelaySteps = 0;       ///< lag L in [0, kMaxPressDelaySteps] of best agreement
  double agreement = 0.0;        ///< share of presses that were the deserved one at lag L
  /// From the presses judged at lag L, pR = P(REWARD | deserved REWARD) and
  /// qR = P(REWARD | deserved PUNISH): the human model's bias b and accuracy a give
  /// pR + qR = 1 + b and pR - qR = (1 - |b|)(2a - 1) (FeedbackStyle::rewardBias), so
  /// b = pR + qR - 1 and a = (1 + (pR - qR) / (1 - |b|)) / 2, kept to [-1, 1] and [0, 1].
  /// Unset when fewer than 10 presses judged a step of either kind, or when |b| = 1.
  std::optional<double> rewardBias;
  std::optional<double> accuracy;
};

/// The longest press delay fitFeedback() considers, in steps (1.8 s at 30 ms).
inline constexpr int kMaxPressDelaySteps = 60;

/// Estimates the feedback style from `runs`; nullopt when they have no press.
std::optional<FeedbackFit> fitFeedback(const std::vector<LoggedRun>& runs);

/// A participant's twin: the estimated HumanParams, and what each estimate came from.
struct ParticipantFit {
  /// Estimated where the runs allow; every other field keeps HumanParams' default, and
  /// `kept` names it.
  human::HumanParams params;
  std::optional<ControlFit> control;            ///< from C
  std::optional<ControlFit> dualTaskControl;    ///< from C+F
  std::optional<FeedbackFit> feedback;          ///< from F
  std::optional<FeedbackFit> dualTaskFeedback;  ///< from C+F
  std::vector<std::string> kept;  ///< "control.spikeRate", ...: the parameters not estimated
};

/// Fits a twin to `runs`:
///  - control (delay mean and spread, amplitude, fatigue, noise, spikes and drop-outs) from C,
///    else from C+F;
///  - the dual-task cost from C+F against C (extraDelaySteps, the difference of the delays,
///    at least 0; noiseFactor, the ratio of the noise, at least 1) and against F
///    (feedbackFactor, the ratio of the presses per step at rest, at most 1);
///  - feedback style from F, else from C+F.
/// Each value is kept to the range a population file allows (core/human/parameter_table.h).
ParticipantFit fitParticipant(const ParticipantRuns& runs);

/// A participant code (or study name) the database does not hold, or one that is ambiguous.
class UnknownParticipantError : public AnalysisError {
 public:
  using AnalysisError::AnalysisError;
};

/// The complete runs (kind session) of C, C+F and F of the participant with code `code`, with
/// their steps. `study`: the study's name, needed only when the code is enrolled in more than
/// one study of the file. Throws UnknownParticipantError for a code the database does not
/// hold, an ambiguous one and an unknown study; AnalysisError for a database that cannot be
/// read.
ParticipantRuns loadParticipantRuns(const store::StudyDatabase& db, const std::string& code,
                                    const std::string& study = {});

}  // namespace acrl::analysis
