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

// A session of its own press queue and log, with one reader of the log; not started.
struct LiveSession {
  LiveSession(const Parameters& parameters, const char* condition, std::uint64_t seed,
              ControlSource* control = nullptr)
      : log(parameters.steps),
        reader(log.addReader()),
        runner(parameters, *findCondition(condition), seed, control, presses, log) {}
  LiveSession(std::int64_t steps, const char* condition, std::uint64_t seed,
              ControlSource* control = nullptr)
      : LiveSession(shortRun(steps), condition, seed, control) {}

  // starts the run; false unless `steps` steps are logged within 10 s
  bool startAndAwait(std::int64_t steps) {
    runner.start();
    return waitFor([&] { return log.size() >= steps; });
  }
  // false unless the runner is in `state` within `timeout`
  bool awaitState(SessionState state, std::chrono::milliseconds timeout = 10s) {
    return waitFor([&] { return runner.status().state == state; }, timeout);
  }
  // stops the run; false unless it ended within 5 s
  bool stop() {
    runner.stop();
    return runner.waitUntilDone(5s);
  }
  // what was logged since the last call, and the presses applied in it
  std::vector<StepRecord> records(std::vector<PressEvent>* pressLog = nullptr) {
    return readAll(log, reader, pressLog);
  }
  // no step took a press, and none was applied
  void expectNoPressApplied() {
    std::vector<PressEvent> pressLog;
    for (const StepRecord& r : records(&pressLog)) EXPECT_EQ(r.pressCount, 0);
    EXPECT_TRUE(pressLog.empty());
  }

  PressQueue presses;
  SessionLog log;
  const int reader;
  SessionRunner runner;
};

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

// The press queue of a session that starts now and is paused 1 s in.
struct PausedQueue {
  PausedQueue() : queue(start) {
    queue.setAdmission(PressOutcome::kAccepted, start);
    queue.setAdmission(PressOutcome::kRefusedPaused, start + 1s);
  }
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  PressQueue queue;
};

TEST(PressQueue, APressRefusedWhilePausedIsNotKeptForTheResume) {
  PausedQueue q;
  EXPECT_EQ(q.queue.push(1.0, q.start + 2s), PressOutcome::kRefusedPaused);
  EXPECT_EQ(q.queue.push(-0.5, q.start + 3s), PressOutcome::kRefusedPaused);
  q.queue.setAdmission(PressOutcome::kAccepted, q.start + 10s);
  std::vector<PressEvent> applied;
  EXPECT_EQ(q.queue.take(300, applied).count, 0);
  EXPECT_TRUE(applied.empty());
}

TEST(PressQueue, APressStampedInThePauseStaysRefusedAfterTheResume) {
  // made at 5 s, in the pause from 1 s to 10 s, but pushed only after the resume
  PausedQueue q;
  q.queue.setAdmission(PressOutcome::kAccepted, q.start + 10s);
  EXPECT_EQ(q.queue.push(1.0, q.start + 5s), PressOutcome::kRefusedPaused);
  EXPECT_EQ(q.queue.push(-0.5, q.start + 11s), PressOutcome::kAccepted);
  std::vector<PressEvent> applied;
  const Presses taken = q.queue.take(4, applied);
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

// the names come from tables in the enums' order: the first and last of each, and one
// outside the enum
TEST(SessionNames, EachStateAndOutcomeHasItsName) {
  EXPECT_STREQ(sessionStateName(SessionState::kReady), "ready");
  EXPECT_STREQ(sessionStateName(SessionState::kFailed), "failed");
  EXPECT_STREQ(sessionStateName(static_cast<SessionState>(99)), "unknown");
  EXPECT_STREQ(pressOutcomeName(PressOutcome::kAccepted), "accepted");
  EXPECT_STREQ(pressOutcomeName(PressOutcome::kRefusedNoSession), "no session");
  EXPECT_STREQ(pressOutcomeName(static_cast<PressOutcome>(99)), "unknown");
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
  LiveSession live(40, "simC", 1);
  const auto t0 = std::chrono::steady_clock::now();
  live.runner.start();
  ASSERT_TRUE(live.runner.waitUntilDone(20s));
  const double elapsedS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(live.runner.status().state, SessionState::kFinished);
  const auto records = live.records();
  ASSERT_EQ(records.size(), 40u);
  for (int t = 0; t < 40; ++t) EXPECT_EQ(records[t].step, t);
  // 40 steps of 30 ms: the first at once, the last 39 periods later
  EXPECT_GE(elapsedS, 39 * 0.030);
  EXPECT_EQ(live.runner.timing().steps, 40);
}

TEST(SessionRunner, APressCountsOnExactlyOneStep) {
  SwitchableControl control;
  LiveSession live(200, "CF", 3, &control);
  ASSERT_TRUE(live.startAndAwait(10));
  const std::int64_t before = live.log.size();
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kAccepted);
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= before + 5; }));
  ASSERT_TRUE(live.stop());

  std::vector<PressEvent> pressLog;
  const auto records = live.records(&pressLog);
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
  SwitchableControl control;
  LiveSession live(30, "C", 3, &control);
  ASSERT_TRUE(live.startAndAwait(5));
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kRefusedNoFeedback);
  EXPECT_EQ(live.presses.push(-0.5), PressOutcome::kRefusedNoFeedback);
  ASSERT_TRUE(live.runner.waitUntilDone(10s));
  live.expectNoPressApplied();
}

