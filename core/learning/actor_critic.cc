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
  for (int j = 0; j <= m_epochLength; ++j) {
    m_powV.push_back(std::pow(m_rhoV, double(j)));
    m_powW.push_back(std::pow(m_rhoW, double(j)));
    // with rho = 0 a trace never outlives its step, so the scale is never read back
    m_invPowV.push_back(m_powV.back() > 0.0 ? 1.0 / m_powV.back() : 0.0);
    m_invPowW.push_back(m_powW.back() > 0.0 ? 1.0 / m_powW.back() : 0.0);
  }
  const auto n = static_cast<std::size_t>(config.numFeatures);
  m_features.resize(n);
  m_slot.assign(n, -1);
  m_live.reserve(n);
}

inline ActorCritic::Weights ActorCritic::current(const Feature& f) const {
  // the pending change alpha·e(s)·rho^(-s)·(P(now) - P(s)); exactly 0 for a fresh feature
  const double pendingV = m_sumV - f.sumV;
  const double pendingW = m_sumW - f.sumW;
  return {f.v + m_config.alphaV * f.eV * pendingV,
          f.wMu + m_config.alphaMu * f.eMu * pendingW,
          f.wSigma + m_config.alphaSigma * f.eSigma * pendingW};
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

  // P(now + 1) carries this step's change for every live feature not in x(s)
  const int next = m_now + 1;
  const double sumV = m_sumV + delta * m_powV[next];
  const double sumW = m_sumW + delta * m_powW[next];

  // the features of s get Algorithm 1's updates explicitly; stored traces are scaled by
  // rho^(-now), so rho^(now + 1) turns one into the decayed trace rho·e
  const double gradMu = a - pi.mu;  // the actor traces use the sampled action a
  const double gradSigma = gradMu * gradMu - pi.sigma * pi.sigma;
  const double decayV = m_powV[next], decayW = m_powW[next];
  const double scaleV = m_invPowV[next], scaleW = m_invPowW[next];
  // loop invariants in locals: the stores below could alias members as far as the compiler knows
  const double alphaV = c.alphaV, alphaMu = c.alphaMu, alphaSigma = c.alphaSigma;
  const double stepV = alphaV * delta, stepMu = alphaMu * delta, stepSigma = alphaSigma * delta;
  const double nowV = m_sumV, nowW = m_sumW;
  Feature* const features = m_features.data();
  int* const slots = m_slot.data();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(x[i]);
    if (slots[k] < 0) {
      slots[k] = static_cast<int>(m_live.size());
      m_live.push_back(x[i]);
    }
    Feature& f = features[k];
    const double pendingV = nowV - f.sumV, pendingW = nowW - f.sumW;  // as current()
    const double eV = std::min(1.0, decayV * f.eV + 1.0);
    const double eMu = decayW * f.eMu + gradMu;
    const double eSigma = decayW * f.eSigma + gradSigma;
    f.v += alphaV * f.eV * pendingV + stepV * eV;
    f.wMu += alphaMu * f.eMu * pendingW + stepMu * eMu;
    f.wSigma += alphaSigma * f.eSigma * pendingW + stepSigma * eSigma;
    f.eV = eV * scaleV;
    f.eMu = eMu * scaleW;
    f.eSigma = eSigma * scaleW;
    f.sumV = sumV;
    f.sumW = sumW;
  }

  m_sumV = sumV;
  m_sumW = sumW;
  m_now = next;
  if (m_now == m_epochLength) endEpoch();
  return delta;
}

void ActorCritic::endEpoch() {
  // bring every live feature up to date and rescale its traces to the new epoch
  const double eps = m_config.traceThreshold;
  const double decayV = m_powV[m_now], decayW = m_powW[m_now];
  std::size_t k = 0;
  while (k < m_live.size()) {
    const auto index = static_cast<std::size_t>(m_live[k]);
    Feature& f = m_features[index];
    const Weights w = current(f);
    f = {w.v, w.wMu, w.wSigma, f.eV * decayV, f.eMu * decayW, f.eSigma * decayW, 0.0, 0.0};
    if (std::abs(f.eV) < eps && std::abs(f.eMu) < eps && std::abs(f.eSigma) < eps) {
      f.eV = f.eMu = f.eSigma = 0.0;
      m_slot[index] = -1;
      m_live[k] = m_live.back();
      m_live.pop_back();
      if (k < m_live.size()) m_slot[static_cast<std::size_t>(m_live[k])] = static_cast<int>(k);
      continue;  // the entry moved into place k is visited next
    }
    ++k;
  }
  m_now = 0;
  m_sumV = m_sumW = 0.0;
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
