#include "core/learning/actor_critic.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/learning/tile_coder.h"
#include "core/random/rng.h"
#include "core/robot/kinematic_arm.h"
#include "core/signals/simulated_emg.h"
#include "core/study/learner_config.h"
#include "core/study/parameters.h"
#include "core/task/mirror_task.h"

namespace acrl {
namespace {

// the paper's settings, over 4 features of which each state has one active (alpha / 1)
ActorCriticConfig smallConfig() {
  ActorCriticConfig c;
  c.numFeatures = 4;
  return c;
}

TEST(ActorCritic, StartsAtZeroWeightsAndUnitSigma) {
  ActorCritic agent(smallConfig());
  const int x[] = {0, 1};
  const Policy pi = agent.policy(x, 2);
  EXPECT_EQ(pi.mu, 0.0);
  EXPECT_EQ(pi.sigma, 1.0);  // exp(0)
  EXPECT_EQ(agent.value(x, 2), 0.0);
}

TEST(ActorCritic, TwoStepsMatchHandComputedWeights) {
  ActorCritic agent(smallConfig());
  // step 1: x(s) = {0,1}, x(s') = {1,2}, a = 0.5, r = 1, all weights 0
  const int x1[] = {0, 1}, x2[] = {1, 2}, x3[] = {2, 3};
  const double delta1 = agent.update(x1, 2, 0.5, agent.policy(x1, 2), 1.0, x2, 2);
  // delta = 1 + 0.9·0 - 0 = 1; e_v = x; e_mu = 0.5·x; e_sigma = (0.25 - 1)·x
  EXPECT_DOUBLE_EQ(delta1, 1.0);
  EXPECT_DOUBLE_EQ(agent.v()[0], 0.1);
  EXPECT_DOUBLE_EQ(agent.v()[1], 0.1);
  EXPECT_DOUBLE_EQ(agent.wMu()[0], 0.005);
  EXPECT_DOUBLE_EQ(agent.wSigma()[1], -0.0075);
  EXPECT_EQ(agent.v()[2], 0.0);

  // step 2: x(s) = {1,2}, x(s') = {2,3}, a = 0.2, r = -0.5
  const Policy pi = agent.policy(x2, 2);
  EXPECT_DOUBLE_EQ(pi.mu, 0.005);
  EXPECT_DOUBLE_EQ(pi.sigma, std::exp(-0.0075));
  const double delta2 = agent.update(x2, 2, 0.2, pi, -0.5, x3, 2);
  // v·x(s) = 0.1, v·x(s') = 0: delta = -0.5 - 0.1 = -0.6
  EXPECT_NEAR(delta2, -0.6, 1e-15);
  // e_v = min(1, 0.63·e_v + x) = (0.63, 1, 1, 0); v += 0.1·(-0.6)·e_v
  EXPECT_NEAR(agent.v()[0], 0.1 - 0.06 * 0.63, 1e-15);
  EXPECT_NEAR(agent.v()[1], 0.1 - 0.06, 1e-15);
  EXPECT_NEAR(agent.v()[2], -0.06, 1e-15);
  EXPECT_EQ(agent.v()[3], 0.0);
  // e_mu = 0.3·e_mu + (0.2 - 0.005)·x = (0.15, 0.345, 0.195, 0); w_mu += 0.01·(-0.6)·e_mu
  EXPECT_NEAR(agent.wMu()[0], 0.005 - 0.006 * 0.15, 1e-15);
  EXPECT_NEAR(agent.wMu()[1], 0.005 - 0.006 * 0.345, 1e-15);
  EXPECT_NEAR(agent.wMu()[2], -0.006 * 0.195, 1e-15);
  // e_sigma = 0.3·(-0.75)·[0,1] + (0.195² - e^{-0.015})·x
  const double g = 0.195 * 0.195 - std::exp(-0.015);
  EXPECT_NEAR(agent.wSigma()[0], -0.0075 - 0.006 * (0.3 * -0.75), 1e-15);
  EXPECT_NEAR(agent.wSigma()[1], -0.0075 - 0.006 * (0.3 * -0.75 + g), 1e-15);
  EXPECT_NEAR(agent.wSigma()[2], -0.006 * g, 1e-15);
  EXPECT_EQ(agent.wSigma()[3], 0.0);
}

TEST(ActorCritic, SigmaIsFlooredAndCapped) {
  ActorCriticConfig c = smallConfig();
  c.agent.alphaSigma = 100.0;
  c.agent.sigmaCeiling = 50.0;
  ActorCritic agent(c);
  const int x[] = {0};
  // a = mu: gradient -sigma² = -1, delta = 1: w_sigma = -100 -> exp(-100) < floor
  agent.update(x, 1, 0.0, agent.policy(x, 1), 1.0, x, 1);
  EXPECT_EQ(agent.policy(x, 1).sigma, 0.01);
  // a far from mu: gradient (a - mu)² - sigma² > 0 pushes sigma past the ceiling
  ActorCritic wide(c);
  wide.update(x, 1, 10.0, wide.policy(x, 1), 1.0, x, 1);
  EXPECT_EQ(wide.policy(x, 1).sigma, 50.0);
}

// Algorithm 1 written out densely: every weight and trace touched on every step.
class DenseActorCritic {
 public:
  DenseActorCritic(const ActorCriticConfig& c, int n)
      : c_(c),
        v_(Eigen::VectorXd::Zero(n)),
        wMu_(v_),
        wSigma_(v_),
        eV_(v_),
        eMu_(v_),
        eSigma_(v_) {}

