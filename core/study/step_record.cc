#include "core/study/step_record.h"

#include <algorithm>
#include <cmath>

#include "core/io/csv.h"

namespace acrl {

const std::vector<std::string>& stepRecordColumns() {
  static const std::vector<std::string> columns = {
      "step",       "time_s",    "target_rad",   "learner_rad",  "error_rad",
      "emg",        "ideal_emg", "action",       "mu",           "sigma",
      "reward_mdp", "presses",   "press_count",  "reward_human", "reward_total",
      "delta",      "emg_stale", "reward_count", "punish_count", "refused_count"};
  return columns;
}

std::array<double, kStepRecordFields> stepRecordValues(const StepRecord& r) {
  return {static_cast<double>(r.step),
          r.timeS,
          r.targetRad,
          r.learnerRad,
          r.errorRad,
          r.emg,
          r.idealEmg,
          r.action,
          r.mu,
          r.sigma,
          r.rewardMdp,
          r.presses,
          static_cast<double>(r.pressCount),
          r.rewardHuman,
          r.rewardTotal,
          r.delta,
          r.emgStale ? 1.0 : 0.0,
          static_cast<double>(r.rewardCount),
          static_cast<double>(r.punishCount),
          static_cast<double>(r.refusedCount)};
}

StepRecord stepRecordFromValues(const std::array<double, kStepRecordFields>& v) {
  StepRecord r;
  r.step = static_cast<std::int64_t>(v[0]);
  r.timeS = v[1];
  r.targetRad = v[2];
  r.learnerRad = v[3];
  r.errorRad = v[4];
  r.emg = v[5];
  r.idealEmg = v[6];
  r.action = v[7];
  r.mu = v[8];
  r.sigma = v[9];
  r.rewardMdp = v[10];
  r.presses = v[11];
  r.pressCount = static_cast<int>(v[12]);
  r.rewardHuman = v[13];
  r.rewardTotal = v[14];
  r.delta = v[15];
  r.emgStale = v[16] != 0.0;
  r.rewardCount = static_cast<int>(v[17]);
  r.punishCount = static_cast<int>(v[18]);
  r.refusedCount = static_cast<int>(v[19]);
  return r;
}

bool isIntegerStepColumn(const std::string& column) {
  return column == "step" || column == "press_count" || column == "emg_stale" ||
         column == "reward_count" || column == "punish_count" || column == "refused_count";
}

int rewardsFromPressSum(double presses, int pressCount, double rewardValue, double punishValue) {
  if (pressCount <= 0 || rewardValue == punishValue) return 0;
  // presses = n_r·rewardValue + (pressCount - n_r)·punishValue
  const double rewards = (presses - pressCount * punishValue) / (rewardValue - punishValue);
  return std::clamp(static_cast<int>(std::lround(rewards)), 0, pressCount);
}

std::string stepRecordsCsv(const std::vector<StepRecord>& records) {
  CsvWriter csv;
  csv.reserve(records.size() * 200 + 256);
  csv.row(stepRecordColumns());
  for (const StepRecord& r : records) {
    csv.field(static_cast<long long>(r.step)).field(r.timeS).field(r.targetRad).field(r.learnerRad);
    csv.field(r.errorRad).field(r.emg).field(r.idealEmg).field(r.action).field(r.mu).field(r.sigma);
    csv.field(r.rewardMdp).field(r.presses).field(r.pressCount).field(r.rewardHuman);
    csv.field(r.rewardTotal).field(r.delta);
    csv.field(r.emgStale ? 1 : 0).field(r.rewardCount).field(r.punishCount).field(r.refusedCount);
    csv.endRow();
  }
  return csv.take();
}

}  // namespace acrl
