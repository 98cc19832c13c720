// The live session: presses count once on the next step, presses made while paused are refused
// and never applied, pause/resume keeps the step indices contiguous, a faulty control source
// pauses the run, and every reader sees each record once.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <thread>

#include "core/session/live_control.h"
#include "core/session/live_metrics.h"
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
  queue.setAdmission(PressOutcome::kAccepted);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kAccepted);
  EXPECT_EQ(queue.push(-0.5), PressOutcome::kAccepted);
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
  queue.setAdmission(PressOutcome::kAccepted, start);
  queue.push(1.0, start + 1500ms);
  std::vector<PressEvent> applied;
  queue.take(0, applied);
  EXPECT_DOUBLE_EQ(applied.at(0).pressTimeS, 1.5);
}

TEST(PressQueue, ANewQueueRefusesPressesUntilTheRunAdmitsThem) {
  PressQueue queue;
  EXPECT_EQ(queue.push(1.0), PressOutcome::kRefusedNoSession);
  std::vector<PressEvent> applied;
  EXPECT_EQ(queue.take(0, applied).count, 0);
  EXPECT_TRUE(applied.empty());
}

TEST(PressQueue, APressRefusedWhilePausedIsNotKeptForTheResume) {
  const auto start = std::chrono::steady_clock::now();
  PressQueue queue(start);
  queue.setAdmission(PressOutcome::kAccepted, start);
  queue.setAdmission(PressOutcome::kRefusedPaused, start + 1s);
  EXPECT_EQ(queue.push(1.0, start + 2s), PressOutcome::kRefusedPaused);
  EXPECT_EQ(queue.push(-0.5, start + 3s), PressOutcome::kRefusedPaused);
  queue.setAdmission(PressOutcome::kAccepted, start + 10s);
  std::vector<PressEvent> applied;
  EXPECT_EQ(queue.take(300, applied).count, 0);
  EXPECT_TRUE(applied.empty());
}

TEST(PressQueue, APressStampedInThePauseStaysRefusedAfterTheResume) {
  // made at 5 s, in the pause from 1 s to 10 s, but pushed only after the resume
  const auto start = std::chrono::steady_clock::now();
  PressQueue queue(start);
  queue.setAdmission(PressOutcome::kAccepted, start);
  queue.setAdmission(PressOutcome::kRefusedPaused, start + 1s);
  queue.setAdmission(PressOutcome::kAccepted, start + 10s);
  EXPECT_EQ(queue.push(1.0, start + 5s), PressOutcome::kRefusedPaused);
  EXPECT_EQ(queue.push(-0.5, start + 11s), PressOutcome::kAccepted);
  std::vector<PressEvent> applied;
  const Presses taken = queue.take(4, applied);
  EXPECT_EQ(taken.count, 1);
  EXPECT_DOUBLE_EQ(taken.value, -0.5);
  EXPECT_DOUBLE_EQ(applied.at(0).pressTimeS, 11.0);
}

TEST(PressQueue, ARefusedPressIsNotedWithItsReasonValueAndTime) {
  EXPECT_EQ(refusedPressNote(PressOutcome::kRefusedPaused, 1.0, 77.0),
            "press refused while paused: value +1, press_time_s 77.000");
  EXPECT_EQ(refusedPressNote(PressOutcome::kRefusedNoFeedback, -0.5, 12.3456),
            "press refused (the condition takes no feedback): value -0.5, press_time_s 12.346");
  EXPECT_EQ(
      refusedPressNote(PressOutcome::kRefusedPaused, 1.0, 1.0).rfind(kRefusedPressNotePrefix, 0),
      0u);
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
  EXPECT_EQ(presses.push(1.0), PressOutcome::kAccepted);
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
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedNoFeedback);
  EXPECT_EQ(presses.push(-0.5), PressOutcome::kRefusedNoFeedback);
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

