// The divergence check: which value of a learning step is not finite, and a Run that stops at it.
#include "core/learning/divergence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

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

// weightsFinite() against every weight tested one by one (v(), wMu(), wSigma()), at every step
// of agents that stay finite, grow past 1e300 while still finite, and overflow.
bool everyWeightFinite(const ActorCritic& agent, const int* x, int n) {
  const Eigen::VectorXd v = agent.v(), mu = agent.wMu(), sigma = agent.wSigma();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[x[i]]) || !std::isfinite(mu[x[i]]) || !std::isfinite(sigma[x[i]]))
      return false;
  return true;
}

TEST(Divergence, WeightsFiniteIsEveryWeightTestedAtEveryStep) {
  // each weight vector learning alone, and all three: a weight that overflows on its own
  // must be seen
  const AgentParams all;
  AgentParams critic = all, mean = all, spread = all;
  critic.alphaMu = critic.alphaSigma = 0.0;
  mean.alphaV = mean.alphaSigma = 0.0;
  spread.alphaV = spread.alphaMu = 0.0;
  for (const AgentParams& learning : {all, critic, mean, spread})
    for (const double rewardScale : {1.0, 1e150, 1e290, 1e306}) {
      ActorCriticConfig c;
      c.numFeatures = 40;
      c.activeFeatures = 3;
      c.agent = learning;
      ActorCritic agent(c);
      std::mt19937_64 random(7);
      std::uniform_int_distribution<int> feature(0, c.numFeatures - 1);
      std::normal_distribution<double> noise(0.0, 1.0);
      int x[3], next[3];
      for (int& f : x) f = feature(random);
      int finiteSteps = 0;
      for (int step = 0; step < 600; ++step) {
        for (int& f : next) f = feature(random);
        const Policy pi = agent.policy(x, 3);
        const double a = pi.mu + pi.sigma * noise(random);
        agent.update(x, 3, a, pi, rewardScale * noise(random), next, 3);
        const bool finite = agent.weightsFinite(x, 3) && agent.weightsFinite(next, 3);
        ASSERT_EQ(finite, everyWeightFinite(agent, x, 3) && everyWeightFinite(agent, next, 3))
            << rewardScale << " step " << step;
        // the bounds that let it skip the features hold for every weight (to rounding)
        const ActorCritic::WeightBounds b = agent.weightBounds();
        const double v = agent.v().cwiseAbs().maxCoeff(), mu = agent.wMu().cwiseAbs().maxCoeff(),
                     sigma = agent.wSigma().cwiseAbs().maxCoeff();
        if (std::isfinite(v + mu + sigma)) {
          ASSERT_LE(v, b.v * (1 + 1e-12)) << rewardScale << " " << step;
          ASSERT_LE(mu, b.wMu * (1 + 1e-12)) << rewardScale << " " << step;
          ASSERT_LE(sigma, b.wSigma * (1 + 1e-12)) << rewardScale << " " << step;
        }
        if (!finite) break;
        ++finiteSteps;
        std::copy(next, next + 3, x);
      }
      if (rewardScale == 1.0) {
        EXPECT_EQ(finiteSteps, 600);  // never diverges
      } else if (rewardScale == 1e306 && &learning == &all) {
        EXPECT_LT(finiteSteps, 600);  // overflows
      }
    }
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
