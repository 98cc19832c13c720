#include "core/learning/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {
namespace {

// Longest epoch over which rho^(-k) stays below 1e8, so that P(t) - P(s), scaled back up by
// rho^(-s), keeps at least 8 significant digits of a tiny weight change: the weights then agree
// with the dense algorithm to far better than 1e-12.
int epochLengthFor(double rho) {
  constexpr double kMaxGrowth = 1e8;
  constexpr int kMaxLength = 64;
  int k = 1;
  while (k < kMaxLength && rho > 0.0 && std::pow(rho, -(k + 1)) <= kMaxGrowth) ++k;
  return k;
}

}  // namespace

ActorCritic::ActorCritic(const ActorCriticConfig& config)
    : m_config(config),
      m_rhoV(config.lambdaV * config.gamma),
      m_rhoW(config.lambdaW) {
  if (config.numFeatures <= 0) throw std::invalid_argument("actor-critic: numFeatures must be > 0");
  m_epochLength = std::min(epochLengthFor(m_rhoV), epochLengthFor(m_rhoW));
  const std::size_t k = static_cast<std::size_t>(m_epochLength) + 1;
  m_sumV.assign(k, 0.0);
  m_sumW.assign(k, 0.0);
  for (std::size_t j = 0; j < k; ++j) {
    m_powV.push_back(std::pow(m_rhoV, double(j)));
    m_powW.push_back(std::pow(m_rhoW, double(j)));
    // with rho = 0 the running sums never change, so any finite factor will do
    m_invPowV.push_back(m_powV.back() > 0.0 ? 1.0 / m_powV.back() : 0.0);
    m_invPowW.push_back(m_powW.back() > 0.0 ? 1.0 / m_powW.back() : 0.0);
  }
  m_features.resize(static_cast<std::size_t>(config.numFeatures));
  m_live.reserve(static_cast<std::size_t>(config.numFeatures));
}

inline ActorCritic::Weights ActorCritic::current(const Feature& f) const {
  // sum over the steps since f.stamp of delta·rho^(tau - stamp); exactly 0 if stamp is now.
  // No branch here: whether a feature is up to date is as good as random, and mispredictions
  // would cost more than the arithmetic.
  const double pendingV = m_invPowV[f.stamp] * (m_sumV[m_now] - m_sumV[f.stamp]);
  const double pendingW = m_invPowW[f.stamp] * (m_sumW[m_now] - m_sumW[f.stamp]);
  return {f.v + m_config.alphaV * f.eV * pendingV,
          f.wMu + m_config.alphaMu * f.eMu * pendingW,
          f.wSigma + m_config.alphaSigma * f.eSigma * pendingW};
}

void ActorCritic::bringUpToDate(Feature& f) const {
  const Weights w = current(f);
  f.v = w.v;
  f.wMu = w.wMu;
  f.wSigma = w.wSigma;
  const int age = m_now - f.stamp;
  f.eV *= m_powV[age];
  f.eMu *= m_powW[age];
  f.eSigma *= m_powW[age];
  f.stamp = m_now;
}

Policy ActorCritic::policy(const int* x, int n) const {
  double v = 0.0, wMu = 0.0, wSigma = 0.0;
  for (int i = 0; i < n; ++i) {
    const Weights w = current(m_features[static_cast<std::size_t>(x[i])]);
    v += w.v;
    wMu += w.wMu;
    wSigma += w.wSigma;
  }
  return {wMu, std::clamp(std::exp(wSigma), m_config.sigmaFloor, m_config.sigmaCeiling), v};
}

double ActorCritic::value(const int* x, int n) const {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += current(m_features[static_cast<std::size_t>(x[i])]).v;
  return sum;
}

double ActorCritic::update(const int* x, int n, double a, const Policy& pi, double r,
                           const int* xNext, int nNext) {
  const ActorCriticConfig& c = m_config;
  const double delta = r + c.gamma * value(xNext, nNext) - pi.value;

  // the features of s: bring them to the present, then Algorithm 1's trace and weight updates
  const double gradMu = a - pi.mu;  // the actor traces use the sampled action a
  const double gradSigma = gradMu * gradMu - pi.sigma * pi.sigma;
  const int next = m_now + 1;
  for (int i = 0; i < n; ++i) {
    Feature& f = m_features[static_cast<std::size_t>(x[i])];
    if (f.slot < 0) {  // traces are zero: nothing pending
      f.slot = static_cast<int>(m_live.size());
      m_live.push_back(x[i]);
      f.stamp = m_now;
    }
    bringUpToDate(f);
    f.eV = std::min(1.0, m_rhoV * f.eV + 1.0);
    f.eMu = m_rhoW * f.eMu + gradMu;
    f.eSigma = m_rhoW * f.eSigma + gradSigma;
    f.v += c.alphaV * delta * f.eV;
    f.wMu += c.alphaMu * delta * f.eMu;
    f.wSigma += c.alphaSigma * delta * f.eSigma;
    f.stamp = next;
  }

  // every other live feature's change this step is carried by the running sums
  m_sumV[static_cast<std::size_t>(next)] = m_sumV[static_cast<std::size_t>(m_now)] + delta * m_powV[next];
  m_sumW[static_cast<std::size_t>(next)] = m_sumW[static_cast<std::size_t>(m_now)] + delta * m_powW[next];
  m_now = next;
  if (m_now == m_epochLength) endEpoch();
  return delta;
}

void ActorCritic::endEpoch() {
  const double eps = m_config.traceThreshold;
  std::size_t k = 0;
  while (k < m_live.size()) {
    Feature& f = m_features[static_cast<std::size_t>(m_live[k])];
    bringUpToDate(f);
    f.stamp = 0;
    if (std::abs(f.eV) < eps && std::abs(f.eMu) < eps && std::abs(f.eSigma) < eps) {
      f.eV = f.eMu = f.eSigma = 0.0;
      f.slot = -1;
      m_live[k] = m_live.back();
      m_live.pop_back();
      if (k < m_live.size()) m_features[static_cast<std::size_t>(m_live[k])].slot = static_cast<int>(k);
      continue;  // the entry moved into slot k is visited next
    }
    ++k;
  }
  m_now = 0;
  m_sumV[0] = m_sumW[0] = 0.0;
}

Eigen::VectorXd ActorCritic::collect(double Weights::*member) const {
  Eigen::VectorXd out(m_config.numFeatures);
  for (std::size_t i = 0; i < m_features.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = current(m_features[i]).*member;
  return out;
}

Eigen::VectorXd ActorCritic::v() const { return collect(&Weights::v); }
Eigen::VectorXd ActorCritic::wMu() const { return collect(&Weights::wMu); }
Eigen::VectorXd ActorCritic::wSigma() const { return collect(&Weights::wSigma); }

}  // namespace acrl
