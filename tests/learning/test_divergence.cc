// The divergence check: which value of a learning step is not finite, and a Run that stops at it.
#include "core/learning/divergence.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/learning/actor_critic.h"
#include "core/robot/kinematic_arm.h"
#include "core/signals/feedback_source.h"
#include "core/signals/simulated_emg.h"
#include "core/study/run.h"

namespace acrl {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Divergence, NamesTheFirstValueThatIsNotFinite) {
  EXPECT_EQ(nonFiniteAgentValue({0.1, 0.5, 0.2, -0.3, 1.0, true}), "");
  EXPECT_EQ(nonFiniteAgentValue({kNan, 0.5, 0.2, -0.3, 1.0, true}), "mu");
  EXPECT_EQ(nonFiniteAgentValue({0.1, kInf, 0.2, -0.3, 1.0, true}), "sigma");
  EXPECT_EQ(nonFiniteAgentValue({0.1, 0.5, -kInf, -0.3, 1.0, true}), "action");
  EXPECT_EQ(nonFiniteAgentValue({0.1, 0.5, 0.2, kNan, 1.0, true}), "delta");
  EXPECT_EQ(nonFiniteAgentValue({0.1, 0.5, 0.2, -0.3, kNan, true}), "learner angle");
  EXPECT_EQ(nonFiniteAgentValue({0.1, 0.5, 0.2, -0.3, 1.0, false}), "weight");
}

TEST(Divergence, AnInfiniteRewardMakesTheUpdatedWeightsNonFinite) {
  ActorCriticConfig c;
  c.numFeatures = 4;  // the paper's settings, one feature active per state
  ActorCritic agent(c);
  const int x[] = {0, 1}, next[] = {2, 3};
  EXPECT_TRUE(agent.weightsFinite(x, 2));
  agent.update(x, 2, 0.5, agent.policy(x, 2), kInf, next, 2);
  EXPECT_FALSE(agent.weightsFinite(x, 2));
}

// alphaV = 100 (the step size 1000 times too large) overflows within a few hundred steps
TEST(Divergence, ARunStopsAtTheStepThatDivergedAndSaysWhich) {
  Parameters p;
  p.steps = 2000;
  p.set("alphaV", "100");
  KinematicArm arm;
  SimulatedEmg emg(p.emg, p.task.trajectory, 1);
  NoFeedback feedback;
  acrl::Run run(p, arm, emg, feedback, 1);  // qualified: gtest's Test has a Run()
  std::int64_t steps = 0;
  StepRecord last;
  while (!run.done()) {
    last = run.step();
    ++steps;
  }
  ASSERT_TRUE(run.divergence().happened());
  EXPECT_LT(steps, p.steps);
  EXPECT_EQ(run.divergence().step, steps - 1);
  EXPECT_EQ(last.step, run.divergence().step);
  EXPECT_EQ(run.divergence().text(), "diverged at step " + std::to_string(steps - 1) + " (" +
                                         run.divergence().value + " is not finite)");
  EXPECT_THROW(run.step(), std::logic_error);
}

TEST(Divergence, TheDefaultParametersDoNotDiverge) {
  Parameters p;
  p.steps = 2000;
  const RunResult r = simulateRun(p, *findCondition("simCF"), 1);
  EXPECT_FALSE(r.divergence.happened());
  EXPECT_EQ(r.records.size(), 2000u);
}

}  // namespace
}  // namespace acrl
