// acrl-cli sweep slurm without a cluster: the script it writes, and --submit when sbatch is
// missing from PATH or refuses the job (a stand-in sbatch).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/io/text_file.h"
#include "tests/cluster/cli_process.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;
using test::shellQuoted;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class SweepSlurmCli : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directory(m_dir.path() / "cap");
    // 2 points x 2 conditions x 3 seeds: tasks 1..12
    const test::ProcessResult plan =
        cli("sweep plan --grid thresholdRad=0.05,0.1 --conditions simC,simCF --runs 3 --seed 1 "
            "--set steps=300 --set maeTailSteps=100 --out " +
            shellQuoted(sweep().string()));
    ASSERT_EQ(plan.code, 0) << plan.err;
  }
  test::ProcessResult cli(const std::string& args, const std::string& env = "") {
    return test::runCli(args, m_dir.path() / "cap", env);
  }
  fs::path sweep() const { return m_dir.path() / "sweep"; }
  // A stand-in sbatch with the shell `script`, in a folder of its own; the PATH that puts it first.
  std::string fakeSbatch(const std::string& script) {
    const fs::path bin = m_dir.path() / "bin";
    fs::create_directory(bin);
    writeTextFileAtomic(bin / "sbatch", "#!/bin/sh\n" + script);
    fs::permissions(bin / "sbatch", fs::perms::owner_all);
    return "PATH=" + shellQuoted(bin.string()) + ":\"$PATH\"";
  }
  std::string slurmArgs(const std::string& extra = "") const {
    return "sweep slurm " + shellQuoted(sweep().string()) + " --chunk 5" +
           (extra.empty() ? "" : " " + extra);
  }

  test::TempDir m_dir{"acrl-sweep-slurm"};
};

TEST_F(SweepSlurmCli, WritesTheJobArrayOfThePlanRunByThisProgram) {
  const test::ProcessResult r = cli(slurmArgs("--partition short --time 10:00 --cpus 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path script = sweep() / "sweep.sbatch";
  EXPECT_EQ(r.out, script.string() + "\n");
  const std::string text = readTextFile(script);
  EXPECT_TRUE(contains(text, "#SBATCH --array=0-2\n")) << text;  // 12 tasks: 5 + 5 + 2
  EXPECT_TRUE(contains(text, "#SBATCH --partition=short\n"));
  EXPECT_TRUE(contains(text, "#SBATCH --time=10:00\n"));
  EXPECT_TRUE(contains(text, "#SBATCH --cpus-per-task=2\n"));
  const fs::path self = fs::canonical(ACRL_CLI_PATH);
  EXPECT_TRUE(contains(text, shellQuoted(self.string()) + " sweep run " +
                                 shellQuoted(fs::canonical(sweep()).string())))
      << text;
  EXPECT_TRUE(fs::is_directory(sweep() / "slurm"));  // sbatch does not create the logs' folder
}

TEST_F(SweepSlurmCli, NeedsAPlanAndAChunk) {
  EXPECT_EQ(cli("sweep slurm " + shellQuoted(sweep().string())).code, 2);
  const test::ProcessResult r =
      cli("sweep slurm " + shellQuoted((m_dir.path() / "none").string()) + " --chunk 4");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(m_dir.path() / "none" / "sweep.sbatch"));
}

TEST_F(SweepSlurmCli, SaysSoWhenSbatchIsNotOnPath) {
  const test::ProcessResult r = cli(slurmArgs("--submit"), "PATH=/nonexistent");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "sbatch not found: is this a Slurm login node? The script is " +
                                  (sweep() / "sweep.sbatch").string()))
      << r.err;
  EXPECT_TRUE(fs::exists(sweep() / "sweep.sbatch"));
  EXPECT_EQ(r.out, "");
}

TEST_F(SweepSlurmCli, GivesTheMessageOfAnSbatchThatRefuses) {
  const test::ProcessResult r =
      cli(slurmArgs("--submit"),
          fakeSbatch("echo 'sbatch: error: Batch job submission failed: Invalid account or "
                     "account/partition combination specified' >&2\nexit 1\n"));
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(contains(r.err, "sbatch refused")) << r.err;
  EXPECT_TRUE(contains(r.err, "exit code 1")) << r.err;
  EXPECT_TRUE(contains(r.err, "Invalid account or account/partition combination")) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(SweepSlurmCli, PrintsTheJobIdThatSbatchGives) {
  // --parsable prints "JOBID;CLUSTER" on a multi-cluster site; the arguments are kept to check
  const test::ProcessResult r =
      cli(slurmArgs("--submit"),
          fakeSbatch("echo \"$@\" >\"$(dirname \"$0\")/args\"\necho '4242;cluster1'\n"));
  const fs::path bin = m_dir.path() / "bin";
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "4242\n");
  EXPECT_EQ(readTextFile(bin / "args"),
            "--parsable " + fs::canonical(sweep()).string() + "/sweep.sbatch\n");
}

}  // namespace
}  // namespace acrl
