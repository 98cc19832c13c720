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

/// One curve of Fig. 2: a participant's EMG reshaped into one window.
struct EmgCurve {
  std::string label;        ///< participant code, or the condition's label for simulated EMG
  int participant = -1;     ///< index into StudyData::participants; -1 for simulated EMG
  int runs = 0;             ///< runs averaged
  std::vector<double> emg;  ///< mean EMG at each window position k
};

/// Fig. 2: EMG over one window. The ideal signal, and for each participant the mean over their
/// human-control runs (C, C+F) of each run's EMG by window position. Without any participant
/// (a batch folder) one curve per simulated condition stands in.
struct EmgWindow {
  std::vector<double> ideal;  ///< ideal EMG at each k: 0 while extended, 1 while flexed
  std::vector<EmgCurve> curves;
};
EmgWindow emgWindow(const StudyData& data);

/// Presses by window position of one condition's runs.
struct TimingSeries {
  std::string condition;
  int runs = 0;
  std::vector<int> counts;  ///< presses of all its runs per bin
};

/// Fig. 3: feedback timing over the window, one example run highlighted, the target overlaid.
struct FeedbackTiming {
  int windowSteps = 800;
  int binSteps = 20;
  std::vector<TimingSeries> series;  ///< conditions with feedback (CF, F, simCF), paper's order
  std::string exampleCondition;      ///< empty when no run has feedback
  std::string exampleLabel;          ///< the example run's participant code, or "seed N"
  int exampleTotal = 0;              ///< its feedback count
  std::vector<int> exampleCounts;    ///< its presses per bin
  std::vector<double> targetRad;     ///< target angle at each k of a window after the first
};
/// The example run is the median-feedback run of C+F (the lower median for an even count), or
/// of sim(C+F) when there is no C+F run, or of F.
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

/// The per-run measures of Figs. 4-6.
enum class Measure { kMae, kEmgError, kFeedbackCount };
const std::vector<Measure>& allMeasures();
double measureValue(const RunMetrics& metrics, Measure measure);
/// Column-style key: "mae_rad", "emg_error", "feedback_count".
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

}  // namespace acrl::analysis
