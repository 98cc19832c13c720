#include "core/analysis/figure_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/stats/descriptive.h"
#include "core/task/trajectory.h"

namespace acrl::analysis {
namespace {

std::vector<const AnalysedRun*> runsOf(const StudyData& data, const std::string& condition) {
  std::vector<const AnalysedRun*> out;
  for (const AnalysedRun& r : data.runs)
    if (r.condition == condition) out.push_back(&r);
  return out;
}

double sampleSd(const std::vector<double>& values, double mean) {
  if (values.size() < 2) return 0.0;
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

std::vector<int> binned(const std::vector<int>& perPosition, int binSteps) {
  const std::size_t bins = (perPosition.size() + binSteps - 1) / static_cast<std::size_t>(binSteps);
  std::vector<int> out(bins, 0);
  for (std::size_t k = 0; k < perPosition.size(); ++k) out[k / binSteps] += perPosition[k];
  return out;
}

// The mean of equal-length curves, element by element.
std::vector<double> meanCurve(const std::vector<const std::vector<double>*>& curves) {
  if (curves.empty()) return {};
  std::vector<double> out(curves.front()->size(), 0.0);
  for (const auto* c : curves)
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += (*c)[k];
  for (double& v : out) v /= static_cast<double>(curves.size());
  return out;
}

}  // namespace

MaeOverTime maeOverTime(const StudyData& data) {
  MaeOverTime fig;
  fig.windowSteps = data.params.task.trajectory.windowSteps;
  fig.thresholdRad = data.params.task.reward.thresholdRad;
  for (const std::string& code : conditionsPresent(data)) {
    const auto runs = runsOf(data, code);
    std::size_t windows = 0;
    for (const AnalysedRun* r : runs) windows = std::max(windows, r->metrics.windowMae.size());
    MaeSeries s;
    s.condition = code;
    for (std::size_t w = 0; w < windows; ++w) {
      std::vector<double> values;
      for (const AnalysedRun* r : runs)
        if (w < r->metrics.windowMae.size()) values.push_back(r->metrics.windowMae[w]);
      const double mean = summarize(values).mean;
      s.mean.push_back(mean);
      s.sd.push_back(sampleSd(values, mean));
      s.runs.push_back(static_cast<int>(values.size()));
    }
    fig.series.push_back(std::move(s));
  }
  return fig;
}

EmgWindow emgWindow(const StudyData& data) {
  EmgWindow fig;
  const TrajectoryConfig& trajectory = data.params.task.trajectory;
  for (int k = 0; k < trajectory.windowSteps; ++k) fig.ideal.push_back(idealEmg(trajectory, k));
  for (std::size_t p = 0; p < data.participants.size(); ++p) {
    std::vector<const std::vector<double>*> curves;
    for (const AnalysedRun& r : data.runs)
      if (r.participant == data.participants[p] && (r.condition == "C" || r.condition == "CF"))
        curves.push_back(&r.emgByPosition);
    if (curves.empty()) continue;
    fig.curves.push_back({data.participants[p], static_cast<int>(p),
                          static_cast<int>(curves.size()), meanCurve(curves)});
  }
  if (!fig.curves.empty()) return fig;
  for (const std::string& code : conditionsPresent(data)) {
    std::vector<const std::vector<double>*> curves;
    for (const AnalysedRun* r : runsOf(data, code)) curves.push_back(&r->emgByPosition);
    fig.curves.push_back(
        {conditionLabel(code), -1, static_cast<int>(curves.size()), meanCurve(curves)});
  }
  return fig;
}

FeedbackTiming feedbackTiming(const StudyData& data, int binSteps) {
  if (binSteps < 1) throw std::invalid_argument("feedbackTiming: binSteps must be >= 1");
  FeedbackTiming fig;
  const TrajectoryConfig& trajectory = data.params.task.trajectory;
  fig.windowSteps = trajectory.windowSteps;
  fig.binSteps = binSteps;
  // a window after the first, so that the high-to-low ramp at k = 0 shows
  for (int k = 0; k < trajectory.windowSteps; ++k)
    fig.targetRad.push_back(targetAngle(trajectory, trajectory.windowSteps + k));
  const auto present = conditionsPresent(data);
  for (const std::string code : {"CF", "F", "simCF"}) {
    if (std::find(present.begin(), present.end(), code) == present.end()) continue;
    TimingSeries s;
    s.condition = code;
    std::vector<int> perPosition(static_cast<std::size_t>(fig.windowSteps), 0);
    for (const AnalysedRun* r : runsOf(data, code)) {
      ++s.runs;
      for (std::size_t k = 0; k < perPosition.size(); ++k)
        perPosition[k] += r->metrics.feedbackTiming[k];
    }
    s.counts = binned(perPosition, binSteps);
    fig.series.push_back(std::move(s));
  }
  for (const std::string code : {"CF", "simCF", "F"}) {
    std::vector<const AnalysedRun*> runs = runsOf(data, code);
    if (runs.empty()) continue;
    std::stable_sort(runs.begin(), runs.end(), [](const AnalysedRun* a, const AnalysedRun* b) {
      return a->metrics.feedbackCount < b->metrics.feedbackCount;
    });
    const AnalysedRun* example = runs[(runs.size() - 1) / 2];
    fig.exampleCondition = code;
    fig.exampleLabel = example->participant.empty() ? "seed " + std::to_string(example->seed)
                                                    : example->participant;
    fig.exampleTotal = example->metrics.feedbackCount;
    fig.exampleCounts = binned(example->metrics.feedbackTiming, binSteps);
    break;
  }
  return fig;
}

BoxStats boxStats(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("boxStats: empty sample");
  const Summary s = summarize(values);
  BoxStats b;
  b.n = s.n;
  b.q1 = s.q1;
  b.median = s.median;
  b.q3 = s.q3;
  const double reach = 1.5 * (s.q3 - s.q1);
  b.lowerWhisker = s.q1;
  b.upperWhisker = s.q3;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (double v : sorted) {
    if (v < s.q1 - reach || v > s.q3 + reach) {
      b.outliers.push_back(v);
      continue;
    }
    b.lowerWhisker = std::min(b.lowerWhisker, v);
    b.upperWhisker = std::max(b.upperWhisker, v);
  }
  return b;
}

const std::vector<Measure>& allMeasures() {
  static const std::vector<Measure> measures = {Measure::kMae, Measure::kEmgError,
                                                Measure::kFeedbackCount};
  return measures;
}

double measureValue(const RunMetrics& metrics, Measure measure) {
  switch (measure) {
    case Measure::kMae:
      return metrics.mae;
    case Measure::kEmgError:
      return metrics.emgError;
    case Measure::kFeedbackCount:
      return metrics.feedbackCount;
  }
  return 0.0;
}

std::string measureKey(Measure measure) {
  static const char* const kKeys[] = {"mae_rad", "emg_error", "feedback_count"};  // enum order
  return kKeys[static_cast<int>(measure)];
}

MeasureByCondition measureByCondition(const StudyData& data, Measure measure) {
  MeasureByCondition fig;
  fig.measure = measure;
  fig.participants = data.participants;
  fig.maeTailSteps = data.params.maeTailSteps;
  for (const std::string& code : conditionsPresent(data)) {
    ConditionBox c;
    c.condition = code;
    std::vector<double> values;
    for (const AnalysedRun* r : runsOf(data, code)) {
      const double v = measureValue(r->metrics, measure);
      values.push_back(v);
      c.points.push_back({v, participantIndex(data, r->participant), r->runId, r->seed});
    }
    c.box = boxStats(values);
    fig.conditions.push_back(std::move(c));
  }
  return fig;
}

}  // namespace acrl::analysis
