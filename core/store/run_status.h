#pragma once

#include <optional>
#include <string>

namespace acrl::store {

/// Where a run stands. The database holds it as text (runs.status); only core/store converts.
enum class RunStatus {
  kPlanned,      ///< enrolled in a participant's order, not started
  kRunning,      ///< live now, or found so by nobody yet
  kComplete,     ///< ran all its steps
  kAborted,      ///< stopped early, with a reason
  kInterrupted,  ///< found running when the application opened the file: it stopped mid-run
  kDiverged,     ///< its agent produced a non-finite value (the reason names it)
};

/// What a run is. The database holds it as text (runs.kind); only core/store converts.
enum class RunKind {
  kSession,    ///< a participant's (or a demo's) live session
  kPractice,   ///< a participant's practice before the first condition
  kSimulated,  ///< a simulated participant's run (simC, simCF)
};

/// The status's name as the database, the exports and the reports write it ("complete").
const char* runStatusName(RunStatus status);
/// The kind's name as the database and the exports write it ("session").
const char* runKindName(RunKind kind);
/// The status a name stands for; nullopt for a name the schema does not allow.
std::optional<RunStatus> runStatusFromName(const std::string& name);
std::optional<RunKind> runKindFromName(const std::string& name);

/// Whether a run with this status stopped before its end (aborted or interrupted): the review
/// flags those.
inline bool endedEarly(RunStatus status) {
  return status == RunStatus::kAborted || status == RunStatus::kInterrupted;
}

}  // namespace acrl::store