TEST(SessionRunner, PressesWhilePausedAreRefusedAndNeverApplied) {
  // F: simulated control, the participant's feedback only, so h comes from presses alone
  PressQueue presses;
  SessionLog log(400);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(400), *findCondition("F"), 4, nullptr, presses, log);
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedNoSession);  // not started yet
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 20; }));
  runner.pause();
  std::this_thread::sleep_for(50ms);  // let a step in flight land
  const std::int64_t frozen = log.size();
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedPaused);
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedPaused);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(runner.resume());
  ASSERT_TRUE(waitFor([&] { return log.size() >= frozen + 20; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));

  std::vector<PressEvent> pressLog;
  const auto records = readAll(log, reader, &pressLog);
  EXPECT_TRUE(pressLog.empty());
  EXPECT_EQ(runner.timing().presses, 0);
  // no press anywhere: h_t = presses_t + smear * h_(t-1) stays 0, the first step after the
  // resume (the step "frozen") included, where the old queue put a +2 spike
  ASSERT_GT(records.size(), static_cast<std::size_t>(frozen + 1));
  for (const StepRecord& r : records) {
    EXPECT_EQ(r.pressCount, 0) << "step " << r.step;
    EXPECT_EQ(r.presses, 0.0) << "step " << r.step;
    EXPECT_EQ(r.rewardHuman, 0.0) << "step " << r.step;
  }
}

TEST(SessionRunner, APressAfterTheResumeCountsOnceAsBefore) {
  PressQueue presses;
  SessionLog log(400);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(400), *findCondition("F"), 4, nullptr, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 10; }));
  runner.pause();
  EXPECT_EQ(presses.push(-0.5), PressOutcome::kRefusedPaused);
  ASSERT_TRUE(runner.resume());
  const std::int64_t resumedAt = log.size();  // the first step after the resume, to come
  EXPECT_EQ(presses.push(1.0), PressOutcome::kAccepted);
  ASSERT_TRUE(waitFor([&] { return log.size() >= resumedAt + 5; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  std::vector<PressEvent> pressLog;
  const auto records = readAll(log, reader, &pressLog);
  ASSERT_EQ(pressLog.size(), 1u);
  EXPECT_DOUBLE_EQ(pressLog[0].value, 1.0);
  // pushed after resume() returned, before or during the first step after it
  EXPECT_GE(pressLog[0].appliedStep, resumedAt);
  EXPECT_LE(pressLog[0].appliedStep, resumedAt + 1);
  EXPECT_EQ(records.at(static_cast<std::size_t>(pressLog[0].appliedStep)).presses, 1.0);
}

TEST(SessionRunner, ASelfPauseRefusesPressesFromTheMomentItShows) {
  PressQueue presses;
  SessionLog log(400);
  const int reader = log.addReader();
  SwitchableControl control;
  SessionRunner runner(shortRun(400), *findCondition("CF"), 9, &control, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 5; }));
  control.broken = true;
  ASSERT_TRUE(waitFor([&] { return runner.status().state == SessionState::kPaused; }));
  // the runner changed its state and the queue's admission in one step: no window between
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedPaused);
  control.broken = false;
  ASSERT_TRUE(runner.resume());
  const std::int64_t resumedAt = log.size();
  ASSERT_TRUE(waitFor([&] { return log.size() >= resumedAt + 5; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  std::vector<PressEvent> pressLog;
  for (const StepRecord& r : readAll(log, reader, &pressLog)) EXPECT_EQ(r.pressCount, 0);
  EXPECT_TRUE(pressLog.empty());
}

TEST(SessionRunner, EveryAcceptedPressIsAppliedOnceAndNoRefusedOneEver) {
  // a press thread races pauses and resumes: each press carries its own value, so the log
  // shows exactly which ones were applied
  PressQueue presses;
  SessionLog log(2000);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(2000), *findCondition("F"), 2, nullptr, presses, log);
  runner.start();
  std::atomic<bool> pressing{true};
  std::vector<double> accepted, refused;
  std::thread presser([&] {
    for (int n = 1; pressing; ++n) {
      (presses.push(n) == PressOutcome::kAccepted ? accepted : refused).push_back(n);
      std::this_thread::sleep_for(1ms);
    }
  });
  for (int cycle = 0; cycle < 8; ++cycle) {
    std::this_thread::sleep_for(40ms);
    runner.pause();
    std::this_thread::sleep_for(40ms);
    ASSERT_TRUE(runner.resume());
  }
  pressing = false;
  presser.join();
  const std::int64_t last = log.size();
  ASSERT_TRUE(waitFor([&] { return log.size() >= last + 3; }));  // the last accepted ones land
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  std::vector<PressEvent> pressLog;
  readAll(log, reader, &pressLog);
  std::vector<double> applied;
  for (const PressEvent& p : pressLog) applied.push_back(p.value);
  EXPECT_EQ(applied, accepted);  // in order, none lost, none twice
  EXPECT_FALSE(refused.empty()) << "the pauses refused nothing: the test did not race";
  EXPECT_FALSE(accepted.empty());
}

// A Myo-like feeder: sets the LiveControl every 10 ms (a notification of two 200 Hz samples)
// while `streaming`, from a thread of its own, as the armband's link does.
class Feeder {
 public:
  explicit Feeder(LiveControl& control)
      : m_thread([this, &control] {
          while (!m_quit) {
            if (streaming) control.set(0.4);
            std::this_thread::sleep_for(10ms);
          }
        }) {}
  ~Feeder() {
    m_quit = true;
    m_thread.join();
  }
  std::atomic<bool> streaming{true};

 private:
  std::atomic<bool> m_quit{false};
  std::thread m_thread;
};

// Item H-11: a stalled stream is not run on as real data: the first step without fresh EMG is
// marked stale and the session pauses after it, saying for how long there was none; resume is
// refused until EMG flows again; every pause and resume is a note with its step.
TEST(SessionRunner, StaleEmgMarksTheStepAndPausesWithItsAge) {
  PressQueue presses;
  SessionLog log(2000);
  const int reader = log.addReader();
  LiveControl control("myo");
  Feeder feeder(control);
  std::this_thread::sleep_for(30ms);
  SessionRunner runner(shortRun(2000), *findCondition("C"), 3, &control, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 20; }));
  feeder.streaming = false;
  const auto stalled = std::chrono::steady_clock::now();
  ASSERT_TRUE(waitFor([&] { return runner.status().state == SessionState::kPaused; }, 2s));
  const double pausedAfterS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stalled).count();
  EXPECT_LT(pausedAfterS, 0.4);  // the limit (0.15 s), a step and a poll, not the 1 s watchdog
  const std::string reason = runner.status().pauseReason;
  EXPECT_EQ(reason.rfind("no EMG for 0.1", 0), 0u) << reason;
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(runner.resume());  // still no EMG
  EXPECT_EQ(runner.status().pauseReason.rfind("no EMG for 0.", 0), 0u);
  feeder.streaming = true;
  std::this_thread::sleep_for(30ms);
  EXPECT_TRUE(runner.resume());
  ASSERT_TRUE(waitFor([&] { return runner.status().step >= 60; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));

  std::vector<std::int64_t> stale;
  for (const StepRecord& r : readAll(log, reader))
    if (r.emgStale) stale.push_back(r.step);
  ASSERT_EQ(stale.size(), 1u) << "only the step that found the EMG too old";
  const std::vector<SessionNote> notes = runner.takeNotes();
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[0].note, "paused: " + reason);
  EXPECT_EQ(notes[0].step, stale[0] + 1);  // after the stale step, before the next
  EXPECT_EQ(notes[1].note.rfind("resume refused: no EMG for", 0), 0u) << notes[1].note;
  EXPECT_EQ(notes[2].note, "resumed");
  EXPECT_EQ(notes[2].step, stale[0] + 1);
}

