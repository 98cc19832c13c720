#include "core/learning/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {

ActorCritic::ActorCritic(const ActorCriticConfig& config)
    : m_config(config),
      m_v(Eigen::VectorXd::Zero(config.numFeatures)),
      m_wMu(Eigen::VectorXd::Zero(config.numFeatures)),
      m_wSigma(Eigen::VectorXd::Zero(config.numFeatures)),
      m_slotOf(static_cast<std::size_t>(std::max(config.numFeatures, 0)), -1) {
  if (config.numFeatures <= 0) throw std::invalid_argument("actor-critic: numFeatures must be > 0");
  m_live.reserve(static_cast<std::size_t>(config.numFeatures));
}

double ActorCritic::dot(const Eigen::VectorXd& w, const int* x, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += w[x[i]];
  return sum;
}

Policy ActorCritic::policy(const int* x, int n) const {
  Policy pi;
  pi.mu = dot(m_wMu, x, n);
  pi.sigma = std::clamp(std::exp(dot(m_wSigma, x, n)), m_config.sigmaFloor, m_config.sigmaCeiling);
  return pi;
}

double ActorCritic::value(const int* x, int n) const { return dot(m_v, x, n); }

double ActorCritic::update(const int* x, int n, double a, const Policy& pi, double r,
                           const int* xNext, int nNext) {
  const ActorCriticConfig& c = m_config;
  const double delta = r + c.gamma * value(xNext, nNext) - value(x, n);

  // decay every live trace
  const double decayV = c.lambdaV * c.gamma;
  for (Trace& e : m_live) {
    e.critic *= decayV;
    e.mu *= c.lambdaW;
    e.sigma *= c.lambdaW;
  }

  // add x(s): the actor traces use the sampled action a
  const double gradMu = a - pi.mu;
  const double gradSigma = gradMu * gradMu - pi.sigma * pi.sigma;
  for (int i = 0; i < n; ++i) {
    int& slot = m_slotOf[static_cast<std::size_t>(x[i])];
    if (slot < 0) {
      slot = static_cast<int>(m_live.size());
      m_live.push_back({x[i], 0.0, 0.0, 0.0});
    }
    Trace& e = m_live[static_cast<std::size_t>(slot)];
    e.critic = std::min(1.0, e.critic + 1.0);
    e.mu += gradMu;
    e.sigma += gradSigma;
  }

  // weight updates over the live entries; drop the ones that have decayed away
  const double stepV = c.alphaV * delta;
  const double stepMu = c.alphaMu * delta;
  const double stepSigma = c.alphaSigma * delta;
  const double eps = c.traceThreshold;
  std::size_t k = 0;
  while (k < m_live.size()) {
    Trace& e = m_live[k];
    m_v[e.index] += stepV * e.critic;
    m_wMu[e.index] += stepMu * e.mu;
    m_wSigma[e.index] += stepSigma * e.sigma;
    if (std::abs(e.critic) < eps && std::abs(e.mu) < eps && std::abs(e.sigma) < eps) {
      m_slotOf[static_cast<std::size_t>(e.index)] = -1;
      if (k + 1 != m_live.size()) {
        e = m_live.back();
        m_slotOf[static_cast<std::size_t>(e.index)] = static_cast<int>(k);
      }
      m_live.pop_back();
      continue;  // the entry moved into slot k is visited next
    }
    ++k;
  }
  return delta;
}

}  // namespace acrl
