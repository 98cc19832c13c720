#include "core/analysis/study_data.h"

#include <algorithm>

#include "core/analysis/reaction_delay.h"
#include "core/study/conditions.h"

namespace acrl::analysis {

void analyseSteps(const std::vector<StepRecord>& records, const Parameters& params,
                  AnalysedRun& run) {
  run.steps = static_cast<std::int64_t>(records.size());
  run.windowSteps = params.task.trajectory.windowSteps;
  run.metrics = computeMetrics(records, params);
  const auto w = static_cast<std::size_t>(run.windowSteps);
  std::vector<double> sum(w, 0.0);
  std::vector<int> count(w, 0);
  for (const StepRecord& r : records) {
    const auto k = static_cast<std::size_t>(r.step % run.windowSteps);
    sum[k] += r.emg;
    ++count[k];
  }
  run.emgByPosition.assign(w, 0.0);
  for (std::size_t k = 0; k < w; ++k)
    if (count[k] > 0) run.emgByPosition[k] = sum[k] / count[k];

  run.rewards = run.punishments = run.refused = 0;
  run.pressSteps.clear();
  long long moving = 0, movingPresses = 0, rest = 0, restPresses = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const StepRecord& r = records[i];
    run.rewards += r.rewardCount;
    run.punishments += r.punishCount;
    run.refused += r.refusedCount;
    if (r.rewardCount + r.punishCount > 0)
      run.pressSteps.push_back({r.step, r.rewardCount, r.punishCount});
    if (i == 0) continue;
    if (r.targetRad != records[i - 1].targetRad) {
      ++moving;
      movingPresses += r.pressCount;
    } else {
      ++rest;
      restPresses += r.pressCount;
    }
  }
  run.reactionDelaySteps.reset();
  if (run.condition == "C" || run.condition == "CF")
    run.reactionDelaySteps = estimateReactionDelaySteps(records);
  run.pressesMovingPerStep.reset();
  run.pressesRestPerStep.reset();
  if (!hasFeedback(run.condition)) return;
  if (moving > 0) run.pressesMovingPerStep = static_cast<double>(movingPresses) / moving;
  if (rest > 0) run.pressesRestPerStep = static_cast<double>(restPresses) / rest;
}

int participantIndex(const StudyData& data, const std::string& code) {
  if (code.empty()) return -1;
  const auto it = std::find(data.participants.begin(), data.participants.end(), code);
  return it == data.participants.end() ? -1 : static_cast<int>(it - data.participants.begin());
}

std::vector<std::string> conditionsPresent(const StudyData& data) {
  std::vector<std::string> out;
  for (const Condition& c : allConditions()) {
    const std::string code(c.code);
    const bool present = std::any_of(data.runs.begin(), data.runs.end(),
                                     [&](const AnalysedRun& r) { return r.condition == code; });
    if (present) out.push_back(code);
  }
  return out;
}

std::string conditionLabel(const std::string& code) {
  const Condition* c = findCondition(code);
  return c ? std::string(c->label) : code;
}

bool hasFeedback(const std::string& code) {
  const Condition* c = findCondition(code);
  return c && c->feedback != FeedbackKind::kNone;
}

const std::vector<std::string>& humanConditions() {
  static const std::vector<std::string> codes = {"C", "CF", "F"};
  return codes;
}

bool isHumanCondition(const std::string& code) {
  const auto& codes = humanConditions();
  return std::find(codes.begin(), codes.end(), code) != codes.end();
}

}  // namespace acrl::analysis
