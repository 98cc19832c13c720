// acrl-cli export: a study database as CSV files for pandas and R.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "app/cli/subcommand.h"
#include "core/io/output_folder.h"
#include "core/store/export_folder.h"
#include "core/store/study_database.h"

namespace acrl::cli {
namespace {

const char* const kExitCodesHelp =
    "Exit codes:\n"
    "  0  done\n"
    "  1  the database could not be read, or a file could not be written (DIR is then as\n"
    "     it was)\n"
    "  2  usage error (also: DIR exists, is not empty, and --force was not given)\n"
    "DIR is replaced whole or not at all: the files are written into\n"
    ".DIR.partial-PID beside it and swapped in once complete, with a manifest\n"
    "(.acrl-manifest) of the files written; with --force, the files of DIR that\n"
    "acrl-cli did not write are kept.\n";

const Subcommand& exportSubcommand() {
  static const Subcommand command{
      "export",
      "acrl-cli export --db STUDY.sqlite --out DIR [--study NAME] [--force]",
      "Writes a study database as CSV files into DIR: runs.csv, summary.csv,\n"
      "steps.csv, presses.csv, notes.csv, calibrations.csv, participants.csv,\n"
      "studies.csv, study_parameters.csv, and emg.csv when raw EMG was recorded.\n"
      "The consent store, and with it every participant's name, is never read.\n"
      "README.md, \"Exporting a study\", describes every column.",
      {
          "--db FILE: the study database (an existing file; export never creates one)",
          "--out DIR: output folder; must not exist or be empty unless --force",
          "--study NAME: export this study only; default: every run in the database",
          "--force: replace a non-empty folder (keeping files export did not write)",
      },
      kExitCodesHelp};
  return command;
}

std::int64_t studyNamed(const store::StudyDatabase& db, const std::string& name) {
  std::string known;
  for (const store::StudyRow& s : db.studies()) {
    if (s.name == name) return s.id;
    known += (known.empty() ? "" : ", ") + ("\"" + s.name + "\"");
  }
  throw UsageError(db.path() + " has no study \"" + name + "\"" +
                   (known.empty() ? std::string(" (it holds no studies)") : "; it holds " + known));
}

std::string summaryLine(const store::ExportSummary& s, const std::string& outDir) {
  std::string files;
  for (const std::string& f : s.files) files += (files.empty() ? "" : ", ") + f;
  return std::to_string(s.runs) + " runs (" + std::to_string(s.runsWithSteps) +
         " with steps: " + std::to_string(s.steps) + " steps, " + std::to_string(s.presses) +
         " presses, " + std::to_string(s.emgSamples) + " EMG samples), " +
         std::to_string(s.participants) + " participants, " + std::to_string(s.studies) +
         (s.studies == 1 ? " study" : " studies") + " -> " + outDir + ": " + files;
}

struct ExportOptions {
  std::string db;
  std::string out;
  std::optional<std::string> study;  // none: every study
  bool force = false;
};

ExportOptions parseExportOptions(const Arguments& a) {
  ExportOptions o{a.value("db"), a.value("out"), std::nullopt, a.has("force")};
  if (a.has("study")) o.study = a.value("study");
  if (o.db.empty()) throw UsageError("--db is required and must name a study database");
  if (o.out.empty()) throw UsageError("--out is required and must name a folder");
  return o;
}

int exportStudy(const ExportOptions& o, SubcommandRun& run) {
  ProgressBar& bar = run.startProgress("export");
  // both before the database is opened: StudyDatabase would create a missing file
  store::checkExportDir(o.out, o.force);
  // read-only: a read-only file or medium will do, and an older file is not migrated
  const store::StudyDatabase db(o.db, store::StudyDatabase::OpenFor::kReading);
  const std::int64_t studyId = o.study ? studyNamed(db, *o.study) : 0;
  // the export goes beside DIR and replaces it once whole (an empty DIR needs no --force)
  const store::FolderExport done = store::exportStudyInto(
      db, studyId, o.out, o.force, "acrl-cli export", &run.keptNote, [&bar](double fraction) {
        bar.update(static_cast<int>(std::lround(fraction * 100.0)), 100);
      });
  bar.finish();
  for (const std::string& note : done.leftovers)
    std::fprintf(stderr, "acrl-cli export: %s\n", note.c_str());
  std::printf("acrl-cli export: %s\n", summaryLine(done.summary, o.out).c_str());
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> exportSubcommands() { return {exportSubcommand()}; }

int exportCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, exportSubcommand(), parseExportOptions, exportStudy);
}

}  // namespace acrl::cli
