#pragma once

#include <string>
#include <vector>

#include "app/cli/subcommand.h"

namespace acrl::cli {

/// `acrl-cli batch ...`: headless sweeps of conditions and seeds. Returns the exit code.
int batchCommand(const std::vector<std::string>& args);
/// `acrl-cli merge ...`: combines the shard folders of one sweep. Returns the exit code.
int mergeCommand(const std::vector<std::string>& args);
/// `acrl-cli render ...`: a PNG of the arm view. Returns the exit code.
int renderCommand(const std::vector<std::string>& args);
/// `acrl-cli emg ...`: a recording through the EMG pipeline, one control value per step.
int emgCommand(const std::vector<std::string>& args);
/// `acrl-cli myo scan|record ...`: piloting and recording with the Myo armband.
int myoCommand(const std::vector<std::string>& args);
/// `acrl-cli demo-study ...`: a study database of simulated participants, for the review and
/// report.
int demoStudyCommand(const std::vector<std::string>& args);
/// `acrl-cli report ...`: the paper's figures, tables and tests of a study or a batch folder.
int reportCommand(const std::vector<std::string>& args);
/// `acrl-cli export ...`: a study database as CSV files. Returns the exit code.
int exportCommand(const std::vector<std::string>& args);
/// `acrl-cli fit-participant ...`: a participant's twin from their logged runs, as a population
/// file. Returns the exit code.
int fitParticipantCommand(const std::vector<std::string>& args);
/// `acrl-cli power ...`: a study's power by simulation, as power.csv and a power curve.
int powerCommand(const std::vector<std::string>& args);

/// `acrl-cli sweep plan|run|status|collect ...`: parameter sweeps over a grid of settings.
int sweepCommand(const std::vector<std::string>& args);
/// `acrl-cli sweep slurm ...`: a sweep as a Slurm job array, submitted with --submit.
int sweepSlurmCommand(const std::vector<std::string>& args);

/// `acrl-cli reference ...`: the command-line reference (docs/cli.md, the man pages, the bash
/// completion) from the definitions --help shows.
int referenceCommand(const std::vector<std::string>& args);

// The definitions --help shows, read without running a command: the command's Subcommand, or
// one per verb in the order of Command::verbs. Each stays in its command's file.
std::vector<Subcommand> batchSubcommands();
std::vector<Subcommand> sweepSubcommands();
std::vector<Subcommand> sweepSlurmSubcommands();  ///< "sweep slurm", the last of sweep's
std::vector<Subcommand> mergeSubcommands();
std::vector<Subcommand> renderSubcommands();
std::vector<Subcommand> emgSubcommands();
std::vector<Subcommand> myoSubcommands();
std::vector<Subcommand> reportSubcommands();
std::vector<Subcommand> exportSubcommands();
std::vector<Subcommand> demoStudySubcommands();
std::vector<Subcommand> fitParticipantSubcommands();
std::vector<Subcommand> powerSubcommands();
std::vector<Subcommand> referenceSubcommands();

/// One command of acrl-cli, as `acrl-cli --help` lists it.
struct Command {
  std::string name;                ///< the word after acrl-cli
  std::string summary;             ///< its line in the usage
  std::vector<std::string> verbs;  ///< a second word it needs ("myo scan"); empty: none
  int (*run)(const std::vector<std::string>& args);
  /// What its --help shows: one Subcommand, or one per verb, in the order of `verbs`.
  std::vector<Subcommand> (*subcommands)();
};

/// Every command, in the usage's order; each runs through runSubcommand() (subcommand.h).
const std::vector<Command>& commands();

}  // namespace acrl::cli
