#include "core/store/run_results.h"

namespace acrl::store {

std::vector<PressEvent> simulatedPresses(const std::vector<StepRecord>& records) {
  std::vector<PressEvent> presses;
  for (const StepRecord& r : records)
    if (r.pressCount > 0) presses.push_back(PressEvent{r.presses, r.timeS, r.step, true, r.timeS});
  return presses;
}

void storeRunResult(StudyDatabase& db, std::int64_t runId, const RunResult& result) {
  db.append(runId, result.records, simulatedPresses(result.records), {});
  db.finishRun(runId, "complete");
}

}  // namespace acrl::store
