// A real sweep through a one-node Slurm cluster (tests/cluster/start_local_slurm.sh, brought up
// in a temporary folder for this suite and stopped at its end): sweep slurm --submit, wait,
// sweep collect, and the same runs.csv as a local sweep run of the same plan. With CI set, a
// cluster that cannot be brought up fails the suite; otherwise it is skipped with the reason.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/io/text_file.h"
#include "tests/cluster/cli_process.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;
using test::shellQuoted;

const std::string kScripts = ACRL_SOURCE_DIR "/tests/cluster/";

bool runningOnCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0';
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// `csv` without its column `name` (the run's wall time, "seconds", differs between any two
// sweeps of a plan); unchanged if it has none. Fields hold no commas (numbers and codes).
std::string withoutColumn(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, out;
  int column = -1;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (header)
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == name || fields[i] == name + "\r") column = static_cast<int>(i);
    if (column >= 0 && column < static_cast<int>(fields.size()))
      fields.erase(fields.begin() + column);
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
    out += "\n";
  }
  return out;
}

int occurrences(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The cluster, for the whole suite.
class LocalSlurm : public ::testing::Environment {
 public:
  void SetUp() override {
    fs::create_directory(m_dir.path() / "cap");
    if (::geteuid() != 0) {
      unavailable = "not root (the one-node cluster runs its daemons as SlurmUser=root)";
      return;
    }
    const test::ProcessResult r =
        test::runShell(shellQuoted(kScripts + "start_local_slurm.sh") + " " +
                           shellQuoted(clusterDir().string()) + " 30",
                       m_dir.path() / "cap");
    m_started = true;
    const std::string prefix = "export SLURM_CONF=";
    if (r.code != 0 || r.out.rfind(prefix, 0) != 0) {
      unavailable = "start_local_slurm.sh failed (exit " + std::to_string(r.code) + "):\n" + r.err;
      return;
    }
    conf = r.out.substr(prefix.size());
    while (!conf.empty() && (conf.back() == '\n' || conf.back() == '\r')) conf.pop_back();
    ::setenv("SLURM_CONF", conf.c_str(), 1);  // for sbatch and scontrol, run from this process
  }
  void TearDown() override {
    if (!m_started) return;
    test::runShell(
        shellQuoted(kScripts + "stop_local_slurm.sh") + " " + shellQuoted(clusterDir().string()),
        m_dir.path() / "cap");
  }
  fs::path clusterDir() const { return m_dir.path() / "cluster"; }

  std::string unavailable;
  std::string conf;

 private:
  test::TempDir m_dir{"acrl-local-slurm"};
  bool m_started = false;
};

LocalSlurm* const g_cluster =
    static_cast<LocalSlurm*>(::testing::AddGlobalTestEnvironment(new LocalSlurm));

class SweepOnSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!g_cluster->unavailable.empty()) {
      // on CI a skip would leave the Slurm path untested under a green run
      if (runningOnCi())
        FAIL() << "CI is set, so the one-node Slurm cluster must come up, but: "
               << g_cluster->unavailable << "\n./dev.sh installs slurm-wlm and munge.";
      GTEST_SKIP() << g_cluster->unavailable << " (with CI set, this fails)";
    }
    fs::create_directory(m_dir.path() / "cap");
  }
  test::ProcessResult cli(const std::string& args) {
    return test::runCli(args, m_dir.path() / "cap");
  }
  test::ProcessResult shell(const std::string& command) {
    return test::runShell(command, m_dir.path() / "cap");
  }
  // 2 thresholds x simC,simCF x 5 seeds, short runs: 20 tasks
  void plan(const fs::path& dir) {
    const test::ProcessResult r =
        cli("sweep plan --grid thresholdRad=0.05,0.1 --conditions simC,simCF --runs 5 --seed 3 "
            "--set steps=600 --set maeTailSteps=200 --out " +
            shellQuoted(dir.string()));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // The states of the job's array tasks, until none is pending or running (or `timeout`).
  std::string waitForJob(const std::string& id, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto active = [](const std::string& text) {
      for (const char* state : {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED"})
        if (text.find(std::string("JobState=") + state) != std::string::npos) return true;
      return false;
    };
    std::string states;
    while (std::chrono::steady_clock::now() < deadline) {
      const test::ProcessResult r = shell("scontrol -o show job " + shellQuoted(id));
      states = r.out + r.err;
      if (r.code == 0 && !active(states)) return states;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    ADD_FAILURE() << "job " << id << " still running after " << timeout.count() << " s:\n"
                  << states;
    return states;
  }
  // The job id sbatch --parsable printed ("123\n"), or "" for anything else.
  static std::string jobId(const std::string& out) {
    if (out.size() < 2 || out.back() != '\n') return {};
    const std::string id = out.substr(0, out.size() - 1);
    for (const char c : id)
      if (c < '0' || c > '9') return {};
    return id;
  }
  std::string logs(const fs::path& dir) {
    std::string text;
    for (const auto& entry : fs::directory_iterator(dir / "slurm"))
      text += "--- " + entry.path().string() + "\n" + readTextFile(entry.path());
    return text;
  }

  test::TempDir m_dir{"acrl-sweep-on-slurm"};
};

TEST_F(SweepOnSlurm, GivesTheRunsOfALocalSweepOfThePlan) {
  const fs::path remote = m_dir.path() / "slurm-sweep";
  const fs::path local = m_dir.path() / "local-sweep";
  plan(remote);
  plan(local);

  const test::ProcessResult submitted =
      cli("sweep slurm " + shellQuoted(remote.string()) + " --chunk 4 --submit");
  ASSERT_EQ(submitted.code, 0) << submitted.err;
  std::string id = jobId(submitted.out);
  ASSERT_FALSE(id.empty()) << submitted.out;
  const std::string states = waitForJob(id, std::chrono::seconds(45));
  // 20 tasks in chunks of 4: array tasks 0..4, each completed
  EXPECT_EQ(occurrences(states, "JobState=COMPLETED"), 5) << states << logs(remote);
  EXPECT_TRUE(fs::exists(remote / "slurm" / (id + "_4.out"))) << logs(remote);

  const test::ProcessResult status = cli("sweep status " + shellQuoted(remote.string()));
  EXPECT_EQ(status.code, 0) << status.err << logs(remote);
  const test::ProcessResult collected = cli("sweep collect " + shellQuoted(remote.string()));
  ASSERT_EQ(collected.code, 0) << collected.err << logs(remote);

  ASSERT_EQ(cli("sweep run " + shellQuoted(local.string()) + " --jobs 2").code, 0);
  ASSERT_EQ(cli("sweep collect " + shellQuoted(local.string())).code, 0);
  const std::string runs = withoutColumn(readTextFile(remote / "results" / "runs.csv"), "seconds");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 21);  // a header and 20 runs
  EXPECT_TRUE(contains(runs.substr(0, runs.find('\n')), ",mae_rad,")) << runs;
  EXPECT_EQ(runs, withoutColumn(readTextFile(local / "results" / "runs.csv"), "seconds"));

  // a task lost (its result removed): status says so, and submitting again runs it alone
  ASSERT_TRUE(fs::remove(remote / "tasks" / "000007.json"));
  const test::ProcessResult missing = cli("sweep status " + shellQuoted(remote.string()));
  EXPECT_EQ(missing.code, 8);
  EXPECT_TRUE(contains(missing.out, "19 done, 0 failed, 0 running, 1 missing")) << missing.out;
  const test::ProcessResult again =
      cli("sweep slurm " + shellQuoted(remote.string()) + " --chunk 4 --submit");
  ASSERT_EQ(again.code, 0) << again.err;
  id = jobId(again.out);
  ASSERT_FALSE(id.empty()) << again.out;
  waitForJob(id, std::chrono::seconds(30));
  EXPECT_EQ(cli("sweep status " + shellQuoted(remote.string())).code, 0) << logs(remote);
  ASSERT_EQ(cli("sweep collect --force " + shellQuoted(remote.string())).code, 0);
  EXPECT_EQ(withoutColumn(readTextFile(remote / "results" / "runs.csv"), "seconds"), runs);
}

TEST_F(SweepOnSlurm, GivesTheMessageOfAClusterThatRefusesTheJob) {
  const fs::path dir = m_dir.path() / "refused";
  plan(dir);
  const test::ProcessResult r =
      cli("sweep slurm " + shellQuoted(dir.string()) + " --chunk 4 --partition nosuch --submit");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(contains(r.err, "sbatch refused")) << r.err;
  EXPECT_TRUE(contains(r.err, "exit code 1")) << r.err;
  EXPECT_TRUE(contains(r.err, "invalid partition")) << r.err;  // sbatch's own words
}

// acrl-cli power --slurm --submit: the power analysis as a job array, collected into the
// files a run in one process writes with the same seed
TEST_F(SweepOnSlurm, RunsAPowerAnalysisAsARunHereDoes) {
  const fs::path remote = m_dir.path() / "power-slurm";
  const fs::path here = m_dir.path() / "power-here";
  const std::string design = "power --participants 4,6 --replications 3 --steps 300 --seed 4 ";
  ASSERT_EQ(cli(design + "--out " + shellQuoted(here.string())).code, 0);
  const test::ProcessResult submitted =
      cli(design + "--slurm --chunk 2 --submit --out " + shellQuoted(remote.string()));
  ASSERT_EQ(submitted.code, 0) << submitted.err;
  const std::string id = jobId(submitted.out);
  ASSERT_FALSE(id.empty()) << submitted.out;
  const std::string states = waitForJob(id, std::chrono::seconds(45));
  EXPECT_EQ(occurrences(states, "JobState=COMPLETED"), 3) << states << logs(remote);
  ASSERT_EQ(cli("sweep collect " + shellQuoted(remote.string())).code, 0) << logs(remote);
  for (const char* file : {"power.csv", "replications.csv", "settings.txt"})
    EXPECT_EQ(readTextFile(remote / "results" / file), readTextFile(here / file)) << file;
}

}  // namespace
}  // namespace acrl
