#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/session/press_queue.h"
#include "core/store/study_database.h"
#include "core/study/run.h"
#include "core/study/simulated_participant.h"

namespace acrl::store {

/// The presses a run's records counted, as simulated presses at their steps' start (a simulated
/// trainer presses at most once per step).
std::vector<PressEvent> simulatedPresses(const std::vector<StepRecord>& records);

/// Stores a finished simulated run in run `runId` (created or started by the caller): its
/// records and presses in one transaction, then the run marked complete.
void storeRunResult(StudyDatabase& db, std::int64_t runId, const RunResult& result);

/// Stores a finished run of one of the simulated conditions (kind "simulated") with study
/// `study`, under the study's current parameters; returns the run's id.
std::int64_t storeSimulatedRun(StudyDatabase& db, const StudyRow& study,
                               const std::string& condition, std::uint64_t seed,
                               const RunResult& result, const std::string& softwareVersion);

/// Enrols `person`, a simulated participant, in study `studyId` and takes them through their
/// three parts in their counterbalanced order, as acrl-cli demo-study and the studio's pilot do:
/// each part's run started with the sources its condition takes, simulated and stored, then the
/// participant marked complete. `cancelled` is asked before each part (true: stop there and
/// return false, the participant left unfinished); `partStored` is called after each.
bool storeSimulatedParticipant(StudyDatabase& db, std::int64_t studyId, const Parameters& params,
                               const SimulatedParticipant& person,
                               const std::string& softwareVersion,
                               const std::function<bool()>& cancelled,
                               const std::function<void()>& partStored);

}  // namespace acrl::store
