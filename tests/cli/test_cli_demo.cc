// acrl-cli demo-study: the demo study it writes, and that it never replaces a file unasked.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "core/study/randomizer.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& dir) {
  const std::string command = "'" + std::string(ACRL_CLI_PATH) + "' demo-study " + args + " >'" +
                              (dir / "out.txt").string() + "' 2>'" + (dir / "err.txt").string() +
                              "'";
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliDemoStudy, ThreeSimulatedParticipantsThroughTheirOrderAndTheSimulatedConditions) {
  const test::TempDir dir("cli-demo");
  const fs::path db = dir.path() / "demo.sqlite";
  ASSERT_EQ(run("--db '" + db.string() + "' --seeds 2 --steps 1000", dir.path()), 0)
      << readTextFile(dir.path() / "err.txt");
  store::StudyDatabase study(db.string());
  ASSERT_EQ(study.studies().size(), 1u);
  const auto participants = study.participants(study.studies()[0].id);
  ASSERT_EQ(participants.size(), 3u);
  std::map<std::string, int> complete, presses;
  for (const store::RunRow& r : study.runs()) {
    EXPECT_EQ(r.status, store::RunStatus::kComplete) << r.id;
    EXPECT_EQ(r.stepsLogged, 1000) << r.id;
    ++complete[std::string(store::runKindName(r.info.kind)) + ":" + r.info.condition];
    presses[r.info.condition] += static_cast<int>(study.presses(r.id).size());
    if (r.info.kind == store::RunKind::kSession) {
      // each participant's run is the condition their order puts at that position
      for (const store::ParticipantRow& p : participants) {
        if (p.id == r.info.participantId) {
          EXPECT_EQ(r.info.condition, conditionOrders()[p.conditionOrder][r.info.orderPosition]);
        }
      }
    }
  }
  EXPECT_EQ(complete["session:C"], 3);
  EXPECT_EQ(complete["session:CF"], 3);
  EXPECT_EQ(complete["session:F"], 3);
  EXPECT_EQ(complete["simulated:simCF"], 2);
  EXPECT_EQ(complete["simulated:simC"], 2);
  EXPECT_EQ(presses["C"], 0);
  EXPECT_EQ(presses["simC"], 0);
  EXPECT_GT(presses["CF"], 0);
  EXPECT_GT(presses["F"], 0);
  for (const store::ParticipantRow& p : participants) EXPECT_EQ(p.status, "complete");
}

TEST(CliDemoStudy, AnExistingFileIsKeptWithoutForce) {
  const test::TempDir dir("cli-demo-existing");
  const fs::path db = dir.path() / "mine.sqlite";
  { std::ofstream(db) << "my own file\n"; }
  EXPECT_EQ(run("--db '" + db.string() + "' --seeds 1 --steps 1000", dir.path()), 2);
  EXPECT_EQ(readTextFile(db), "my own file\n");
  EXPECT_NE(readTextFile(dir.path() / "err.txt").find("--force"), std::string::npos);
  EXPECT_EQ(run("", dir.path()), 2);
}

}  // namespace
}  // namespace acrl
