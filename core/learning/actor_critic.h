#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace acrl {

/// Step sizes and trace decays of Algorithm 1 (Mathewson & Pilarski 2017, after Pilarski et al. 2011).
/// The step sizes here are per active feature: the caller passes alpha / m.
struct ActorCriticConfig {
  int numFeatures = 0;       ///< length of every weight and trace vector
  double alphaV = 0.0;       ///< critic step size (0.1 / m by default)
  double alphaMu = 0.0;      ///< actor mean step size (0.01 / m)
  double alphaSigma = 0.0;   ///< actor spread step size (0.01 / m)
  double gamma = 0.9;        ///< discount
  double lambdaV = 0.7;      ///< critic trace decay
  double lambdaW = 0.3;      ///< actor trace decay
  double sigmaFloor = 0.01;  ///< lower bound on sigma
  /// Upper bound on sigma: a numerical guard, not part of Algorithm 1. When feedback swamps the
  /// reward (smear near 1) w_sigma can grow until exp() overflows, and an infinite sigma turns
  /// every weight into NaN. Any bound far above the action clip (0.1 rad) leaves the task as is.
  double sigmaCeiling = 1e3;
  /// A trace entry is dropped once |e_v|, |e_mu| and |e_sigma| all fall below this. The weights
  /// then differ from the dense algorithm's by at most about alpha·|delta|·threshold/(1 - lambda)
  /// per dropped entry: far below 1e-9 for the default.
  double traceThreshold = 1e-12;
};

/// Gaussian policy at one state: a ~ N(mu, sigma^2).
struct Policy {
  double mu = 0.0;
  double sigma = 1.0;
};

/// Continuous-action actor-critic with eligibility traces, exactly Algorithm 1:
///
///   mu = w_mu·x(s),  sigma = clamp(exp(w_sigma·x(s)), sigmaFloor, sigmaCeiling),  a ~ N(mu, sigma)
///   delta   = r + gamma·v·x(s') - v·x(s)
///   e_v     = min(1, lambdaV·gamma·e_v + x(s));              v       += alphaV·delta·e_v
///   e_mu    = lambdaW·e_mu + (a - mu)·x(s);                   w_mu    += alphaMu·delta·e_mu
///   e_sigma = lambdaW·e_sigma + ((a - mu)^2 - sigma^2)·x(s);  w_sigma += alphaSigma·delta·e_sigma
///
/// Features are binary, given as lists of active indices. Only the trace entries that are live
/// (above traceThreshold) are stored and updated, so a step costs O(live entries), not
/// O(numFeatures). Weights and traces start at zero. The live list is preallocated: update()
/// allocates nothing. Not thread-safe; one agent belongs to one run.
class ActorCritic {
 public:
  explicit ActorCritic(const ActorCriticConfig& config);

  /// The policy at the state whose active features are x[0..n).
  Policy policy(const int* x, int n) const;
  /// v·x(s).
  double value(const int* x, int n) const;

  /// One learning update for the transition (s, a, r, s'), where (mu, sigma) is the policy
  /// that sampled a at s. Returns delta.
  double update(const int* x, int n, double a, const Policy& pi, double r, const int* xNext,
                int nNext);

  const Eigen::VectorXd& v() const { return m_v; }
  const Eigen::VectorXd& wMu() const { return m_wMu; }
  const Eigen::VectorXd& wSigma() const { return m_wSigma; }
  /// Number of trace entries now stored.
  int liveTraces() const { return static_cast<int>(m_live.size()); }
  const ActorCriticConfig& config() const { return m_config; }

 private:
  static double dot(const Eigen::VectorXd& w, const int* x, int n);

  // One stored trace entry: the three traces of feature `index`.
  struct Trace {
    int index;
    double critic;  // e_v
    double mu;      // e_mu
    double sigma;   // e_sigma
  };

  ActorCriticConfig m_config;
  Eigen::VectorXd m_v, m_wMu, m_wSigma;
  std::vector<Trace> m_live;     // the live trace entries, in no particular order
  std::vector<int> m_slotOf;     // feature -> position in m_live, or -1
};

}  // namespace acrl
