// The feedback budget in a live session: the press queue refuses a press beyond the budget at
// once (kRefusedBudget), counts down the presses left, and the refused presses are the step's
// refused ones; the run note says why.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "core/session/press_queue.h"
#include "core/session/session_log.h"
#include "core/session/session_runner.h"
#include "core/signals/control_source.h"
#include "core/study/conditions.h"

namespace acrl {
namespace {

using namespace std::chrono_literals;

TEST(PressQueueBudget, PressesBeyondTheBudgetAreRefusedAndCountedDown) {
  PressQueue queue;
  queue.setBudget(3);
  queue.setAdmission(PressOutcome::kAccepted);
  EXPECT_EQ(queue.pressesLeft(), 3);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kAccepted);
  EXPECT_EQ(queue.pressesLeft(), 2);
  EXPECT_EQ(queue.push(-0.5), PressOutcome::kAccepted);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kAccepted);
  EXPECT_EQ(queue.pressesLeft(), 0);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kRefusedBudget);
  EXPECT_EQ(queue.push(-0.5), PressOutcome::kRefusedBudget);
  EXPECT_EQ(queue.pressesLeft(), 0);
  std::vector<PressEvent> applied;
  const Presses taken = queue.take(5, applied);
  EXPECT_EQ(taken.count, 3);  // the three within the budget
  EXPECT_DOUBLE_EQ(taken.value, 1.5);
  EXPECT_EQ(taken.refused, 2);  // and the two beyond it, refused on this step
  EXPECT_EQ(applied.size(), 3u);
  // counted once: the next step has none refused
  EXPECT_EQ(queue.take(6, applied).refused, 0);
}

TEST(PressQueueBudget, NoBudgetMeansUnlimited) {
  PressQueue queue;
  queue.setAdmission(PressOutcome::kAccepted);
  EXPECT_EQ(queue.pressesLeft(), -1);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(queue.push(1.0), PressOutcome::kAccepted);
  std::vector<PressEvent> applied;
  EXPECT_EQ(queue.take(0, applied).count, 1000);
}

TEST(PressQueueBudget, APausedRunRefusesForThePauseNotTheBudget) {
  // a press while paused spends nothing
  PressQueue queue;
  queue.setBudget(1);
  queue.setAdmission(PressOutcome::kRefusedPaused);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kRefusedPaused);
  EXPECT_EQ(queue.pressesLeft(), 1);
  queue.setAdmission(PressOutcome::kAccepted, std::chrono::steady_clock::now() - 1s);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kAccepted);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kRefusedBudget);
  std::vector<PressEvent> applied;
  EXPECT_EQ(queue.take(0, applied).refused, 1);  // only the budget's refusal is the step's
}

TEST(PressQueueBudget, TheSimulatedTrainersPressesSpendItTooButNeverOverspend) {
  PressQueue queue;
  queue.setBudget(4);
  queue.setAdmission(PressOutcome::kAccepted);
  queue.spend(3);
  EXPECT_EQ(queue.pressesLeft(), 1);
  queue.spend(5);
  EXPECT_EQ(queue.pressesLeft(), 0);
  EXPECT_EQ(queue.push(1.0), PressOutcome::kRefusedBudget);
  queue.setBudget(2);  // a new run: none spent
  EXPECT_EQ(queue.pressesLeft(), 2);
}

TEST(PressQueueBudget, TheRefusalHasItsNameAndNote) {
  EXPECT_STREQ(pressOutcomeName(PressOutcome::kRefusedBudget), "budget spent");
  EXPECT_EQ(refusedPressNote(PressOutcome::kRefusedBudget, 1.0, 77.0, 40),
            "press refused: the feedback budget is spent (40 presses): value +1, "
            "press_time_s 77.000");
  EXPECT_EQ(refusedPressNote(PressOutcome::kRefusedBudget, -0.5, 1.0, 40)
                .rfind(kRefusedPressNotePrefix, 0),
            0u);
}

class SteadyControl final : public ControlSource {
 public:
  double signal(std::int64_t) override { return 0.5; }
  std::string name() const override { return "steady"; }
};

bool waitFor(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 10s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

TEST(SessionRunnerBudget, ALiveRunCountsTheBudgetAndLogsTheRefusedPresses) {
  Parameters params;
  params.steps = 400;
  params.feedback.budget = 2;
  SteadyControl control;
  PressQueue presses;
  SessionLog log(params.steps);
  const int reader = log.addReader();
  SessionRunner runner(params, *findCondition("CF"), 5, &control, presses, log);
  EXPECT_EQ(presses.pressesLeft(), 2);  // the runner set the run's budget
  runner.start();
  ASSERT_TRUE(waitFor([&] { return log.size() >= 5; }));
  EXPECT_EQ(presses.push(1.0), PressOutcome::kAccepted);
  EXPECT_EQ(presses.push(-0.5), PressOutcome::kAccepted);
  EXPECT_EQ(presses.push(1.0), PressOutcome::kRefusedBudget);
  EXPECT_EQ(presses.pressesLeft(), 0);
  const std::int64_t after = log.size();
  ASSERT_TRUE(waitFor([&] { return log.size() >= after + 5; }));
  runner.stop();
  ASSERT_TRUE(runner.waitUntilDone(5s));
  int counted = 0, refused = 0, rewards = 0, punishments = 0;
  for (const StepRecord& r : log.read(reader).records) {
    counted += r.pressCount;
    refused += r.refusedCount;
    rewards += r.rewardCount;
    punishments += r.punishCount;
  }
  EXPECT_EQ(counted, 2);
  EXPECT_EQ(rewards, 1);
  EXPECT_EQ(punishments, 1);
  EXPECT_EQ(refused, 1);
}

TEST(SessionRunnerBudget, AConditionWithoutFeedbackHasNoBudgetToShow) {
  Parameters params;
  params.steps = 10;
  params.feedback.budget = 5;
  PressQueue presses;
  SessionLog log(params.steps);
  SessionRunner runner(params, *findCondition("simC"), 1, nullptr, presses, log);
  EXPECT_EQ(presses.pressesLeft(), -1);
}

}  // namespace
}  // namespace acrl
