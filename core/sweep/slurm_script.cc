#include "core/sweep/slurm_script.h"

#include <algorithm>
#include <sstream>

#include "core/sweep/sweep_grid.h"

namespace acrl {
namespace {

bool hasWhitespace(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  });
}

// One word for bash: single quotes, a quote inside as '\''.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void checkOption(const std::string& name, const std::string& value) {
  if (hasWhitespace(value) || value.find('"') != std::string::npos ||
      value.find('\'') != std::string::npos)
    throw SweepError("--" + name + " '" + value + "': no spaces or quotes in a Slurm option");
}

// sbatch reads #SBATCH lines word by word and expands % in --output: the folder must be one
// plain word (docs/design.md, "Running on a cluster").
void checkFolder(const std::filesystem::path& dir) {
  const std::string text = dir.string();
  if (!dir.is_absolute()) throw SweepError("the sweep folder must be absolute: " + text);
  if (hasWhitespace(text) || text.find_first_of("\"'\\%") != std::string::npos)
    throw SweepError("Slurm's #SBATCH lines cannot name the folder '" + text +
                     "': move the sweep to a path without spaces, quotes, '\\' or '%'");
}

}  // namespace

int slurmArraySize(int taskCount, int chunk) {
  if (chunk < 1) throw SweepError("--chunk must be 1 or more");
  if (taskCount < 1) throw SweepError("the plan has no tasks");
  return (taskCount + chunk - 1) / chunk;
}

std::string slurmScript(const std::filesystem::path& cli, const std::filesystem::path& dir,
                        int taskCount, const SlurmOptions& options) {
  const int arraySize = slurmArraySize(taskCount, options.chunk);
  if (!cli.is_absolute()) throw SweepError("the acrl-cli path must be absolute: " + cli.string());
  checkFolder(dir);
  checkOption("partition", options.partition);
  checkOption("time", options.time);
  checkOption("mem", options.mem);
  if (options.cpus < 0) throw SweepError("--cpus must be 1 or more");
  const std::string folder = dir.string();
  const int jobs = options.cpus > 0 ? options.cpus : 1;

  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# The sweep in " << folder << " as a Slurm job array, written by acrl-cli sweep slurm\n"
      << "# (docs/design.md, \"Running on a cluster\"): " << taskCount << " tasks in " << arraySize
      << " chunks of " << options.chunk << ", one chunk per array task.\n"
      << "# Submit: sbatch " << folder << "/sweep.sbatch. A finished task is skipped, so\n"
      << "# submitting it again reruns only what failed or is missing.\n"
      << "#SBATCH --job-name=acrl-sweep\n"
      << "#SBATCH --array=0-" << arraySize - 1 << "\n"
      << "#SBATCH --output=" << folder << "/slurm/%A_%a.out\n"
      << "#SBATCH --chdir=" << folder << "\n"
      << "#SBATCH --ntasks=1\n";
  if (options.cpus > 0) out << "#SBATCH --cpus-per-task=" << options.cpus << "\n";
  if (!options.partition.empty()) out << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) out << "#SBATCH --time=" << options.time << "\n";
  if (!options.mem.empty()) out << "#SBATCH --mem=" << options.mem << "\n";
  out << "set -eu\n"
      << "first=$((SLURM_ARRAY_TASK_ID * " << options.chunk << " + 1))\n"
      << "last=$((first + " << options.chunk - 1 << "))\n"
      << "if [ \"$last\" -gt " << taskCount << " ]; then last=" << taskCount << "; fi\n"
      << "exec " << shellQuoted(cli.string()) << " sweep run " << shellQuoted(folder)
      << " --tasks \"$first-$last\" --jobs " << jobs << "\n";
  return out.str();
}

}  // namespace acrl
