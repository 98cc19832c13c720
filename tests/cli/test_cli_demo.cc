// acrl-cli demo-study: the demo study it writes, its populations of simulated participants
// (paper2017 showing the paper's findings), and that it never replaces a file unasked.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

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

TEST(CliDemoStudy, RecordsThePopulationInTheRunsSources) {
  const test::TempDir dir("cli-demo-population");
  const fs::path db = dir.path() / "demo.sqlite";
  ASSERT_EQ(run("--db '" + db.string() + "' --participants 1 --seeds 0 --steps 1000", dir.path()),
            0)
      << readTextFile(dir.path() / "err.txt");
  const fs::path even = dir.path() / "even.sqlite";
  ASSERT_EQ(run("--db '" + even.string() + "' --population even --participants 1 --seeds 0 " +
                    "--steps 1000",
                dir.path()),
            0)
      << readTextFile(dir.path() / "err.txt");
  for (const auto& [file, population] : {std::pair{db, std::string("paper2017")},  // default
                                         std::pair{even, std::string("even")}}) {
    store::StudyDatabase study(file.string());
    ASSERT_EQ(study.runs().size(), 3u);
    for (const store::RunRow& r : study.runs()) {
      const std::string participant = "simulated participant (" + population + ")";
      const std::string trainer = "simulated trainer (" + population + ")";
      EXPECT_EQ(r.info.emgSource, r.info.condition == "F" ? "simulated" : participant);
      EXPECT_EQ(r.info.feedbackSource, r.info.condition == "C" ? "none" : trainer);
    }
  }
}

TEST(CliDemoStudy, APopulationFileIsReadAndAMalformedOneRefused) {
  const test::TempDir dir("cli-demo-population-file");
  const fs::path file = dir.path() / "lab.json";
  { std::ofstream(file) << "{\"name\": \"lab\",\n \"feedbackStyles\": [{\"name\": \"all\"}]}\n"; }
  const fs::path db = dir.path() / "lab.sqlite";
  ASSERT_EQ(run("--db '" + db.string() + "' --population '" + file.string() +
                    "' --participants 1 --seeds 0 --steps 1000",
                dir.path()),
            0)
      << readTextFile(dir.path() / "err.txt");
  EXPECT_EQ(store::StudyDatabase(db.string()).runs()[0].info.feedbackSource.rfind("simulated", 0),
            0u);
  { std::ofstream(file) << "{\"name\": \"lab\",\n \"control\": {\"amplitude\": 2}}\n"; }
  const fs::path refused = dir.path() / "refused.sqlite";
  EXPECT_EQ(run("--db '" + refused.string() + "' --population '" + file.string() + "'", dir.path()),
            2);
  const std::string err = readTextFile(dir.path() / "err.txt");
  EXPECT_NE(err.find(file.string() + " line 2, column 27: control.amplitude"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(refused));
  EXPECT_EQ(run("--db '" + refused.string() + "' --population paper2018", dir.path()), 2);
}

// The paper's qualitative findings (docs/design.md section 3.8, The human model) in a
// full-length demo study of 13 participants of paper2017, read from the steps the database
// holds.
struct RunMeasures {
  double emgError = 0;  // mean |emg - ideal EMG|
  double delay = 0;     // median steps from a set-point change to the EMG crossing 0.4
  int presses = 0;
};

RunMeasures measure(const std::vector<StepRecord>& steps) {
  RunMeasures m;
  std::vector<int> delays;
  for (std::size_t t = 0; t < steps.size(); ++t) {
    m.emgError += std::fabs(steps[t].emg - steps[t].idealEmg) / steps.size();
    m.presses += steps[t].pressCount;
    if (t == 0 || steps[t].idealEmg == steps[t - 1].idealEmg) continue;
    const bool up = steps[t].idealEmg > steps[t - 1].idealEmg;
    // the first of three steps in a row past 0.4, so that one spike does not count
    for (std::size_t s = t; s + 3 < steps.size() && s < t + 150; ++s) {
      bool crossed = true;
      for (std::size_t j = s; j < s + 3; ++j) crossed = crossed && (steps[j].emg > 0.4) == up;
      if (crossed) {
        delays.push_back(static_cast<int>(s - t));
        break;
      }
    }
  }
  std::sort(delays.begin(), delays.end());
  m.delay = delays.empty() ? -1 : delays[delays.size() / 2];
  return m;
}

TEST(CliDemoStudy, Paper2017ShowsThePapersFindings) {
  const test::TempDir dir("cli-demo-paper2017");
  const fs::path db = dir.path() / "paper.sqlite";
  ASSERT_EQ(run("--db '" + db.string() + "' --population paper2017 --participants 13 --seeds 0",
                dir.path()),
            0)
      << readTextFile(dir.path() / "err.txt");
  store::StudyDatabase study(db.string());
  std::map<std::int64_t, std::map<std::string, RunMeasures>> byParticipant;
  int movingPresses = 0, restPresses = 0, movingSteps = 0, restSteps = 0;
  for (const store::RunRow& r : study.runs()) {
    const std::vector<StepRecord> steps = study.steps(r.id);
    ASSERT_EQ(steps.size(), 10400u);
    byParticipant[r.info.participantId][r.info.condition] = measure(steps);
    if (r.info.condition == "C") continue;
    for (std::size_t t = 1; t < steps.size(); ++t) {
      const bool moving = steps[t].targetRad != steps[t - 1].targetRad;
      (moving ? movingPresses : restPresses) += steps[t].pressCount;
      ++(moving ? movingSteps : restSteps);
    }
  }
  ASSERT_EQ(byParticipant.size(), 13u);
  std::vector<double> delaysInC;
  int under400 = 0, over400 = 0, sparserInCF = 0, noisierInCF = 0;
  for (auto& [id, runs] : byParticipant) {
    delaysInC.push_back(runs["C"].delay);
    under400 += runs["F"].presses < 400;
    over400 += runs["F"].presses > 400;
    sparserInCF += runs["CF"].presses < runs["F"].presses;
    noisierInCF += runs["CF"].emgError > runs["C"].emgError;
  }
  std::sort(delaysInC.begin(), delaysInC.end());
  // about 20 steps (660 ms) after each change: Fig. 2's grey bands
  EXPECT_GE(delaysInC[6], 15);
  EXPECT_LE(delaysInC[6], 25);
  // Fig. 6: two styles, under and over 400 presses per run
  EXPECT_GE(under400, 2);
  EXPECT_GE(over400, 2);
  // more feedback in F than in C+F, and noisier control in C+F than in C, for most
  EXPECT_GE(sparserInCF, 9);
  EXPECT_GE(noisierInCF, 8);
  // Fig. 3: feedback drops while the target moves
  EXPECT_LT(double(movingPresses) / movingSteps, double(restPresses) / restSteps);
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
