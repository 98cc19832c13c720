#include "core/study/step_record.h"

#include "core/io/csv.h"

namespace acrl {

const std::vector<std::string>& stepRecordColumns() {
  static const std::vector<std::string> columns = {
      "step",     "time_s", "target_rad", "learner_rad", "error_rad",    "emg",
      "ideal_emg", "action", "mu",         "sigma",       "reward_mdp",   "presses",
      "press_count", "reward_human", "reward_total", "delta"};
  return columns;
}


std::string stepRecordsCsv(const std::vector<StepRecord>& records) {
  CsvWriter csv;
  csv.reserve(records.size() * 200 + 256);
  csv.row(stepRecordColumns());
  for (const StepRecord& r : records) {
    csv.field(static_cast<long long>(r.step)).field(r.timeS).field(r.targetRad).field(r.learnerRad);
    csv.field(r.errorRad).field(r.emg).field(r.idealEmg).field(r.action).field(r.mu).field(r.sigma);
    csv.field(r.rewardMdp).field(r.presses).field(r.pressCount).field(r.rewardHuman);
    csv.field(r.rewardTotal).field(r.delta).endRow();
  }
  return csv.take();
}

}  // namespace acrl