TEST(SessionRunner, PauseAndResumeLoseAndRepeatNoStep) {
  LiveSession live(60, "simCF", 5);
  ASSERT_TRUE(live.startAndAwait(15));
  live.runner.pause();
  EXPECT_EQ(live.runner.status().state, SessionState::kPaused);
  std::this_thread::sleep_for(50ms);  // let a step in flight land
  const std::int64_t frozen = live.log.size();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(live.log.size(), frozen) << "steps were taken while paused";
  EXPECT_TRUE(live.runner.resume());
  ASSERT_TRUE(live.runner.waitUntilDone(20s));
  const auto records = live.records();
  ASSERT_EQ(records.size(), 60u);
  for (int t = 0; t < 60; ++t) {
    EXPECT_EQ(records[t].step, t);
    EXPECT_DOUBLE_EQ(records[t].timeS, t * 0.030);  // the environment clock froze too
  }
}

TEST(SessionRunner, ALostSourcePausesWithAReasonAndResumesOnlyWhenBack) {
  SwitchableControl control;
  LiveSession live(400, "C", 9, &control);
  ASSERT_TRUE(live.startAndAwait(5));
  control.broken = true;
  ASSERT_TRUE(live.awaitState(SessionState::kPaused));
  EXPECT_EQ(live.runner.status().pauseReason, "link lost");
  EXPECT_FALSE(live.runner.resume());
  EXPECT_EQ(live.runner.status().state, SessionState::kPaused);
  const std::int64_t frozen = live.log.size();
  control.broken = false;
  EXPECT_TRUE(live.runner.resume());
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= frozen + 3; }));
  ASSERT_TRUE(live.stop());
  EXPECT_EQ(live.runner.status().state, SessionState::kStopped);
}

TEST(SessionRunner, PressesWhilePausedAreRefusedAndNeverApplied) {
  // F: simulated control, the participant's feedback only, so h comes from presses alone
  LiveSession live(400, "F", 4);
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kRefusedNoSession);  // not started yet
  ASSERT_TRUE(live.startAndAwait(20));
  live.runner.pause();
  std::this_thread::sleep_for(50ms);  // let a step in flight land
  const std::int64_t frozen = live.log.size();
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kRefusedPaused);
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kRefusedPaused);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(live.runner.resume());
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= frozen + 20; }));
  ASSERT_TRUE(live.stop());

  std::vector<PressEvent> pressLog;
  const auto records = live.records(&pressLog);
  EXPECT_TRUE(pressLog.empty());
  EXPECT_EQ(live.runner.timing().presses, 0);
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
  LiveSession live(400, "F", 4);
  ASSERT_TRUE(live.startAndAwait(10));
  live.runner.pause();
  EXPECT_EQ(live.presses.push(-0.5), PressOutcome::kRefusedPaused);
  ASSERT_TRUE(live.runner.resume());
  const std::int64_t resumedAt = live.log.size();  // the first step after the resume, to come
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kAccepted);
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= resumedAt + 5; }));
  ASSERT_TRUE(live.stop());
  std::vector<PressEvent> pressLog;
  const auto records = live.records(&pressLog);
  ASSERT_EQ(pressLog.size(), 1u);
  EXPECT_DOUBLE_EQ(pressLog[0].value, 1.0);
  // pushed after resume() returned, before or during the first step after it
  EXPECT_GE(pressLog[0].appliedStep, resumedAt);
  EXPECT_LE(pressLog[0].appliedStep, resumedAt + 1);
  EXPECT_EQ(records.at(static_cast<std::size_t>(pressLog[0].appliedStep)).presses, 1.0);
}

TEST(SessionRunner, ASelfPauseRefusesPressesFromTheMomentItShows) {
  SwitchableControl control;
  LiveSession live(400, "CF", 9, &control);
  ASSERT_TRUE(live.startAndAwait(5));
  control.broken = true;
  ASSERT_TRUE(live.awaitState(SessionState::kPaused));
  // the runner changed its state and the queue's admission in one step: no window between
  EXPECT_EQ(live.presses.push(1.0), PressOutcome::kRefusedPaused);
  control.broken = false;
  ASSERT_TRUE(live.runner.resume());
  const std::int64_t resumedAt = live.log.size();
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= resumedAt + 5; }));
  ASSERT_TRUE(live.stop());
  live.expectNoPressApplied();
}