  Eigen::VectorXd features(const int* x, int n) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(v_.size());
    for (int i = 0; i < n; ++i) f[x[i]] = 1.0;
    return f;
  }
  Policy policy(const Eigen::VectorXd& x) const {
    return {wMu_.dot(x),
            std::clamp(std::exp(wSigma_.dot(x)), c_.agent.sigmaFloor, c_.agent.sigmaCeiling)};
  }
  void update(const Eigen::VectorXd& x, double a, const Policy& pi, double r,
              const Eigen::VectorXd& xNext) {
    const double delta = r + c_.agent.gamma * v_.dot(xNext) - v_.dot(x);
    eV_ = (c_.agent.lambdaV * c_.agent.gamma * eV_ + x).cwiseMin(1.0);
    v_ += alpha(c_.agent.alphaV) * delta * eV_;
    eMu_ = c_.agent.lambdaW * eMu_ + (a - pi.mu) * x;
    wMu_ += alpha(c_.agent.alphaMu) * delta * eMu_;
    eSigma_ = c_.agent.lambdaW * eSigma_ + ((a - pi.mu) * (a - pi.mu) - pi.sigma * pi.sigma) * x;
    wSigma_ += alpha(c_.agent.alphaSigma) * delta * eSigma_;
  }
  // the step size per active feature
  double alpha(double numerator) const { return numerator / c_.activeFeatures; }
  ActorCriticConfig c_;
  Eigen::VectorXd v_, wMu_, wSigma_, eV_, eMu_, eSigma_;
};

// Runs the sparse agent and the dense reference side by side on the real task for `steps`
// steps, each in its own task, with the same exploration noise; returns the largest weight gap.
double sparseDenseGap(double traceThreshold, int steps) {
  const Parameters p;
  TileCoder tiles(p.tiles);
  const int m = tiles.numActive();
  ActorCriticConfig c = learnerConfig(p);
  c.agent.traceThreshold = traceThreshold;
  ActorCritic sparse(c);
  DenseActorCritic dense(c, c.numFeatures);

  KinematicArm armS, armD;
  MirrorTask taskS(p.task, armS), taskD(p.task, armD);
  taskS.reset();
  taskD.reset();
  SimulatedEmg emg(p.emg, p.task.trajectory, 5);
  Rng noise(5, RngStream::kAgent);
  std::vector<int> xS(m), xNextS(m), xD(m), xNextD(m);
  double e = emg.signal(0);
  tiles.activeFeatures(e, taskS.normalisedLearnerAngle(), xS.data());
  tiles.activeFeatures(e, taskD.normalisedLearnerAngle(), xD.data());
  for (int t = 0; t < steps; ++t) {
    const double z = noise.normal();
    const double eNext = emg.signal(t + 1);
    const Policy piS = sparse.policy(xS.data(), m);
    const double aS = piS.mu + piS.sigma * z;
    const TaskOutcome outS = taskS.step(t, aS);
    tiles.activeFeatures(eNext, taskS.normalisedLearnerAngle(), xNextS.data());
    sparse.update(xS.data(), m, aS, piS, outS.rewardMdp, xNextS.data(), m);

    const Eigen::VectorXd fD = dense.features(xD.data(), m);
    const Policy piD = dense.policy(fD);
    const double aD = piD.mu + piD.sigma * z;
    const TaskOutcome outD = taskD.step(t, aD);
    tiles.activeFeatures(eNext, taskD.normalisedLearnerAngle(), xNextD.data());
    dense.update(fD, aD, piD, outD.rewardMdp, dense.features(xNextD.data(), m));

    xS.swap(xNextS);
    xD.swap(xNextD);
  }
  return std::max({(sparse.v() - dense.v_).cwiseAbs().maxCoeff(),
                   (sparse.wMu() - dense.wMu_).cwiseAbs().maxCoeff(),
                   (sparse.wSigma() - dense.wSigma_).cwiseAbs().maxCoeff()});
}

TEST(ActorCritic, SparseTracesMatchTheDenseAlgorithmOver1000Steps) {
  EXPECT_LT(sparseDenseGap(AgentParams{}.traceThreshold, 1000), 1e-9);
}

TEST(ActorCritic, ACoarseTraceThresholdIsDetectedByTheDenseComparison) {
  // the comparison above can fail: dropping traces at 1e-2 moves the weights measurably
  EXPECT_GT(sparseDenseGap(1e-2, 1000), 1e-6);
}

// Sparse against dense on random pairs of 6 features, for trace decays at the edges of their
// range: 0 (no traces; the sparse form runs it as 1e-200) and 1 (traces that never decay).
// Accumulating actor traces that never decay let w_sigma run away (to 1e5 here), so the gap is
// taken relative to the largest weight once that exceeds 1.
double randomPairsGap(const ActorCriticConfig& c, int steps) {
  ActorCritic sparse(c);
  DenseActorCritic dense(c, c.numFeatures);
  Rng rng(9, RngStream::kAgent);
  int x[2] = {0, 1}, xNext[2];
  for (int t = 0; t < steps; ++t) {
    xNext[0] = static_cast<int>(rng.below(3));
    xNext[1] = 3 + static_cast<int>(rng.below(3));
    const Policy pi = sparse.policy(x, 2);
    const double a = pi.mu + pi.sigma * rng.normal();
    const double r = rng.uniform() - 0.5;
    sparse.update(x, 2, a, pi, r, xNext, 2);
    const Eigen::VectorXd f = dense.features(x, 2);
    dense.update(f, a, dense.policy(f), r, dense.features(xNext, 2));
    std::copy(xNext, xNext + 2, x);
  }
  const double scale =
      std::max({1.0, dense.v_.cwiseAbs().maxCoeff(), dense.wMu_.cwiseAbs().maxCoeff(),
                dense.wSigma_.cwiseAbs().maxCoeff()});
  return std::max({(sparse.v() - dense.v_).cwiseAbs().maxCoeff(),
                   (sparse.wMu() - dense.wMu_).cwiseAbs().maxCoeff(),
                   (sparse.wSigma() - dense.wSigma_).cwiseAbs().maxCoeff()}) /
         scale;
}

TEST(ActorCritic, SparseTracesMatchTheDenseAlgorithmAtTheEdgesOfTheDecays) {
  ActorCriticConfig c = smallConfig();
  c.numFeatures = 6;
  c.agent.alphaV = 0.05;
  c.agent.alphaMu = c.agent.alphaSigma = 0.005;
  ActorCriticConfig noTraces = c;
  noTraces.agent.lambdaV = noTraces.agent.lambdaW = 0.0;
  EXPECT_LT(randomPairsGap(noTraces, 2000), 1e-9);
  ActorCriticConfig noDiscount = c;
  noDiscount.agent.gamma = 0.0;
  EXPECT_LT(randomPairsGap(noDiscount, 2000), 1e-9);
  ActorCriticConfig fullTraces = c;
  fullTraces.agent.gamma = fullTraces.agent.lambdaV = fullTraces.agent.lambdaW = 1.0;
  EXPECT_LT(randomPairsGap(fullTraces, 2000), 1e-9);
  EXPECT_LT(randomPairsGap(c, 2000), 1e-9);
}

TEST(ActorCritic, DecayedTracesAreDropped) {
  ActorCritic agent(smallConfig());
  const int x[] = {0, 1}, y[] = {2};
  agent.update(x, 2, 0.0, agent.policy(x, 2), 0.0, x, 2);
  EXPECT_EQ(agent.liveTraces(), 2);
  // only feature 2 active from now on: 0.63^k and 0.3^k fall below 1e-12 within 60 steps
  for (int k = 0; k < 80; ++k) agent.update(y, 1, 0.1, agent.policy(y, 1), 0.0, y, 1);
  EXPECT_EQ(agent.liveTraces(), 1);
}

}  // namespace
}  // namespace acrl
