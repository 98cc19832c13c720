#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/study/metrics.h"
#include "core/study/parameters.h"
#include "core/study/step_record.h"

namespace acrl::analysis {

/// The presses counted on one step of a run (a step with at least one).
struct PressStep {
  std::int64_t step = 0;
  int rewards = 0;
  int punishments = 0;
};

/// One run that the analyses use: its identity and what the figures and tests need of its steps.
struct AnalysedRun {
  std::int64_t runId = 0;   ///< database run id; 0 for a run of a batch folder
  std::string condition;    ///< condition code: C, CF, F, simCF, simC
  std::string participant;  ///< pseudonymous code; empty for a simulated run
  std::uint64_t seed = 0;
  /// The arm it ran: "simbody" (the simulated Nao) or "kinematic" (the ideal servo); a study
  /// run's recorded arm (RunInfo::arm), a batch run's parameters' arm
  std::string arm;
  std::string source;      ///< where its steps came from ("run 12", "runs/simC-seed1.csv")
  std::int64_t steps = 0;  ///< steps logged
  int windowSteps = 800;   ///< the trajectory's window length, steps
  RunMetrics metrics;      ///< computeMetrics() with the run's own parameters
  /// Mean EMG (the control signal the agent saw) at each window position k over the run's
  /// steps, windowSteps values: the run's EMG reshaped into one window (the paper's Fig. 2).
  std::vector<double> emgByPosition;
  int rewards = 0;      ///< REWARD presses counted over the run (StepRecord::rewardCount)
  int punishments = 0;  ///< PUNISH presses counted (StepRecord::punishCount)
  int refused = 0;      ///< presses refused, the feedback budget spent (StepRecord::refusedCount)
  /// The steps with counted presses, in step order: the single window of Fig. 3.
  std::vector<PressStep> pressSteps;
  /// Presses per step on the steps where the target moves (its angle differs from the previous
  /// step's) and on those where it rests, for the paper's Fig. 3 remark that feedback drops
  /// while the target moves; the first step, with no previous one, counts in neither. Empty for
  /// a condition without feedback (C, sim(C)) and where the run has no step of the kind.
  std::optional<double> pressesMovingPerStep;
  std::optional<double> pressesRestPerStep;
  /// The participant's reaction delay, steps: estimateReactionDelaySteps() on a C or C+F run
  /// (core/analysis/reaction_delay.h, docs/design.md section 4); empty for the other conditions,
  /// whose control signal is not the participant's, and for a run with no usable set-point change.
  std::optional<double> reactionDelaySteps;
};

/// A run that is listed but left out of the figures and statistics, and why.
struct ExcludedRun {
  std::int64_t runId = 0;
  std::string condition;
  std::string participant;
  std::string status;  ///< the stored status (planned, aborted, interrupted, complete, ...)
  std::string reason;  ///< one line, English
};

/// Everything loaded from one study or one batch folder.
struct StudyData {
  std::string name;    ///< the study's name, or the batch folder's
  std::string source;  ///< the database file or the batch folder
  Parameters params;   ///< the first analysed run's parameters (window, threshold, trajectory)
  /// Participant codes in enrolment order, those with at least one analysed run only.
  std::vector<std::string> participants;
  std::vector<AnalysedRun> runs;  ///< in the order they were stored
  std::vector<ExcludedRun> excluded;
};

/// Fills an AnalysedRun's step-derived fields (steps, windowSteps, metrics, emgByPosition, the
/// press counts and rates) from its records and parameters; the identity fields are left as they
/// are, and run.condition must be set (the press rates are kept for feedback conditions only).
void analyseSteps(const std::vector<StepRecord>& records, const Parameters& params,
                  AnalysedRun& run);

/// The index of `code` in data.participants, or -1 (a simulated run, or an unknown code).
int participantIndex(const StudyData& data, const std::string& code);

/// The condition codes that have analysed runs, in the paper's order (C, CF, F, simCF, simC).
std::vector<std::string> conditionsPresent(const StudyData& data);

/// The paper's name of a condition code ("CF" -> "C+F"); the code itself if unknown.
std::string conditionLabel(const std::string& code);

/// Whether a condition has feedback (C+F, F, sim(C+F)).
bool hasFeedback(const std::string& code);

/// Whether a condition code is one of the participant's (C, CF, F).
bool isHumanCondition(const std::string& code);

/// The three within-participant conditions, in the paper's order.
const std::vector<std::string>& humanConditions();

}  // namespace acrl::analysis