TEST(SessionRunner, TheExperimentersPauseAndResumeAreNoted) {
  PressQueue presses;
  SessionLog log(60);
  SessionRunner runner(shortRun(60), *findCondition("simCF"), 5, nullptr, presses, log);
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 10; }));
  runner.pause();
  const std::int64_t at = runner.status().step;
  EXPECT_TRUE(runner.resume());
  ASSERT_TRUE(runner.waitUntilDone(20s));
  const std::vector<SessionNote> notes = runner.takeNotes();
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0].note, "paused by the experimenter");
  EXPECT_EQ(notes[1].note, "resumed");
  EXPECT_EQ(notes[0].step, at);
  EXPECT_EQ(notes[1].step, at);
  EXPECT_TRUE(runner.takeNotes().empty());  // each note is taken once
}

TEST(SessionRunner, SourcesWithoutSampleTimesAreNeverStale) {
  PressQueue presses;
  SessionLog log(40);
  const int reader = log.addReader();
  SessionRunner runner(shortRun(40), *findCondition("simCF"), 5, nullptr, presses, log);
  runner.start();
  ASSERT_TRUE(runner.waitUntilDone(20s));
  EXPECT_EQ(runner.status().state, SessionState::kFinished);
  for (const StepRecord& r : readAll(log, reader)) EXPECT_FALSE(r.emgStale);
}

