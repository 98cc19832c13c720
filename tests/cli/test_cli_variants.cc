// The task variants end to end (docs/design.md section 3.1 and 3.5): trajectory=multi and
// trajectory=fluid, and feedbackBudget, through acrl-cli batch, report and render, a live
// session, and a study's runs. The expected values come from core/task/trajectory.h's
// functions, which tests/task/test_trajectory.cc checks against hand-computed values.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/session/live_metrics.h"
#include "core/session/press_queue.h"
#include "core/session/session_log.h"
#include "core/session/session_runner.h"
#include "core/store/run_results.h"
#include "core/store/study_database.h"
#include "core/study/conditions.h"
#include "core/study/simulated_participant.h"
#include "core/task/trajectory.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string quoted(const std::string& text) { return "'" + text + "'"; }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class Variants : public ::testing::Test {
 protected:
  // Runs `acrl-cli ARGS`; returns the exit status (-1 if it did not exit normally), and keeps
  // stdout in m_out and stderr in m_err.
  int cli(const std::string& args) {
    const fs::path out = m_dir.path() / "stdout.txt", err = m_dir.path() / "stderr.txt";
    const std::string command = quoted(ACRL_CLI_PATH) + " " + args + " >" + quoted(out.string()) +
                                " 2>" + quoted(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    m_out = readTextFile(out);
    m_err = readTextFile(err);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path path(const std::string& name) const { return m_dir.path() / name; }
  std::string arg(const std::string& name) const { return quoted(path(name).string()); }

  test::TempDir m_dir{"acrl-cli-variants"};
  std::string m_out, m_err;
};

// Column `name` of every row of a CSV file, as numbers.
std::vector<double> column(const fs::path& file, const std::string& name) {
  const CsvTable t = readCsvFile(file.string());
  const std::size_t c = t.column(name, file.string());
  std::vector<double> out;
  for (const auto& row : t.rows) out.push_back(parseDouble(row[c]).value());
  return out;
}

double sum(const std::vector<double>& values) {
  double s = 0.0;
  for (double v : values) s += v;
  return s;
}

// The first data row of runs.csv or summary.csv whose `key` column is `value`, by column name.
std::map<std::string, std::string> rowOf(const fs::path& file, const std::string& key,
                                         const std::string& value) {
  const CsvTable t = readCsvFile(file.string());
  for (const auto& row : t.rows)
    if (row[t.column(key, "")] == value) {
      std::map<std::string, std::string> out;
      for (std::size_t i = 0; i < t.header.size(); ++i) out[t.header[i]] = row[i];
      return out;
    }
  ADD_FAILURE() << file << " has no " << key << " " << value;
  return {};
}

TrajectoryConfig trajectoryOf(TrajectoryKind kind, std::vector<double> setPoints = {}) {
  TrajectoryConfig c;
  c.kind = kind;
  if (!setPoints.empty()) c.setPoints = std::move(setPoints);
  return c;
}

// Every step of a per-step CSV against the trajectory: the target the right elbow followed (the
// kinematic arm follows it exactly) and the ideal EMG.
void expectStepsFollow(const fs::path& csv, const TrajectoryConfig& trajectory) {
  const std::vector<double> steps = column(csv, "step");
  const std::vector<double> target = column(csv, "target_rad");
  const std::vector<double> ideal = column(csv, "ideal_emg");
  ASSERT_FALSE(steps.empty()) << csv;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto t = static_cast<std::int64_t>(steps[i]);
    ASSERT_NEAR(target[i], targetAngle(trajectory, t), 1e-12) << csv << " step " << t;
    ASSERT_NEAR(ideal[i], idealEmg(trajectory, t), 1e-12) << csv << " step " << t;
  }
}

