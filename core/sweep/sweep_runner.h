#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/sweep/sweep_plan.h"
#include "core/sweep/sweep_task_result.h"

namespace acrl {

/// Tasks first..last of a plan, both 1-based and included.
struct TaskRange {
  int first = 1;
  int last = 1;
  /// Reads "I-J" (I <= J) or "I"; nullopt otherwise.
  static std::optional<TaskRange> parse(const std::string& text);
};

/// The files of a sweep folder (docs/design.md, "Parameter sweeps"): DIR/plan.json, and per
/// task N in DIR/tasks: NNNNNN.json (its result), NNNNNN.failed.json (why it failed),
/// NNNNNN.claim (the process running it: "PID HOST"); DIR/steps/NNNNNN.csv with keep_steps.
/// Whether task N has its result: NNNNNN.json, not empty (one a power cut emptied is run again).
bool taskDone(const std::filesystem::path& dir, int task);
std::filesystem::path sweepTaskFile(const std::filesystem::path& dir, int task);
std::filesystem::path sweepFailedFile(const std::filesystem::path& dir, int task);
std::filesystem::path sweepClaimFile(const std::filesystem::path& dir, int task);
std::filesystem::path sweepStepsFile(const std::filesystem::path& dir, int task);

/// Runs one task (simulateRun with the plan's parameters at its point; with a population key,
/// simulateParticipantRun with `participants`' participant of the task's run, as
/// sweepParticipants() draws them); a run that throws (one that cannot start: RunError,
/// SweepError) is returned with status "failed" and the message. Writes the task's per-step CSV
/// when `stepsFile` is not empty; FileError if it cannot.
SweepTaskResult runSweepTask(
    const SweepPlan& plan, const SweepTask& task, const std::filesystem::path& stepsFile = {},
    const std::map<std::string, std::vector<SimulatedParticipant>>& participants = {});

struct SweepRunOptions {
  std::filesystem::path dir;
  int jobs = 1;
  std::optional<TaskRange> range;  ///< none: every task
};

/// What one `sweep run` did with its range.
struct SweepRunSummary {
  int tasks = 0;        ///< in the range
  int alreadyDone = 0;  ///< skipped: finished before (or by another process meanwhile)
  int ran = 0;          ///< run to a result by this process
  int failed = 0;       ///< run by this process and failed (NNNNNN.failed.json)
  int busy = 0;         ///< claimed by another live process, left to it
  double seconds = 0.0;
};

/// Called from the workers, serialised: tasks of the range dealt with so far, and their number.
using SweepProgress = std::function<void(int done, int total)>;

/// Runs the range's unfinished tasks on `jobs` threads: runSweepTask(), or runPowerTask() for
/// a power plan (core/sweep/power_sweep.h). Each task is claimed first (an O_EXCL
/// claim file; a claim left by a dead process of this host is taken over), its result written
/// under a temporary name and renamed into place, and its claim removed: a killed run resumes
/// where it stopped, and processes given the same range share it, each task run once. A task
/// that fails gets NNNNNN.failed.json and is tried again by the next call. Throws SweepError for
/// an unreadable plan or a range outside it, FileError for a file that cannot be written.
SweepRunSummary runSweep(const SweepRunOptions& options, const SweepProgress& progress = {});

}  // namespace acrl