TEST(SessionRunner, EveryAcceptedPressIsAppliedOnceAndNoRefusedOneEver) {
  // a press thread races pauses and resumes: each press carries its own value, so the log
  // shows exactly which ones were applied
  LiveSession live(2000, "F", 2);
  live.runner.start();
  std::atomic<bool> pressing{true};
  std::vector<double> accepted, refused;
  std::thread presser([&] {
    for (int n = 1; pressing; ++n) {
      (live.presses.push(n) == PressOutcome::kAccepted ? accepted : refused).push_back(n);
      std::this_thread::sleep_for(1ms);
    }
  });
  for (int cycle = 0; cycle < 8; ++cycle) {
    std::this_thread::sleep_for(40ms);
    live.runner.pause();
    std::this_thread::sleep_for(40ms);
    ASSERT_TRUE(live.runner.resume());
  }
  pressing = false;
  presser.join();
  const std::int64_t last = live.log.size();
  ASSERT_TRUE(waitFor([&] { return live.log.size() >= last + 3; }));  // the last accepted ones land
  ASSERT_TRUE(live.stop());
  std::vector<PressEvent> pressLog;
  live.records(&pressLog);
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
  LiveControl control("myo");
  Feeder feeder(control);
  std::this_thread::sleep_for(30ms);
  LiveSession live(2000, "C", 3, &control);
  ASSERT_TRUE(live.startAndAwait(20));
  feeder.streaming = false;
  const auto stalled = std::chrono::steady_clock::now();
  ASSERT_TRUE(live.awaitState(SessionState::kPaused, 2s));
  const double pausedAfterS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stalled).count();
  EXPECT_LT(pausedAfterS, 0.4);  // the limit (0.15 s), a step and a poll, not the 1 s watchdog
  const std::string reason = live.runner.status().pauseReason;
  EXPECT_EQ(reason.rfind("no EMG for 0.1", 0), 0u) << reason;
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(live.runner.resume());  // still no EMG
  EXPECT_EQ(live.runner.status().pauseReason.rfind("no EMG for 0.", 0), 0u);
  feeder.streaming = true;
  std::this_thread::sleep_for(30ms);
  EXPECT_TRUE(live.runner.resume());
  ASSERT_TRUE(waitFor([&] { return live.runner.status().step >= 60; }));
  ASSERT_TRUE(live.stop());

  std::vector<std::int64_t> stale;
  for (const StepRecord& r : live.records())
    if (r.emgStale) stale.push_back(r.step);
  ASSERT_EQ(stale.size(), 1u) << "only the step that found the EMG too old";
  const std::vector<SessionNote> notes = live.runner.takeNotes();
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[0].note, "paused: " + reason);
  EXPECT_EQ(notes[0].step, stale[0] + 1);  // after the stale step, before the next
  EXPECT_EQ(notes[1].note.rfind("resume refused: no EMG for", 0), 0u) << notes[1].note;
  EXPECT_EQ(notes[2].note, "resumed");
  EXPECT_EQ(notes[2].step, stale[0] + 1);
}

TEST(SessionRunner, TheExperimentersPauseAndResumeAreNoted) {
  LiveSession live(60, "simCF", 5);
  ASSERT_TRUE(live.startAndAwait(10));
  live.runner.pause();
  const std::int64_t at = live.runner.status().step;
  EXPECT_TRUE(live.runner.resume());
  ASSERT_TRUE(live.runner.waitUntilDone(20s));
  const std::vector<SessionNote> notes = live.runner.takeNotes();
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0].note, "paused by the experimenter");
  EXPECT_EQ(notes[1].note, "resumed");
  EXPECT_EQ(notes[0].step, at);
  EXPECT_EQ(notes[1].step, at);
  EXPECT_TRUE(live.runner.takeNotes().empty());  // each note is taken once
}

TEST(SessionRunner, SourcesWithoutSampleTimesAreNeverStale) {
  LiveSession live(40, "simCF", 5);
  live.runner.start();
  ASSERT_TRUE(live.runner.waitUntilDone(20s));
  EXPECT_EQ(live.runner.status().state, SessionState::kFinished);
  for (const StepRecord& r : live.records()) EXPECT_FALSE(r.emgStale);
}

// Divergence ends the session, naming the step and the value, and the step is not logged:
// alphaV = 100 makes the critic's weights blow up within a few hundred steps (1 ms each here).
TEST(SessionRunner, ANonFiniteAgentValueEndsTheSessionAsDiverged) {
  Parameters p = shortRun(1000);
  p.set("alphaV", "100");
  p.set("stepMs", "1");
  LiveSession live(p, "simCF", 9);
  live.runner.start();
  ASSERT_TRUE(live.runner.waitUntilDone(20s));
  const SessionStatus s = live.runner.status();
  EXPECT_EQ(s.state, SessionState::kFailed);
  EXPECT_TRUE(s.diverged);
  // the diverged step is logged, the last (Run::divergence), and the reason names it
  EXPECT_EQ(s.error.rfind("diverged at step " + std::to_string(live.log.size() - 1) + " (", 0), 0u)
      << s.error;
  EXPECT_LT(live.log.size(), 1000);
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
