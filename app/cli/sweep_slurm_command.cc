// acrl-cli sweep slurm: a sweep folder's plan as a Slurm job array (DIR/sweep.sbatch), and
// with --submit its submission through sbatch (docs/design.md, "Running on a cluster").
#include <QCoreApplication>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/batch/batch_summary.h"
#include "core/io/text_file.h"
#include "core/sweep/slurm_script.h"
#include "core/sweep/sweep_grid.h"
#include "core/sweep/sweep_plan.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

// Exit codes of `acrl-cli sweep slurm` beyond the shared ones (0 ok, 1 file error, 2 usage).
enum SlurmExitCode { kExitNoSbatch = 3, kExitRefused = 4 };

const Subcommand& slurmSubcommand() {
  static const Subcommand command{
      "sweep slurm",
      "acrl-cli sweep slurm DIR --chunk K [options]",
      "Writes DIR/sweep.sbatch: the sweep planned in DIR (acrl-cli sweep plan) as a Slurm\n"
      "job array, each array task running `acrl-cli sweep run DIR --tasks FIRST-LAST` for\n"
      "K tasks of the plan, with this acrl-cli (its absolute path: the compute nodes must\n"
      "see it and DIR at the same paths). Logs go to DIR/slurm/JOB_ARRAYTASK.out. With\n"
      "--submit it runs `sbatch --parsable DIR/sweep.sbatch` and prints the job id.\n"
      "A finished task is skipped by sweep run, so submitting again reruns only what\n"
      "failed or is missing (acrl-cli sweep status DIR counts them).",
      {
          "--chunk K: plan tasks per array task (required)",
          "--partition P: the partition to run in (default: the site's)",
          "--time T: wall-time limit of each array task, as sbatch reads it (\"30:00\")",
          "--mem M: memory of each array task, as sbatch reads it (\"2G\")",
          "--cpus C: cores of each array task, each running a task at a time (default 1)",
          "--submit: submit the job array with sbatch and print its job id",
      },
      "Exit codes:\n"
      "  0  written (and submitted)\n"
      "  1  DIR/sweep.sbatch could not be written\n"
      "  2  usage error, or no readable plan in DIR\n"
      "  3  --submit: sbatch is not on PATH\n"
      "  4  --submit: sbatch refused the job (its message is shown)",
      true};
  return command;
}

struct SlurmCommandOptions {
  fs::path dir;
  SlurmOptions slurm;
  bool submit = false;
};

SlurmCommandOptions parseSlurmOptions(const Arguments& a) {
  SlurmCommandOptions o;
  if (a.positional().size() != 1) throw UsageError("name one sweep folder");
  if (!a.has("chunk")) throw UsageError("--chunk is required");
  // absolute, as the array tasks run elsewhere; symbolic links resolved
  o.dir = fs::weakly_canonical(fs::absolute(a.positional().front()));
  if (!o.dir.has_filename()) o.dir = o.dir.parent_path();
  o.slurm.chunk = static_cast<int>(a.integer("chunk", 1, 1, 100000000));
  o.slurm.partition = a.value("partition");
  o.slurm.time = a.value("time");
  o.slurm.mem = a.value("mem");
  o.slurm.cpus = static_cast<int>(a.integer("cpus", 0, 1, 4096));
  o.submit = a.has("submit");
  return o;
}

// The running acrl-cli, absolute: what the array tasks run.
fs::path thisExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw FileError("cannot find this program's path (/proc/self/exe): " + ec.message());
  return self;
}

// sbatch --parsable SCRIPT: prints the job id, or says why not and returns its exit code.
int submit(const fs::path& script) {
  const QString sbatch = QStandardPaths::findExecutable(QStringLiteral("sbatch"));
  if (sbatch.isEmpty()) {
    std::fprintf(stderr,
                 "acrl-cli sweep slurm: sbatch not found: is this a Slurm login node? The "
                 "script is %s\n",
                 script.string().c_str());
    return kExitNoSbatch;
  }
  const auto app = makeQtApplication<QCoreApplication>(false);
  QProcess process;
  process.start(sbatch, {QStringLiteral("--parsable"), QString::fromStdString(script.string())});
  const bool finished = process.waitForFinished(-1);
  const std::string out = process.readAllStandardOutput().trimmed().toStdString();
  const std::string err = process.readAllStandardError().trimmed().toStdString();
  if (!finished || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
    const std::string how = !finished || process.exitStatus() != QProcess::NormalExit
                                ? process.errorString().toStdString()
                                : "exit code " + std::to_string(process.exitCode());
    std::fprintf(stderr, "acrl-cli sweep slurm: sbatch refused %s (%s)%s%s\n",
                 script.string().c_str(), how.c_str(), err.empty() ? "" : ":\n", err.c_str());
    return kExitRefused;
  }
  // --parsable: "JOBID" or "JOBID;CLUSTER"
  const std::string id = out.substr(0, out.find(';'));
  std::printf("%s\n", id.c_str());
  std::fprintf(stderr, "acrl-cli sweep slurm: submitted job %s; logs in %s\n", id.c_str(),
               (script.parent_path() / "slurm").string().c_str());
  return kExitOk;
}

// The job array's text for the plan in o.dir. A plan that cannot be read, or a folder or an
// option sbatch cannot take, is the user's to fix: exit 2, as the other sweep commands.
std::string scriptText(const SlurmCommandOptions& o, int& tasks) {
  try {
    tasks = static_cast<int>(readSweepPlan(o.dir).tasks.size());
    return slurmScript(thisExecutable(), o.dir, tasks, o.slurm);
  } catch (const SweepError& e) {
    throw BatchError(e.what());
  }
}

int writeSlurm(const SlurmCommandOptions& o, SubcommandRun&) {
  int tasks = 0;
  const std::string text = scriptText(o, tasks);
  const fs::path script = o.dir / "sweep.sbatch";
  std::error_code ec;
  fs::create_directories(o.dir / "slurm", ec);  // sbatch does not make the logs' folder
  if (ec) throw FileError("cannot create " + (o.dir / "slurm").string() + ": " + ec.message());
  writeTextFileAtomic(script, text);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::fprintf(stderr, "acrl-cli sweep slurm: %s: %d tasks in %d array tasks of %d\n",
               script.string().c_str(), tasks, slurmArraySize(tasks, o.slurm.chunk), o.slurm.chunk);
  if (!o.submit) {
    std::printf("%s\n", script.string().c_str());
    return kExitOk;
  }
  return submit(script);
}

}  // namespace

int sweepSlurmCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, slurmSubcommand(), parseSlurmOptions, writeSlurm);
}

}  // namespace acrl::cli
