#pragma once

// A sweep folder's tasks as a Slurm job array: the options `acrl-cli sweep slurm` and
// `acrl-cli power --slurm` share, DIR/sweep.sbatch, and its submission through sbatch
// (docs/design.md, "Running on a cluster").

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "core/sweep/slurm_script.h"

namespace acrl::cli {

/// Exit codes of a Slurm submission beyond the shared ones (0 ok, 1 file error, 2 usage).
enum SlurmExitCode { kExitNoSbatch = 3, kExitRefused = 4 };

/// A job array to write for the sweep folder `dir` (absolute), and whether to submit it.
struct SlurmJob {
  std::filesystem::path dir;
  SlurmOptions slurm;
  bool submit = false;
};

/// The --help lines of --chunk, --partition, --time, --mem, --cpus and --submit.
std::vector<std::string> slurmOptionHelp();
/// The help's exit codes 3 and 4.
std::string slurmExitCodeHelp();

/// Reads those options for the sweep folder `dir` (made absolute, its links resolved, as the
/// array tasks run elsewhere). --chunk is required: UsageError without it.
SlurmJob slurmJobFromOptions(const Arguments& a, const std::filesystem::path& dir);

/// Writes job.dir/sweep.sbatch for the plan in job.dir, running this acrl-cli, and with
/// job.submit runs `sbatch --parsable` on it and prints the job id on stdout (else the
/// script's path). Messages go to stderr as "acrl-cli COMMAND: ...". Returns the exit code:
/// kExitNoSbatch when sbatch is not on PATH, kExitRefused (with sbatch's message) when it
/// refuses the job. Throws BatchError (exit 2) for a plan that cannot be read or a folder
/// Slurm cannot name, FileError for a file that cannot be written.
int writeSlurmJob(const SlurmJob& job, const std::string& command);

}  // namespace acrl::cli
