// acrl-cli fit-participant: a participant's twin, estimated from their logged runs, written as a
// one-participant population file (docs/design.md section 4, A twin from data).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/subcommand.h"
#include "core/analysis/participant_fit.h"
#include "core/human/parameter_table.h"
#include "core/human/population.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/output_folder.h"
#include "core/store/study_database.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

const Subcommand& fitSubcommand() {
  static const Subcommand command{
      "fit-participant",
      "acrl-cli fit-participant --db STUDY.sqlite --participant CODE --out FILE "
      "[--name NAME] [--study NAME] [--force]",
      "Estimates a participant's twin from their complete runs: the reaction delay,\n"
      "noise, amplitude, fatigue, spikes and drop-outs of their control from C, the\n"
      "dual-task cost from C+F, and their feedback style (presses per step at rest\n"
      "and while the target moves, press delay, reward leaning, accuracy) from F.\n"
      "Writes it as a population of one (README.md, \"Piloting a study in\n"
      "simulation\"), for demo-study --population FILE. What the runs cannot tell\n"
      "keeps the model's default, and the command says which.",
      {
          "--db FILE: the study database (an existing file; never created or changed)",
          "--participant CODE: the participant's pseudonymous code, e.g. P-7KXR",
          "--out FILE: the population file to write; must not exist unless --force",
          "--name NAME: the population's name; default twin-CODE",
          "--study NAME: the participant's study, when the code is in several",
          "--force: replace FILE",
      },
      "Exit codes:\n"
      "  0  done\n"
      "  1  the database could not be read (or is missing), or FILE could not be written\n"
      "     (FILE is then as it was)\n"
      "  2  usage error; also: FILE exists and --force was not given, the database has\n"
      "     no such participant (or study), or the participant has no complete run of C,\n"
      "     C+F or F to fit from\n"
      "FILE is written whole or not at all: beside it first, then renamed over it.\n"};
  return command;
}

struct FitOptions {
  std::string db;
  std::string participant;
  std::string out;
  std::string name;
  std::string study;
  bool force = false;
};

FitOptions parseFitOptions(const Arguments& a) {
  FitOptions o{a.value("db"),   a.value("participant"), a.value("out"),
               a.value("name"), a.value("study"),       a.has("force")};
  if (o.db.empty()) throw UsageError("--db is required and must name a study database");
  if (o.participant.empty()) throw UsageError("--participant is required (a participant code)");
  if (o.out.empty()) throw UsageError("--out is required and must name the file to write");
  if (o.name.empty()) o.name = "twin-" + o.participant;
  return o;
}

// Refuses, before anything is read, to replace a file unasked or a folder at all.
void checkOutFile(const FitOptions& o) {
  std::error_code ec;
  if (fs::is_directory(o.out, ec))
    throw OutputFolderError(o.out + " is a folder; --out names the population file to write");
  if (fs::exists(o.out, ec) && !o.force)
    throw OutputFolderError(o.out + " already exists; pass --force to replace it");
}

// "C (run 4), C+F (run 5), F (run 6)"
std::string runsLine(const analysis::ParticipantRuns& runs) {
  std::string line;
  const auto add = [&line](const char* label, const std::vector<analysis::LoggedRun>& list) {
    for (const analysis::LoggedRun& r : list)
      line += (line.empty() ? "" : ", ") + std::string(label) + " (run " + std::to_string(r.runId) +
              ")";
  };
  add("C", runs.control);
  add("C+F", runs.dualTask);
  add("F", runs.feedback);
  return line;
}

// One line per parameter: its value, and whether the runs gave it.
void printParameters(const analysis::ParticipantFit& fit) {
  for (const human::HumanParameter& p : human::humanParameters()) {
    const std::string key = std::string(human::parameterGroupName(p.group)) + "." + p.key;
    const bool kept = std::find(fit.kept.begin(), fit.kept.end(), key) != fit.kept.end();
    std::printf("  %-26s %-10.4g %s\n", key.c_str(), p.get(fit.params),
                kept ? "kept (the model's default)" : "estimated");
  }
}

int fitParticipant(const FitOptions& o, SubcommandRun& run) {
  checkOutFile(o);
  // read-only: a read-only file or medium will do, and an older file is not migrated
  const store::StudyDatabase db(o.db, store::StudyDatabase::OpenFor::kReading);
  analysis::ParticipantRuns runs;
  try {
    runs = analysis::loadParticipantRuns(db, o.participant, o.study);
  } catch (const analysis::UnknownParticipantError& e) {
    std::fprintf(stderr, "acrl-cli fit-participant: %s\n", e.what());
    return kExitUsage;
  }
  const analysis::ParticipantFit fit = analysis::fitParticipant(runs);
  if (!fit.control && !fit.dualTaskControl && !fit.feedback && !fit.dualTaskFeedback) {
    std::fprintf(stderr,
                 "acrl-cli fit-participant: %s has no complete run of C, C+F or F with a "
                 "set-point change answered or a press given; nothing to fit\n",
                 o.participant.c_str());
    return kExitUsage;
  }
  human::Population population = human::populationOf(fit.params, o.name);
  population.description = "a twin of participant " + o.participant +
                           ", fitted by acrl-cli fit-participant from " + runsLine(runs);
  run.keptNote = fs::exists(o.out) ? o.out + " is kept as it was" : "nothing was written";
  AtomicFileWriter file(o.out);
  file.write(human::populationJson(population));
  file.commit();
  std::printf("acrl-cli fit-participant: %s from %s -> %s (population \"%s\")\n",
              o.participant.c_str(), runsLine(runs).c_str(), o.out.c_str(), o.name.c_str());
  printParameters(fit);
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> fitParticipantSubcommands() { return {fitSubcommand()}; }

int fitParticipantCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, fitSubcommand(), parseFitOptions, fitParticipant);
}

}  // namespace acrl::cli
