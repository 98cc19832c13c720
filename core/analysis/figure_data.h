#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/study_data.h"

namespace acrl::analysis {

/// One condition's curve of the paper's Fig. 1.
struct MaeSeries {
  std::string condition;     ///< condition code
  std::vector<double> mean;  ///< per window w: mean over runs of windowMae[w], rad
  std::vector<double> sd;    ///< per window: sample standard deviation over runs (0 for one run)
  std::vector<int> runs;     ///< per window: how many runs reached it
};

/// Fig. 1: MAE over time, per window, mean ± SD over the runs (participants) of each condition.
struct MaeOverTime {
  int windowSteps = 800;
  double thresholdRad = 0.05;     ///< the reward threshold, drawn as a line
  std::vector<MaeSeries> series;  ///< conditions in the paper's order
};
MaeOverTime maeOverTime(const StudyData& data);

/// One condition's band of Fig. 2: at each window position k, the median and the type-7
/// quartiles over the condition's curves, each curve one run's EMG by position
/// (AnalysedRun::emgByPosition).
struct EmgBand {
  std::string condition;
  int curves = 0;              ///< runs it spans: one per participant in C and C+F
  std::vector<double> median;  ///< at each k
  std::vector<double> q1;      ///< lower quartile at each k
  std::vector<double> q3;      ///< upper quartile at each k
};

/// Fig. 2: EMG over one window. The ideal signal, and for each human-control condition (C, C+F)
/// the median over its participants with the IQR band, the spread of the participants' control.
/// Without any participant (a batch folder) the simulated conditions stand in, over their runs.
struct EmgWindow {
  std::vector<double> ideal;   ///< ideal EMG at each k: 0 while extended, 1 while flexed
  std::vector<EmgBand> bands;  ///< C, C+F; or sim(C+F), sim(C); paper's order
};
EmgWindow emgWindow(const StudyData& data);

/// Presses by window position of one condition's runs.
struct TimingSeries {
  std::string condition;
  int runs = 0;
  double windows = 0.0;     ///< windows its runs span: Σ steps / windowSteps
  std::vector<int> counts;  ///< presses of all its runs per bin
};

/// Fig. 3: feedback timing over the window: per feedback condition the presses per window of
/// all its runs, and, as in the paper, the rewards and punishments of one window of one run,
/// with that window's target.
struct FeedbackTiming {
  int windowSteps = 800;
  int binSteps = 20;
  std::vector<TimingSeries> series;      ///< conditions with feedback (CF, F, simCF), paper's order
  std::string exampleCondition;          ///< empty when there is no run to take the example from
  std::string exampleLabel;              ///< the example run's participant code, or "seed N"
  std::int64_t exampleRunId = 0;         ///< its database run id (0 in a batch folder)
  int exampleWindow = 0;                 ///< the window shown, 1-based
  int exampleWindows = 0;                ///< the run's windows (the last may be partial)
  int exampleRewards = 0;                ///< REWARD presses in that window
  int examplePunishments = 0;            ///< PUNISH presses in that window
  std::vector<int> exampleRewardCounts;  ///< its rewards per bin
  std::vector<int> examplePunishCounts;  ///< its punishments per bin
  /// The target angle at each k of the example's window; without an example, of a window after
  /// the first (the high-to-low ramp at k = 0 shows).
  std::vector<double> targetRad;
};
/// The example run is the C+F run with the median MAE (the lower median for an even count), or
/// the sim(C+F) run so chosen when there is no C+F run, or the F run; its window is the last
/// whole one (a late window, the agent's behaviour settled), or the first if none is whole.
FeedbackTiming feedbackTiming(const StudyData& data, int binSteps = 20);

/// Box-plot statistics: type-7 quartiles, whiskers at the most extreme data within 1.5 IQR of
/// the box (Tukey), the rest as outliers.
struct BoxStats {
  int n = 0;
  double lowerWhisker = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double upperWhisker = 0.0;
  std::vector<double> outliers;  ///< ascending
};
/// Throws std::invalid_argument for an empty sample.
BoxStats boxStats(const std::vector<double>& values);

/// The per-run measures of Figs. 4-6: the feedback count, and its rewards and punishments apart.
enum class Measure { kMae, kEmgError, kFeedbackCount, kRewards, kPunishments };
const std::vector<Measure>& allMeasures();
double measureValue(const AnalysedRun& run, Measure measure);
/// Whether the measure counts feedback (which condition C has none of by design).
bool isFeedbackMeasure(Measure measure);
/// Column-style key: "mae_rad", "emg_error", "feedback_count", "rewards", "punishments".
std::string measureKey(Measure measure);

/// One run's value in a box figure.
struct BoxPoint {
  double value = 0.0;
  int participant = -1;  ///< index into StudyData::participants; -1 for a simulated run
  std::int64_t runId = 0;
  std::uint64_t seed = 0;
};

struct ConditionBox {
  std::string condition;
  BoxStats box;
  std::vector<BoxPoint> points;  ///< in the order of StudyData::runs
};

/// Figs. 4-6: a measure by condition, one box per condition present (paper's order); the
/// points of the human conditions carry the participant, for colours and lines across
/// conditions.
struct MeasureByCondition {
  Measure measure = Measure::kMae;
  std::vector<std::string> participants;  ///< StudyData::participants
  std::vector<ConditionBox> conditions;
  std::int64_t maeTailSteps = 5000;  ///< the MAE's tail: StudyData::params.maeTailSteps
};
MeasureByCondition measureByCondition(const StudyData& data, Measure measure);

/// Fig. 6: the feedback by condition, its rewards and punishments apart.
struct FeedbackByCondition {
  MeasureByCondition rewards;
  MeasureByCondition punishments;
};
FeedbackByCondition feedbackByCondition(const StudyData& data);

}  // namespace acrl::analysis