TEST_F(Variants, AMultiTrajectoryRunsInABatchIsReportedAndRendered) {
  // four set points, so that a cycle (1600 steps) is not a whole number of half cycles of two
  ASSERT_EQ(cli("batch --conditions simC,simCF --runs 2 --steps 1700 --set maeTailSteps=400 "
                "--set trajectory=multi --set setPoints=0.35,0.8,1.22,0.6 --out " +
                arg("b")),
            0)
      << m_err;
  const std::string params = readTextFile(path("b") / "parameters.txt");
  EXPECT_TRUE(contains(params, "trajectory=multi")) << params;
  EXPECT_TRUE(contains(params, "setPoints=0.35,0.8,1.22,0.6")) << params;
  const TrajectoryConfig multi = trajectoryOf(TrajectoryKind::kMulti, {0.35, 0.8, 1.22, 0.6});
  for (const char* run : {"simC-seed1.csv", "simCF-seed2.csv"})
    expectStepsFollow(path("b") / "runs" / run, multi);
  // the fourth half window holds 0.6 and its ideal EMG (0.6 - 0.35)/(1.22 - 0.35)
  const std::vector<double> target = column(path("b") / "runs" / "simC-seed1.csv", "target_rad");
  const std::vector<double> ideal = column(path("b") / "runs" / "simC-seed1.csv", "ideal_emg");
  EXPECT_DOUBLE_EQ(target[1500], 0.6);
  EXPECT_NEAR(ideal[1500], 0.25 / 0.87, 1e-12);
  EXPECT_DOUBLE_EQ(target[1600], 0.6);  // the second cycle ramps from 0.6 back to 0.35
  EXPECT_DOUBLE_EQ(target[1650], 0.35);

  ASSERT_EQ(cli("report --batch " + arg("b") + " --out " + arg("r")), 0) << m_err;
  EXPECT_EQ(rowOf(path("r") / "conditions_summary.csv", "condition", "simC").at("n"), "2");
  EXPECT_TRUE(fs::is_regular_file(path("r") / "fig3_feedback_timing.png"));

  // a step inside a ramp between two set points
  ASSERT_EQ(cli("render --run " + quoted((path("b") / "runs" / "simC-seed1.csv").string()) +
                " --step 425 --out " + arg("multi.png")),
            0)
      << m_err;
  EXPECT_EQ(readTextFile(path("multi.png")).rfind("\x89PNG", 0), 0u);
}

TEST_F(Variants, AFluidTrajectoryRunsInABatchIsReportedAndRendered) {
  ASSERT_EQ(cli("batch --conditions simC,simCF --runs 2 --steps 1700 --set maeTailSteps=400 "
                "--set trajectory=fluid --out " +
                arg("b")),
            0)
      << m_err;
  EXPECT_TRUE(contains(readTextFile(path("b") / "parameters.txt"), "trajectory=fluid"));
  const TrajectoryConfig fluid = trajectoryOf(TrajectoryKind::kFluid);
  for (const char* run : {"simC-seed1.csv", "simCF-seed2.csv"})
    expectStepsFollow(path("b") / "runs" / run, fluid);
  const std::vector<double> target = column(path("b") / "runs" / "simC-seed1.csv", "target_rad");
  EXPECT_NEAR(target[200], (0.35 + 1.22) / 2, 1e-12);  // a quarter period: half way up
  EXPECT_NEAR(target[1200], 1.22, 1e-12);              // the top of the second period

  ASSERT_EQ(cli("report --batch " + arg("b") + " --out " + arg("r")), 0) << m_err;
  EXPECT_EQ(rowOf(path("r") / "conditions_summary.csv", "condition", "simCF").at("n"), "2");
  ASSERT_EQ(cli("render --run " + quoted((path("b") / "runs" / "simCF-seed2.csv").string()) +
                " --step 1000 --out " + arg("fluid.png")),
            0)
      << m_err;
  EXPECT_EQ(readTextFile(path("fluid.png")).rfind("\x89PNG", 0), 0u);
}

