#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/learning/agent_params.h"

namespace acrl {

/// What an agent is built from: its feature space and its settings.
struct ActorCriticConfig {
  int numFeatures = 0;     ///< length of every weight and trace vector
  int activeFeatures = 1;  ///< m, the features active in every state: step sizes are alpha / m
  AgentParams agent;
};

/// The agent's view of one state: its Gaussian policy a ~ N(mu, sigma^2), and the critic's value
/// v·x(s), which the update needs and which is cheapest to compute in the same pass.
struct Policy {
  double mu = 0.0;
  double sigma = 1.0;
  double value = 0.0;
};

/// Continuous-action actor-critic with eligibility traces, exactly Algorithm 1:
///
///   mu = w_mu·x(s),  sigma = clamp(exp(w_sigma·x(s)), sigmaFloor, sigmaCeiling),  a ~ N(mu, sigma)
///   delta   = r + gamma·v·x(s') - v·x(s)
///   e_v     = min(1, lambdaV·gamma·e_v + x(s));              v       += alphaV·delta·e_v
///   e_mu    = lambdaW·e_mu + (a - mu)·x(s);                   w_mu    += alphaMu·delta·e_mu
///   e_sigma = lambdaW·e_sigma + ((a - mu)^2 - sigma^2)·x(s);  w_sigma += alphaSigma·delta·e_sigma
///
/// Features are binary, given as lists of active indices.
///
/// Sparse traces. Written out, every step touches every weight. But a trace only decays,
/// e(t) = rho·e(t-1), except on the steps its feature is active (rho = lambdaV·gamma for the
/// critic, lambdaW for the actor). Scale it to the start of a short epoch, E = e·rho^(-t), and
/// keep the running sum P(t) = sum_{tau<=t} delta_tau·rho^tau over the epoch: then every weight
/// is an affine function of P,
///   w(t) = w0 + k·P(t),   k = alpha·E,
/// in which w0 and k change only on the steps the feature is active. On such a step, setting the
/// new trace gives a new k, and w0 takes up the difference, w0 -= (k_new - k_old)·P(t-1), so that
/// the present step's own change alpha·delta·e arrives through P(t) like everyone else's. So the
/// update of a feature of s is a handful of additions, and v·x(s) = sum w0 + P·sum k is a pair of
/// sums. At the end of each epoch (short enough that rho^(-t) stays well inside double range),
/// every feature with traces is brought up to date, w0 = w0 + k·P, k = k·rho^L, and dropped once
/// |e_v|, |e_mu| and |e_sigma| have all decayed below traceThreshold. A step thus costs O(m)
/// plus O(live entries / epoch length), not O(numFeatures), and gives the dense algorithm's
/// weights to rounding (the tests check 1e-9 over 1000 steps).
///
/// Since features are binary and e_v >= 0, the replacing critic trace is exactly 1 on every
/// step its feature is active.
///
/// Nothing is allocated after construction. Not thread-safe; one agent belongs to one run.
class ActorCritic {
 public:
  /// Throws std::invalid_argument if numFeatures <= 0 or activeFeatures <= 0.
  explicit ActorCritic(const ActorCriticConfig& config);

  /// The policy and value at the state whose active features are x[0..n).
  Policy policy(const int* x, int n) const;
  /// v·x(s).
  double value(const int* x, int n) const;

  /// One learning update for the transition (s, a, r, s'), where `pi` is policy(x) at the
  /// present weights, the one that sampled a. Returns delta.
  double update(const int* x, int n, double a, const Policy& pi, double r, const int* xNext,
                int nNext);

  /// Whether the three weights of the features x[0..n) are finite, for the divergence check
  /// of every step: O(1) while bounds on every feature's w0 and k (kept as they change) show
  /// that no weight can be infinite or NaN, O(n) after that.
  bool weightsFinite(const int* x, int n) const;
  /// Upper bounds on |v|, |w_mu| and |w_sigma| of every feature, kept in O(1) a step (NaN
  /// once a change was): |w0| + |k|·|P| of the bounds on |w0| and |k|, which grow by the size
  /// of each change (to rounding).
  struct WeightBounds {
    double v, wMu, wSigma;
  };
  WeightBounds weightBounds() const;

  /// The current weight vectors (computed on demand: for tests and inspection).
  Eigen::VectorXd v() const;
  Eigen::VectorXd wMu() const;
  Eigen::VectorXd wSigma() const;
  /// Number of features whose traces are stored (active within the last few epochs).
  int liveTraces() const { return static_cast<int>(m_live.size()); }
  /// Steps per bookkeeping epoch.
  int epochLength() const { return m_epochLength; }
  const ActorCriticConfig& config() const { return m_config; }

 private:
  // One feature's three weights as w = w0 + k·P(now): k = alpha·(trace scaled to the epoch's
  // start), with P the critic's running sum for v and the actor's for w_mu and w_sigma.
  // Aligned to one cache line, which the policy's pass reads as three pairs.
  struct alignas(64) Feature {
    double v0 = 0.0, kV = 0.0;
    double wMu0 = 0.0, kMu = 0.0;
    double wSigma0 = 0.0, kSigma = 0.0;
  };
  struct Weights {
    double v, wMu, wSigma;
  };

  inline Weights current(const Feature& f) const;  // weights as of the present step
  void endEpoch();
  Eigen::VectorXd collect(double Weights::*member) const;

  ActorCriticConfig m_config;
  double m_alphaV, m_alphaMu, m_alphaSigma;  // per active feature: alpha / m
  double m_rhoV, m_rhoW;                     // per-step trace decays: lambdaV·gamma and lambdaW
  int m_epochLength = 1;
  int m_now = 0;                             // steps taken in this epoch
  double m_sumV = 0.0, m_sumW = 0.0;         // P(now) = sum_{tau<=now} delta_tau·rho^tau
  std::vector<double> m_powV, m_powW;        // rho^k, k = 0..epoch length
  std::vector<double> m_invPowV, m_invPowW;  // rho^(-k)
  std::vector<Feature> m_features;
  std::vector<unsigned char> m_isLive;  // feature -> 1 if it is in m_live
  std::vector<int> m_live;              // features with stored traces
  // upper bounds on |w0| and |k| over all features, for weightsFinite()
  struct Bounds {
    double v0 = 0.0, kV = 0.0, wMu0 = 0.0, kMu = 0.0, wSigma0 = 0.0, kSigma = 0.0;
  };
  Bounds m_bounds;
};

}  // namespace acrl
