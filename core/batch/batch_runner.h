#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/batch/batch_plan.h"
#include "core/batch/batch_summary.h"
#include "core/study/parameters.h"
#include "core/study/run.h"

namespace acrl {

/// What a batch runs and where it writes.
struct BatchOptions {
  Parameters params;
  std::vector<const Condition*> conditions;
  int runs = 30;           ///< runs per condition
  std::uint64_t seed = 1;  ///< run r uses seed + r
  int jobs = 1;            ///< worker threads
  Shard shard;
  std::filesystem::path outDir;
  bool force = false;      ///< allow an existing outDir
  bool writeSteps = true;  ///< write each run's per-step CSV under runs/
  RunInputs inputs;        ///< streams for the participant conditions, shared by all runs
  /// Members merged into summary.json at the top level (e.g. how a recorded control signal
  /// was calibrated); ignored unless an object.
  JsonValue summaryExtra;
};

/// Called from the worker threads, serialised by the runner: runs finished so far, and total.
using BatchProgress = std::function<void(int done, int total)>;

/// The rows of a finished batch, sorted by condition order then run, and its wall time.
struct BatchResult {
  std::vector<RunRow> rows;
  double seconds = 0.0;
  /// Lines for the user about the output folder: leftovers of an earlier, killed batch that
  /// were cleaned up, and the user's own files that were carried over (OutputFolder).
  std::vector<std::string> notes;
};

/// Runs every task of the plan on `jobs` threads and writes, in outDir:
/// runs/<condition>-seed<N>.csv (one per run), runs.csv, summary.csv, summary.json and
/// parameters.txt. When a condition takes the participant's control signal, summary.json records
/// its source as "control_source". The result does not depend on `jobs`. A run whose agent produces
/// a non-finite value stops there and is listed as diverged (RunRow::status). The folder is
/// replaced whole or not at all (OutputFolder): written beside outDir and swapped in once complete;
/// with force, an existing outDir's files that a batch did not write are kept. Throws BatchError if
/// outDir exists and force is off, RunError for bad parameters or inputs (before any run starts),
/// and FileError if a file cannot be written; outDir is then as it was.
BatchResult runBatch(const BatchOptions& options, const BatchProgress& progress = {});

/// Combines the shard folders of one sweep into `outDir`: their parameters must be identical and
/// no run may appear twice. The per-run CSVs are linked (or copied) into outDir/runs, and the
/// summary is recomputed; "seconds" is the sum of the shards' times. outDir is replaced as
/// runBatch() replaces it. Throws BatchError, and FileError for a file that cannot be written.
BatchResult mergeBatches(const std::vector<std::filesystem::path>& shardDirs,
                         const std::filesystem::path& outDir, bool force);

}  // namespace acrl
