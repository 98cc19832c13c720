#include "app/cli/slurm_job.h"

#include <QCoreApplication>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <cstdio>

#include "app/cli/qt_application.h"
#include "core/batch/batch_summary.h"
#include "core/io/text_file.h"
#include "core/sweep/sweep_grid.h"
#include "core/sweep/sweep_plan.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

// The running acrl-cli, absolute: what the array tasks run.
fs::path thisExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw FileError("cannot find this program's path (/proc/self/exe): " + ec.message());
  return self;
}

// sbatch --parsable SCRIPT: prints the job id, or says why not and returns its exit code.
int submit(const fs::path& script, const std::string& command) {
  const char* who = command.c_str();
  const QString sbatch = QStandardPaths::findExecutable(QStringLiteral("sbatch"));
  if (sbatch.isEmpty()) {
    std::fprintf(stderr,
                 "acrl-cli %s: sbatch not found: is this a Slurm login node? The script is %s\n",
                 who, script.string().c_str());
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
    std::fprintf(stderr, "acrl-cli %s: sbatch refused %s (%s)%s%s\n", who, script.string().c_str(),
                 how.c_str(), err.empty() ? "" : ":\n", err.c_str());
    return kExitRefused;
  }
  // --parsable: "JOBID" or "JOBID;CLUSTER"
  const std::string id = out.substr(0, out.find(';'));
  std::printf("%s\n", id.c_str());
  std::fprintf(stderr, "acrl-cli %s: submitted job %s; logs in %s\n", who, id.c_str(),
               (script.parent_path() / "slurm").string().c_str());
  return kExitOk;
}

// The job array's text for the plan in job.dir. A plan that cannot be read, or a folder or an
// option sbatch cannot take, is the user's to fix: exit 2, as the other sweep commands.
std::string scriptText(const SlurmJob& job, int& tasks) {
  try {
    tasks = static_cast<int>(readSweepPlan(job.dir).tasks.size());
    return slurmScript(thisExecutable(), job.dir, tasks, job.slurm);
  } catch (const SweepError& e) {
    throw BatchError(e.what());
  }
}

}  // namespace

std::vector<std::string> slurmOptionHelp() {
  return {
      "--chunk K: plan tasks per array task (required)",
      "--partition P: the partition to run in (default: the site's)",
      "--time T: wall-time limit of each array task, as sbatch reads it (\"30:00\")",
      "--mem M: memory of each array task, as sbatch reads it (\"2G\")",
      "--cpus C: cores of each array task, each running a task at a time (default 1)",
      "--submit: submit the job array with sbatch and print its job id",
  };
}

std::string slurmExitCodeHelp() {
  return "  3  --submit: sbatch is not on PATH\n"
         "  4  --submit: sbatch refused the job (its message is shown)";
}

SlurmJob slurmJobFromOptions(const Arguments& a, const fs::path& dir) {
  SlurmJob job;
  if (!a.has("chunk")) throw UsageError("--chunk is required");
  job.dir = fs::weakly_canonical(fs::absolute(dir));
  if (!job.dir.has_filename()) job.dir = job.dir.parent_path();
  job.slurm.chunk = static_cast<int>(a.integer("chunk", 1, 1, 100000000));
  job.slurm.partition = a.value("partition");
  job.slurm.time = a.value("time");
  job.slurm.mem = a.value("mem");
  job.slurm.cpus = static_cast<int>(a.integer("cpus", 0, 1, 4096));
  job.submit = a.has("submit");
  return job;
}

int writeSlurmJob(const SlurmJob& job, const std::string& command) {
  int tasks = 0;
  const std::string text = scriptText(job, tasks);
  const fs::path script = job.dir / "sweep.sbatch";
  std::error_code ec;
  fs::create_directories(job.dir / "slurm", ec);  // sbatch does not make the logs' folder
  if (ec) throw FileError("cannot create " + (job.dir / "slurm").string() + ": " + ec.message());
  writeTextFileAtomic(script, text);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::fprintf(stderr, "acrl-cli %s: %s: %d tasks in %d array tasks of %d\n", command.c_str(),
               script.string().c_str(), tasks, slurmArraySize(tasks, job.slurm.chunk),
               job.slurm.chunk);
  if (!job.submit) {
    std::printf("%s\n", script.string().c_str());
    return kExitOk;
  }
  return submit(script, command);
}

}  // namespace acrl::cli
