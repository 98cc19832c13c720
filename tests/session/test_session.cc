// The live session: presses count once on the next step, pause/resume keeps the step indices
// contiguous, a faulty control source pauses the run, and every reader sees each record once.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/session/press_queue.h"
#include "core/session/session_log.h"
#include "core/session/session_runner.h"
#include "core/signals/control_source.h"
#include "core/study/run.h"

namespace acrl {
namespace {

using namespace std::chrono_literals;

Parameters shortRun(std::int64_t steps) {
  Parameters p;
  p.steps = steps;
  return p;
}

// A live-like control source whose link can be cut from the test thread.
class SwitchableControl final : public ControlSource {
 public:
  double signal(std::int64_t) override { return 0.5; }
  std::string name() const override { return "switchable"; }
  std::optional<std::string> fault() const override {
    if (broken) return std::string("link lost");
    return std::nullopt;
  }
  std::atomic<bool> broken{false};
};

bool waitFor(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 10s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

std::vector<StepRecord> readAll(SessionLog& log, int reader,
                                std::vector<PressEvent>* presses = nullptr) {
  SessionBatch b = log.read(reader);
  if (presses) *presses = b.presses;
  return b.records;
}

TEST(PressQueue, TakeReturnsEachPressOnceStampedWithTheStep) {
  PressQueue queue;
  queue.push(1.0);
  queue.push(-0.5);
  std::vector<PressEvent> applied;
  const Presses first = queue.take(7, applied);
  EXPECT_EQ(first.count, 2);
  EXPECT_DOUBLE_EQ(first.value, 0.5);
  ASSERT_EQ(applied.size(), 2u);
  EXPECT_EQ(applied[0].appliedStep, 7);
  EXPECT_EQ(applied[1].value, -0.5);
  EXPECT_EQ(queue.take(8, applied).count, 0);
  EXPECT_EQ(applied.size(), 2u);
}

TEST(PressQueue, PressTimeIsMeasuredFromTheSessionStart) {
  const auto start = std::chrono::steady_clock::now();
  PressQueue queue(start);
  queue.push(1.0, start + 1500ms);
  std::vector<PressEvent> applied;
  queue.take(0, applied);
  EXPECT_DOUBLE_EQ(applied.at(0).pressTimeS, 1.5);
}

TEST(SessionLog, EveryReaderGetsEachRecordExactlyOnce) {
  SessionLog log(100);
  const int gui = log.addReader();
  const int db = log.addReader();
  std::vector<std::int64_t> seenGui, seenDb;
  for (int t = 0; t < 100; ++t) {
    StepRecord r;
    r.step = t;
    log.append(r, {});
    if (t % 7 == 0)
      for (const auto& rec : log.read(gui).records) seenGui.push_back(rec.step);
    if (t % 13 == 0)
      for (const auto& rec : log.read(db).records) seenDb.push_back(rec.step);
  }
  for (const auto& rec : log.read(gui).records) seenGui.push_back(rec.step);
  for (const auto& rec : log.read(db).records) seenDb.push_back(rec.step);
  ASSERT_EQ(seenGui.size(), 100u);
  ASSERT_EQ(seenDb.size(), 100u);
  for (int t = 0; t < 100; ++t) {
    EXPECT_EQ(seenGui[t], t);
    EXPECT_EQ(seenDb[t], t);
  }
}

TEST(SessionRunner, RunsEveryStepAtTheControlPeriod) {
  PressQueue presses;
  SessionLog log(40);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(40), *findCondition("simC"), 1, nullptr, presses, log);
  const auto t0 = std::chrono::steady_clock::now();
  runner.start();
  ASSERT_TRUE(runner.waitUntilDone(20s));
  const double elapsedS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(runner.status().state, SessionState::kFinished);
  const auto records = readAll(log, reader);
  ASSERT_EQ(records.size(), 40u);
  for (int t = 0; t < 40; ++t) EXPECT_EQ(records[t].step, t);
  // 40 steps of 30 ms: the first at once, the last 39 periods later
  EXPECT_GE(elapsedS, 39 * 0.030);
  EXPECT_EQ(runner.timing().steps, 40);
}

TEST(SessionRunner, APressCountsOnExactlyOneStep) {
  PressQueue presses;
  SessionLog log(200);
  const int reader = log.addReader();
  SwitchableControl control;
  SessionRunner runner(shortRun(200), *findCondition("CF"), 3, &control, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 10; }));
  const std::int64_t before = log.size();
  presses.push(1.0);
  ASSERT_TRUE(waitFor([&] { return log.size() >= before + 5; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));

  std::vector<PressEvent> pressLog;
  const auto records = readAll(log, reader, &pressLog);
  int stepsWithPress = 0;
  std::int64_t pressedStep = -1;
  for (const StepRecord& r : records) {
    if (r.pressCount > 0) {
      ++stepsWithPress;
      pressedStep = r.step;
      EXPECT_EQ(r.pressCount, 1);
      EXPECT_DOUBLE_EQ(r.presses, 1.0);
    }
  }
  EXPECT_EQ(stepsWithPress, 1);
  // the press is applied to one of the next steps after it was made: no later than one step
  // after the step in progress when it was pushed
  EXPECT_GE(pressedStep, before - 1);
  EXPECT_LE(pressedStep, before + 1);
  ASSERT_EQ(pressLog.size(), 1u);
  EXPECT_EQ(pressLog[0].appliedStep, pressedStep);
  EXPECT_FALSE(pressLog[0].simulated);
}

TEST(SessionRunner, PressesDoNotCountInConditionsWithoutFeedback) {
  PressQueue presses;
  SessionLog log(30);
  const int reader = log.addReader();
  SwitchableControl control;
  SessionRunner runner(shortRun(30), *findCondition("C"), 3, &control, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 5; }));
  presses.push(1.0);
  presses.push(-0.5);
  ASSERT_TRUE(runner.waitUntilDone(10s));
  std::vector<PressEvent> pressLog;
  for (const StepRecord& r : readAll(log, reader, &pressLog)) EXPECT_EQ(r.pressCount, 0);
  EXPECT_TRUE(pressLog.empty());
}

