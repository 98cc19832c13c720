#pragma once

#include <filesystem>
#include <string>

namespace acrl {

/// How `acrl-cli sweep slurm` shapes the job array (docs/design.md, "Running on a cluster").
/// Empty strings and cpus = 0 leave the site's defaults.
struct SlurmOptions {
  int chunk = 1;          ///< plan tasks per array task (--chunk K), >= 1
  std::string partition;  ///< --partition P
  std::string time;       ///< --time T: wall-time limit of each array task, Slurm's syntax
  std::string mem;        ///< --mem M: memory of each array task, Slurm's syntax ("2G")
  int cpus = 0;           ///< --cpus C: cores of each array task, and sweep run's --jobs
};

/// The number of array tasks for `taskCount` plan tasks in chunks of `chunk`: the chunks are
/// tasks 1..K, K+1..2K, ..., the last one shorter.
int slurmArraySize(int taskCount, int chunk);

/// The text of DIR/sweep.sbatch: a bash script with #SBATCH lines for a job array
/// 0..slurmArraySize()-1 (logs in DIR/slurm/%A_%a.out, working folder DIR), whose array task c
/// runs `CLI sweep run DIR --tasks FIRST-LAST --jobs J` for chunk c (FIRST = c x K + 1,
/// LAST = min(FIRST + K - 1, taskCount); J = cpus, or 1). `cli` and `dir` must be absolute.
/// Throws SweepError for chunk < 1, no tasks, a relative path, a folder Slurm's #SBATCH lines
/// cannot name (whitespace, a quote, a backslash or '%'), or an option with whitespace.
std::string slurmScript(const std::filesystem::path& cli, const std::filesystem::path& dir,
                        int taskCount, const SlurmOptions& options);

}  // namespace acrl
