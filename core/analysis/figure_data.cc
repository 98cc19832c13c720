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
  const auto present = conditionsPresent(data);
  const bool human = std::any_of(present.begin(), present.end(),
                                 [](const std::string& c) { return c == "C" || c == "CF"; });
  for (const std::string code : {"C", "CF", "simCF", "simC"}) {
    if (human != (code == std::string("C") || code == std::string("CF"))) continue;
    const auto runs = runsOf(data, code);
    if (runs.empty()) continue;
    EmgBand band;
    band.condition = code;
    band.curves = static_cast<int>(runs.size());
    std::vector<double> at(runs.size());
    for (std::size_t k = 0; k < fig.ideal.size(); ++k) {
      for (std::size_t i = 0; i < runs.size(); ++i) at[i] = runs[i]->emgByPosition[k];
      const Summary s = summarize(at);
      band.median.push_back(s.median);
      band.q1.push_back(s.q1);
      band.q3.push_back(s.q3);
    }
    fig.bands.push_back(std::move(band));
  }
  return fig;
}

FeedbackTiming feedbackTiming(const StudyData& data, int binSteps) {
  if (binSteps < 1) throw std::invalid_argument("feedbackTiming: binSteps must be >= 1");
  FeedbackTiming fig;
  const TrajectoryConfig& trajectory = data.params.task.trajectory;
  fig.windowSteps = trajectory.windowSteps;
  fig.binSteps = binSteps;
  const auto present = conditionsPresent(data);
  for (const std::string code : {"CF", "F", "simCF"}) {
    if (std::find(present.begin(), present.end(), code) == present.end()) continue;
    TimingSeries s;
    s.condition = code;
    std::vector<int> perPosition(static_cast<std::size_t>(fig.windowSteps), 0);
    for (const AnalysedRun* r : runsOf(data, code)) {
      ++s.runs;
      s.windows += static_cast<double>(r->steps) / fig.windowSteps;
      for (std::size_t k = 0; k < perPosition.size(); ++k)
        perPosition[k] += r->metrics.feedbackTiming[k];
    }
    s.counts = binned(perPosition, binSteps);
    fig.series.push_back(std::move(s));
  }
  std::int64_t windowStart = fig.windowSteps;  // without an example: a window after the first
  for (const std::string code : {"CF", "simCF", "F"}) {
    std::vector<const AnalysedRun*> runs = runsOf(data, code);
    if (runs.empty()) continue;
    std::stable_sort(runs.begin(), runs.end(), [](const AnalysedRun* a, const AnalysedRun* b) {
      return a->metrics.mae < b->metrics.mae;
    });
    const AnalysedRun* example = runs[(runs.size() - 1) / 2];
    fig.exampleCondition = code;
    fig.exampleLabel = example->participant.empty() ? "seed " + std::to_string(example->seed)
                                                    : example->participant;
    fig.exampleRunId = example->runId;
    const std::int64_t whole = example->steps / fig.windowSteps;
    fig.exampleWindows = static_cast<int>((example->steps + fig.windowSteps - 1) / fig.windowSteps);
    fig.exampleWindow = static_cast<int>(std::max<std::int64_t>(whole, 1));
    windowStart = (fig.exampleWindow - 1) * static_cast<std::int64_t>(fig.windowSteps);
    std::vector<int> rewards(static_cast<std::size_t>(fig.windowSteps), 0);
    std::vector<int> punishments(rewards.size(), 0);
    for (const PressStep& p : example->pressSteps) {
      if (p.step < windowStart || p.step >= windowStart + fig.windowSteps) continue;
      const auto k = static_cast<std::size_t>(p.step - windowStart);
      rewards[k] += p.rewards;
      punishments[k] += p.punishments;
      fig.exampleRewards += p.rewards;
      fig.examplePunishments += p.punishments;
    }
    fig.exampleRewardCounts = binned(rewards, binSteps);
    fig.examplePunishCounts = binned(punishments, binSteps);
    break;
  }
  for (int k = 0; k < trajectory.windowSteps; ++k)
    fig.targetRad.push_back(targetAngle(trajectory, windowStart + k));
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
                                                Measure::kFeedbackCount, Measure::kRewards,
                                                Measure::kPunishments};
  return measures;
}

double measureValue(const AnalysedRun& run, Measure measure) {
  switch (measure) {
    case Measure::kMae:
      return run.metrics.mae;
    case Measure::kEmgError:
      return run.metrics.emgError;
    case Measure::kFeedbackCount:
      return run.metrics.feedbackCount;
    case Measure::kRewards:
      return run.rewards;
    case Measure::kPunishments:
      return run.punishments;
  }
  return 0.0;
}

bool isFeedbackMeasure(Measure measure) {
  return measure == Measure::kFeedbackCount || measure == Measure::kRewards ||
         measure == Measure::kPunishments;
}

std::string measureKey(Measure measure) {
  static const char* const kKeys[] = {"mae_rad", "emg_error", "feedback_count", "rewards",
                                      "punishments"};  // enum order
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
      const double v = measureValue(*r, measure);
      values.push_back(v);
      c.points.push_back({v, participantIndex(data, r->participant), r->runId, r->seed});
    }
    c.box = boxStats(values);
    fig.conditions.push_back(std::move(c));
  }
  return fig;
}

FeedbackByCondition feedbackByCondition(const StudyData& data) {
  return {measureByCondition(data, Measure::kRewards),
          measureByCondition(data, Measure::kPunishments)};
}

}  // namespace acrl::analysis