TEST_F(Variants, AFeedbackBudgetCountsExactlyItsPressesAndRefusesTheRest) {
  const std::string sweep = "batch --conditions simCF --runs 1 --steps 1300 --set maeTailSteps=400";
  ASSERT_EQ(cli(sweep + " --set feedbackBudget=50 --out " + arg("budget")), 0) << m_err;
  EXPECT_TRUE(contains(m_out, "refused")) << m_out;
  ASSERT_EQ(cli(sweep + " --out " + arg("free")), 0) << m_err;
  const fs::path budget = path("budget") / "runs" / "simCF-seed1.csv";
  const fs::path free = path("free") / "runs" / "simCF-seed1.csv";

  // the trainer decides to press whatever the arm does, so both runs press as often
  const double pressed = sum(column(free, "press_count"));
  ASSERT_GT(pressed, 80);  // about 0.1 · 1300
  EXPECT_EQ(sum(column(budget, "press_count")), 50);
  EXPECT_EQ(sum(column(budget, "refused_count")), pressed - 50);
  EXPECT_EQ(sum(column(free, "refused_count")), 0);

  // each step's value is recomputed from the presses it counted: +1 a REWARD, -0.5 a PUNISH
  const std::vector<double> value = column(budget, "presses");
  const std::vector<double> rewards = column(budget, "reward_count");
  const std::vector<double> punishments = column(budget, "punish_count");
  const std::vector<double> refused = column(budget, "refused_count");
  const std::vector<double> count = column(budget, "press_count");
  std::size_t firstRefused = refused.size();
  double counted = 0.0;
  for (std::size_t t = 0; t < value.size(); ++t) {
    EXPECT_DOUBLE_EQ(value[t], rewards[t] - 0.5 * punishments[t]) << t;
    EXPECT_EQ(count[t], rewards[t] + punishments[t]) << t;
    counted += count[t];
    if (refused[t] > 0 && firstRefused == refused.size()) firstRefused = t;
    if (refused[t] > 0) {
      EXPECT_EQ(counted, 50) << "a press refused before the budget ran out, step " << t;
    }
  }
  ASSERT_LT(firstRefused, refused.size());
  // up to the first refused press the two runs are the same run, step for step
  const std::vector<double> learnerBudget = column(budget, "learner_rad");
  const std::vector<double> learnerFree = column(free, "learner_rad");
  for (std::size_t t = 0; t <= firstRefused; ++t) ASSERT_EQ(learnerBudget[t], learnerFree[t]) << t;
  EXPECT_NE(learnerBudget.back(), learnerFree.back());

  const auto run = rowOf(path("budget") / "runs.csv", "condition", "simCF");
  EXPECT_EQ(run.at("feedback_count"), "50");
  EXPECT_EQ(parseDouble(run.at("refused_count")).value(), pressed - 50);
  EXPECT_EQ(
      parseDouble(run.at("reward_count")).value() + parseDouble(run.at("punish_count")).value(),
      50);
  const auto summary = rowOf(path("budget") / "summary.csv", "condition", "simCF");
  EXPECT_EQ(parseDouble(summary.at("refused_median")).value(), pressed - 50);

  // 0 is unlimited: the same run as without the key
  ASSERT_EQ(cli(sweep + " --set feedbackBudget=0 --out " + arg("zero")), 0) << m_err;
  EXPECT_EQ(readTextFile(path("zero") / "runs" / "simCF-seed1.csv"), readTextFile(free));
  ASSERT_EQ(cli("report --batch " + arg("budget") + " --out " + arg("r")), 0) << m_err;
  EXPECT_EQ(rowOf(path("r") / "conditions_summary.csv", "condition", "simCF").at("n"), "1");
}

// ---- a live session and a study ----

// A session of `params` in `condition`, stepped to its end at the parameters' period.
std::vector<StepRecord> liveSession(const Parameters& params, const char* condition) {
  PressQueue presses;
  SessionLog log(params.steps);
  const int reader = log.addReader();
  SessionRunner runner(params, *findCondition(condition), 5, nullptr, presses, log);
  runner.start();
  EXPECT_TRUE(runner.waitUntilDone(20s));
  EXPECT_EQ(runner.status().state, SessionState::kFinished) << runner.status().error;
  return log.read(reader).records;
}

// Short windows, so that a short session passes through every part of the trajectory.
Parameters shortWindows(TrajectoryKind kind) {
  Parameters p;
  p.steps = 130;
  p.stepMs = 1;
  p.maeTailSteps = 50;
  p.task.trajectory.kind = kind;
  p.task.trajectory.windowSteps = 40;
  p.task.trajectory.rampSteps = 10;
  return p;
}

// The target at step 45 of shortWindows(kind), half window 2 and k = 5 of the window, by hand.
double targetAt45(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::kMulti:
      return (0.8 + 1.22) / 2;  // half way along the ramp from 0.8 up to 1.22
    case TrajectoryKind::kSetPoints:
      return (0.35 + 1.22) / 2;  // half way down
    case TrajectoryKind::kFluid:
      break;
  }
  return 0.35 + 0.87 * (1 - std::sqrt(2.0) / 2) / 2;  // (1 - cos(2 pi 5/40))/2 of the way up
}

