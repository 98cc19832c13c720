// The job array script of acrl-cli sweep slurm (core/sweep/slurm_script.h): its #SBATCH lines,
// and what each array task runs, by running the script with bash and a stand-in acrl-cli that
// prints its arguments.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/text_file.h"
#include "core/sweep/slurm_script.h"
#include "core/sweep/sweep_grid.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SlurmArraySize, IsTheChunkCountRoundedUp) {
  EXPECT_EQ(slurmArraySize(20, 4), 5);
  EXPECT_EQ(slurmArraySize(21, 4), 6);
  EXPECT_EQ(slurmArraySize(3, 4), 1);
  EXPECT_EQ(slurmArraySize(2000, 1), 2000);
  EXPECT_THROW(slurmArraySize(20, 0), SweepError);
  EXPECT_THROW(slurmArraySize(0, 4), SweepError);
}

TEST(SlurmScript, HasTheArrayTheLogsAndTheOptionsGiven) {
  SlurmOptions o;
  o.chunk = 4;
  o.partition = "short";
  o.time = "0-00:30:00";
  o.mem = "2G";
  o.cpus = 3;
  const std::string text = slurmScript("/opt/acrl/bin/acrl-cli", "/scratch/sweep1", 10, o);
  EXPECT_EQ(text.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_TRUE(contains(text, "\n#SBATCH --array=0-2\n")) << text;  // 4 + 4 + 2
  EXPECT_TRUE(contains(text, "\n#SBATCH --output=/scratch/sweep1/slurm/%A_%a.out\n"));
  EXPECT_TRUE(contains(text, "\n#SBATCH --chdir=/scratch/sweep1\n"));
  EXPECT_TRUE(contains(text, "\n#SBATCH --partition=short\n"));
  EXPECT_TRUE(contains(text, "\n#SBATCH --time=0-00:30:00\n"));
  EXPECT_TRUE(contains(text, "\n#SBATCH --mem=2G\n"));
  EXPECT_TRUE(contains(text, "\n#SBATCH --cpus-per-task=3\n"));
  EXPECT_TRUE(contains(text, "'/opt/acrl/bin/acrl-cli' sweep run '/scratch/sweep1'"));
  EXPECT_TRUE(contains(text, "--jobs 3\n"));
}

TEST(SlurmScript, LeavesTheSiteDefaultsWhenNoOptionIsGiven) {
  SlurmOptions o;
  o.chunk = 5;
  const std::string text = slurmScript("/usr/bin/acrl-cli", "/data/s", 5, o);
  EXPECT_TRUE(contains(text, "\n#SBATCH --array=0-0\n"));
  for (const char* option : {"--partition", "--time", "--mem", "--cpus-per-task"})
    EXPECT_FALSE(contains(text, std::string("#SBATCH ") + option)) << option;
  EXPECT_TRUE(contains(text, "--jobs 1\n"));
}

TEST(SlurmScript, RefusesWhatSbatchCannotRead) {
  SlurmOptions o;
  o.chunk = 2;
  EXPECT_THROW(slurmScript("acrl-cli", "/data/s", 4, o), SweepError);
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "data/s", 4, o), SweepError);
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "/data/my sweep", 4, o), SweepError);
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "/data/100%", 4, o), SweepError);
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "/data/s", 0, o), SweepError);
  o.partition = "a b";
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "/data/s", 4, o), SweepError);
  o.partition.clear();
  o.time = "1:00\n#SBATCH --mem=1T";
  EXPECT_THROW(slurmScript("/bin/acrl-cli", "/data/s", 4, o), SweepError);
}

// Runs the script as array task `index` with bash, the stand-in acrl-cli printing its
// arguments one per line; returns what it printed.
std::string runArrayTask(const fs::path& script, int index, const fs::path& scratch) {
  const fs::path out = scratch / ("task" + std::to_string(index) + ".txt");
  const std::string command = "SLURM_ARRAY_TASK_ID=" + std::to_string(index) + " bash '" +
                              script.string() + "' >'" + out.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  return readTextFile(out);
}

TEST(SlurmScript, EachArrayTaskRunsItsChunkOfThePlan) {
  test::TempDir dir{"acrl-slurm-script"};
  // a path with a quote in it: the script quotes it for bash
  const fs::path cli = dir.path() / "it's acrl-cli";
  writeTextFileAtomic(cli, "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done\n");
  fs::permissions(cli, fs::perms::owner_all);
  SlurmOptions o;
  o.chunk = 4;
  const fs::path script = dir.path() / "sweep.sbatch";
  writeTextFileAtomic(script, slurmScript(cli, "/scratch/sweep1", 10, o));
  const std::string head = "sweep\nrun\n/scratch/sweep1\n--tasks\n";
  // tasks are 1-based: 1-4, 5-8, then the short last chunk 9-10
  EXPECT_EQ(runArrayTask(script, 0, dir.path()), head + "1-4\n--jobs\n1\n");
  EXPECT_EQ(runArrayTask(script, 1, dir.path()), head + "5-8\n--jobs\n1\n");
  EXPECT_EQ(runArrayTask(script, 2, dir.path()), head + "9-10\n--jobs\n1\n");
}

}  // namespace
}  // namespace acrl
