// acrl-cli sweep slurm: a sweep folder's plan as a Slurm job array (DIR/sweep.sbatch), and
// with --submit its submission through sbatch (docs/design.md, "Running on a cluster").
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/slurm_job.h"
#include "app/cli/subcommand.h"

namespace acrl::cli {
namespace {

const Subcommand& slurmSubcommand() {
  static const Subcommand command{
      "sweep slurm",
      "acrl-cli sweep slurm DIR --chunk K [options]",
      "Writes DIR/sweep.sbatch: the sweep planned in DIR (acrl-cli sweep plan, or acrl-cli\n"
      "power --sweep) as a Slurm job array, each array task running `acrl-cli sweep run DIR\n"
      "--tasks FIRST-LAST` for K tasks of the plan, with this acrl-cli (its absolute path: the\n"
      "compute nodes must see it and DIR at the same paths). Logs go to\n"
      "DIR/slurm/JOB_ARRAYTASK.out. With --submit it runs `sbatch --parsable DIR/sweep.sbatch`\n"
      "and prints the job id. A finished task is skipped by sweep run, so submitting again\n"
      "reruns only what failed or is missing (acrl-cli sweep status DIR counts them).",
      slurmOptionHelp(),
      "Exit codes:\n"
      "  0  written (and submitted)\n"
      "  1  DIR/sweep.sbatch could not be written\n"
      "  2  usage error, or no readable plan in DIR\n" +
          slurmExitCodeHelp(),
      true};
  return command;
}

SlurmJob parseSlurmOptions(const Arguments& a) {
  if (a.positional().size() != 1) throw UsageError("name one sweep folder");
  return slurmJobFromOptions(a, a.positional().front());
}

int writeSlurm(const SlurmJob& job, SubcommandRun&) { return writeSlurmJob(job, "sweep slurm"); }

}  // namespace

std::vector<Subcommand> sweepSlurmSubcommands() { return {slurmSubcommand()}; }

int sweepSlurmCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, slurmSubcommand(), parseSlurmOptions, writeSlurm);
}

}  // namespace acrl::cli
