#include "core/store/run_results.h"

#include "core/study/conditions.h"
#include "core/study/randomizer.h"

namespace acrl::store {

std::vector<PressEvent> simulatedPresses(const std::vector<StepRecord>& records) {
  std::vector<PressEvent> presses;
  for (const StepRecord& r : records)
    if (r.pressCount > 0) presses.push_back(PressEvent{r.presses, r.timeS, r.step, true, r.timeS});
  return presses;
}

void storeRunResult(StudyDatabase& db, std::int64_t runId, const RunResult& result) {
  db.append(runId, result.records, simulatedPresses(result.records), {});
  // the records are at hand: the metrics need not be read back
  const std::optional<StoredMetrics> metrics =
      result.records.empty() ? std::nullopt
                             : std::optional<StoredMetrics>(StoredMetrics::of(computeMetrics(
                                   result.records, runParameters(db.run(runId).info))));
  if (result.divergence.happened()) {
    // the run stopped at the step whose agent produced a non-finite value: a result, not a
    // complete run (Run::divergence)
    db.addNote(runId, result.divergence.text(), result.divergence.step);
    db.finishRun(runId, RunStatus::kDiverged, result.divergence.text(), metrics);
  } else {
    db.finishRun(runId, RunStatus::kComplete, {}, metrics);
  }
}

std::int64_t storeSimulatedRun(StudyDatabase& db, const StudyRow& study,
                               const std::string& condition, std::uint64_t seed,
                               const RunResult& result, const std::string& softwareVersion) {
  RunInfo info;
  info.condition = condition;
  info.seed = seed;
  info.parametersJson = study.parametersJson;
  info.parametersVersion = study.parametersVersion;
  info.softwareVersion = softwareVersion;
  info.arm = result.arm;
  info.emgSource = result.controlSource;
  info.feedbackSource = result.feedbackSource;
  info.stepsPlanned = static_cast<std::int64_t>(result.records.size());
  info.studyId = study.id;
  info.kind = RunKind::kSimulated;
  const std::int64_t id = db.createRun(info);
  storeRunResult(db, id, result);
  return id;
}

bool storeSimulatedParticipant(StudyDatabase& db, std::int64_t studyId, const Parameters& params,
                               const SimulatedParticipant& person,
                               const std::string& softwareVersion,
                               const std::function<bool()>& cancelled,
                               const std::function<void()>& partStored) {
  const ParticipantRow p = db.enrolParticipant(studyId, simulatedParticipantSource(person));
  for (int position = 0; position < 3; ++position) {
    if (cancelled()) return false;
    // the sources this position's condition takes: the participant's, or none / simulated
    const Condition& planned = *findCondition(conditionOrders()[p.conditionOrder][position]);
    RunInfo info;
    info.softwareVersion = softwareVersion;
    info.arm = params.arm;
    info.emgSource =
        planned.control == ControlKind::kHuman ? simulatedParticipantSource(person) : "simulated";
    info.feedbackSource = planned.humanFeedback() ? simulatedTrainerSource(person) : "none";
    info.stepsPlanned = params.steps;
    const std::int64_t id = db.startParticipantRun(p.id, position, info);
    const RunRow run = db.run(id);
    storeRunResult(
        db, id,
        simulateParticipantRun(params, *findCondition(run.info.condition), person, run.info.seed));
    partStored();
  }
  db.setParticipantStatus(p.id, "complete");
  return true;
}

}  // namespace acrl::store