TEST(VariantSessions, ALiveSessionFollowsEachTrajectory) {
  for (TrajectoryKind kind :
       {TrajectoryKind::kSetPoints, TrajectoryKind::kMulti, TrajectoryKind::kFluid}) {
    SCOPED_TRACE(trajectoryKindName(kind));
    const Parameters p = shortWindows(kind);
    const std::vector<StepRecord> records = liveSession(p, "simC");
    ASSERT_EQ(records.size(), 130u);
    for (const StepRecord& r : records) {
      ASSERT_NEAR(r.targetRad, targetAngle(p.task.trajectory, r.step), 1e-12) << r.step;
      ASSERT_EQ(r.idealEmg, idealEmg(p.task.trajectory, r.step)) << r.step;
    }
    EXPECT_NEAR(records[45].targetRad, targetAt45(kind), 1e-12);  // each its own motion
  }
}

TEST(VariantSessions, ALiveSessionKeepsToTheFeedbackBudget) {
  Parameters p = shortWindows(TrajectoryKind::kFluid);
  p.steps = 300;
  p.feedback.budget = 7;
  const std::vector<StepRecord> records = liveSession(p, "simCF");
  ASSERT_EQ(records.size(), 300u);
  LiveMetrics metrics(p.task.trajectory.windowSteps);
  int refused = 0;
  for (const StepRecord& r : records) {
    metrics.add(r);
    refused += r.refusedCount;
  }
  EXPECT_EQ(metrics.feedbackCount(), 7);
  EXPECT_EQ(metrics.rewardCount() + metrics.punishCount(), 7);
  EXPECT_GT(refused, 5);  // the trainer presses about 30 times in 300 steps
  EXPECT_EQ(metrics.refusedCount(), refused);
}

TEST_F(Variants, AStudyRecordsItsVariantWithEveryRunAndIsReported) {
  Parameters p;
  p.steps = 1700;
  p.maeTailSteps = 400;
  p.task.trajectory.kind = TrajectoryKind::kMulti;
  p.feedback.budget = 40;
  const std::string db = path("study.sqlite").string();
  {
    store::StudyDatabase study(db);
    const std::int64_t id = study.createStudy("Variant", 3, p.toJson().dump(), "builtin");
    const std::vector<SimulatedParticipant> people = simulatedParticipants(3);
    for (const SimulatedParticipant& person : people) {
      const store::ParticipantRow who = study.enrolParticipant(id);
      for (int position = 0; position < 3; ++position) {
        store::RunInfo info;
        info.softwareVersion = "test";
        info.arm = p.arm;
        info.emgSource = "simulated participant";
        info.feedbackSource = "simulated trainer";
        info.stepsPlanned = p.steps;
        const std::int64_t run = study.startParticipantRun(who.id, position, info);
        const store::RunRow row = study.run(run);
        store::storeRunResult(
            study, run,
            simulateParticipantRun(runParameters(row.info), *findCondition(row.info.condition),
                                   person, row.info.seed));
      }
      study.setParticipantStatus(who.id, "complete");
    }
    for (const char* code : {"simC", "simCF"})
      for (std::uint64_t seed = 1; seed <= 2; ++seed)
        store::storeSimulatedRun(study, study.study(id), code, seed,
                                 simulateRun(p, *findCondition(code), seed), "test");

    const std::vector<store::RunRow> runs = study.runs(id);
    ASSERT_EQ(runs.size(), 13u);
    const TrajectoryConfig multi = trajectoryOf(TrajectoryKind::kMulti);
    for (const store::RunRow& r : runs) {
      SCOPED_TRACE(r.info.condition);
      const Parameters recorded = runParameters(r.info);
      EXPECT_EQ(recorded.task.trajectory.kind, TrajectoryKind::kMulti);
      EXPECT_EQ(recorded.feedback.budget, 40);
      const std::vector<StepRecord> steps = study.steps(r.id);
      ASSERT_EQ(steps.size(), 1700u);
      int counted = 0;
      for (const StepRecord& s : steps) {
        ASSERT_NEAR(s.targetRad, targetAngle(multi, s.step), 1e-12) << s.step;
        ASSERT_EQ(s.idealEmg, idealEmg(multi, s.step)) << s.step;
        counted += s.pressCount;
      }
      EXPECT_LE(counted, 40);
    }
  }
  ASSERT_EQ(cli("report --db " + quoted(db) + " --out " + arg("r")), 0) << m_err;
  EXPECT_EQ(rowOf(path("r") / "conditions_summary.csv", "condition", "simCF").at("n"), "2");
  const std::string perRun = readTextFile(path("r") / "per_run.csv");
  EXPECT_FALSE(perRun.empty());
}

}  // namespace
}  // namespace acrl