// Divergence ends the session, naming the step and the value, and the step is not logged:
// alphaV = 100 makes the critic's weights blow up within a few hundred steps (1 ms each here).
TEST(SessionRunner, ANonFiniteAgentValueEndsTheSessionAsDiverged) {
  Parameters p = shortRun(1000);
  p.set("alphaV", "100");
  p.set("stepMs", "1");
  PressQueue presses;
  SessionLog log(1000);
  SessionRunner runner(p, *findCondition("simCF"), 9, nullptr, presses, log);
  runner.start();
  ASSERT_TRUE(runner.waitUntilDone(20s));
  const SessionStatus s = runner.status();
  EXPECT_EQ(s.state, SessionState::kFailed);
  EXPECT_TRUE(s.diverged);
  // the diverged step is logged, the last (Run::divergence), and the reason names it
  EXPECT_EQ(s.error.rfind("diverged at step " + std::to_string(log.size() - 1) + " (", 0), 0u)
      << s.error;
  EXPECT_LT(log.size(), 1000);
}

TEST(SessionRunner, HumanControlWithoutASourceIsRefused) {
  PressQueue presses;
  SessionLog log(10);
  EXPECT_THROW(SessionRunner runner(shortRun(10), *findCondition("C"), 1, nullptr, presses, log),
               RunError);
}

}  // namespace
}  // namespace acrl

namespace acrl {
namespace {

StepRecord withError(std::int64_t t, double errorRad, int presses = 0) {
  StepRecord r;
  r.step = t;
  r.errorRad = errorRad;
  r.pressCount = presses;
  return r;
}

TEST(LiveMetrics, MaeSoFarAndOverTheLastWindow) {
  LiveMetrics m(4);
  EXPECT_EQ(m.maeSoFar(), 0.0);
  EXPECT_EQ(m.maeLastWindow(), 0.0);
  // |errors| 1, 2, 3, 4, 5, 6 (signs alternate): so far (21/6), last four (3+4+5+6)/4
  for (int t = 0; t < 6; ++t) m.add(withError(t, (t % 2 ? -1.0 : 1.0) * (t + 1), t == 2 ? 2 : 0));
  EXPECT_DOUBLE_EQ(m.maeSoFar(), 21.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.maeLastWindow(), 4.5);
  EXPECT_EQ(m.feedbackCount(), 2);
  EXPECT_EQ(m.steps(), 6);
}

TEST(LiveMetrics, AShortStartAveragesWhatThereIs) {
  LiveMetrics m(800);
  m.add(withError(0, 0.2));
  m.add(withError(1, 0.4));
  EXPECT_DOUBLE_EQ(m.maeLastWindow(), 0.3);
  m.reset();
  EXPECT_EQ(m.steps(), 0);
  EXPECT_EQ(m.maeLastWindow(), 0.0);
}

}  // namespace
}  // namespace acrl

namespace acrl {
namespace {

TEST(LiveControl, StepsReadTheNewestValueClipped) {
  LiveControl control("myo");
  EXPECT_EQ(control.signal(0), 0.0);
  control.set(0.25);
  control.set(0.75);
  EXPECT_EQ(control.signal(1), 0.75);
  control.set(1.5);
  EXPECT_EQ(control.signal(2), 1.0);
  control.set(-3.0);
  EXPECT_EQ(control.signal(3), 0.0);
}

TEST(LiveControl, TheNewestSampleTimeIsKeptFromTheFirstSet) {
  LiveControl control("myo");
  EXPECT_FALSE(control.newestSampleTime());  // no sample yet: never stale
  const auto at = std::chrono::steady_clock::now() - 250ms;
  control.set(0.5, at);
  EXPECT_EQ(control.newestSampleTime().value(), at);
}

TEST(LiveControl, AFaultIsReportedUntilCleared) {
  LiveControl control("myo");
  EXPECT_FALSE(control.fault());
  control.setFault("no EMG for 1 s");
  EXPECT_EQ(control.fault().value_or(""), "no EMG for 1 s");
  control.clearFault();
  EXPECT_FALSE(control.fault());
}

}  // namespace
}  // namespace acrl