TEST(SessionRunner, PauseAndResumeLoseAndRepeatNoStep) {
  PressQueue presses;
  SessionLog log(60);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(60), *findCondition("simCF"), 5, nullptr, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 15; }));
  runner.pause();
  EXPECT_EQ(runner.status().state, SessionState::kPaused);
  std::this_thread::sleep_for(50ms);  // let a step in flight land
  const std::int64_t frozen = log.size();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(log.size(), frozen) << "steps were taken while paused";
  EXPECT_TRUE(runner.resume());
  ASSERT_TRUE(runner.waitUntilDone(20s));
  const auto records = readAll(log, reader);
  ASSERT_EQ(records.size(), 60u);
  for (int t = 0; t < 60; ++t) {
    EXPECT_EQ(records[t].step, t);
    EXPECT_DOUBLE_EQ(records[t].timeS, t * 0.030);  // the environment clock froze too
  }
}

TEST(SessionRunner, ALostSourcePausesWithAReasonAndResumesOnlyWhenBack) {
  PressQueue presses;
  SessionLog log(400);
  SwitchableControl control;
  SessionRunner runner(shortRun(400), *findCondition("C"), 9, &control, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 5; }));
  control.broken = true;
  ASSERT_TRUE(waitFor([&] { return runner.status().state == SessionState::kPaused; }));
  EXPECT_EQ(runner.status().pauseReason, "link lost");
  EXPECT_FALSE(runner.resume());
  EXPECT_EQ(runner.status().state, SessionState::kPaused);
  const std::int64_t frozen = log.size();
  control.broken = false;
  EXPECT_TRUE(runner.resume());
  ASSERT_TRUE(waitFor([&] { return log.size() >= frozen + 3; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  EXPECT_EQ(runner.status().state, SessionState::kStopped);
}

TEST(SessionRunner, HumanControlWithoutASourceIsRefused) {
  PressQueue presses;
  SessionLog log(10);
  EXPECT_THROW(SessionRunner runner(shortRun(10), *findCondition("C"), 1, nullptr, presses, log),
               RunError);
}

}  // namespace
}  // namespace acrl
