#include "core/study/step_record.h"

#include "core/io/csv.h"

namespace acrl {

const std::vector<std::string>& stepRecordColumns() {
  static const std::vector<std::string> columns = {
      "step",        "time_s",       "target_rad",   "learner_rad", "error_rad",  "emg",
      "ideal_emg",   "action",       "mu",           "sigma",       "reward_mdp", "presses",
      "press_count", "reward_human", "reward_total", "delta",       "emg_stale"};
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
          r.emgStale ? 1.0 : 0.0};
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
  return r;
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
    csv.field(r.emgStale ? 1 : 0).endRow();
  }
  return csv.take();
}

}  // namespace acrl
