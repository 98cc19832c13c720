#include "core/learning/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {
namespace {

// Longest epoch over which rho^(-k) stays below 1e8. A weight is w0 + k·P with k scaled up by
// up to that much, so w0 and k·P may be up to 1e8 times the change they carry, and keep at
// least 8 significant digits of it: the weights then agree with the dense algorithm to about
// 5e-12 over 1000 steps (the tests allow 1e-9).
int epochLengthFor(double rho) {
  constexpr double kMaxGrowth = 1e8;
  constexpr int kMaxLength = 64;
  int k = 1;
  while (k < kMaxLength && std::pow(rho, -(k + 1)) <= kMaxGrowth) ++k;
  return k;
}

// The scaled traces need rho > 0. A decay of exactly 0 (gamma = 0 or lambda = 0) is run as
// 1e-200: a trace is then 1e-200 of its value one step later, instead of 0, and is dropped at
// the epoch's end, which with such a decay is every step.
double scalableDecay(double rho) { return std::max(rho, 1e-200); }

}  // namespace

ActorCritic::ActorCritic(const ActorCriticConfig& config)
    : m_config(config),
      m_alphaV(config.agent.alphaV / config.activeFeatures),
      m_alphaMu(config.agent.alphaMu / config.activeFeatures),
      m_alphaSigma(config.agent.alphaSigma / config.activeFeatures),
      m_rhoV(scalableDecay(config.agent.lambdaV * config.agent.gamma)),
      m_rhoW(scalableDecay(config.agent.lambdaW)) {
  if (config.numFeatures <= 0) throw std::invalid_argument("actor-critic: numFeatures must be > 0");
  if (config.activeFeatures <= 0)
    throw std::invalid_argument("actor-critic: activeFeatures must be > 0");
  m_epochLength = std::min(epochLengthFor(m_rhoV), epochLengthFor(m_rhoW));
  for (int j = 0; j <= m_epochLength; ++j) {
    m_powV.push_back(std::pow(m_rhoV, double(j)));
    m_powW.push_back(std::pow(m_rhoW, double(j)));
    m_invPowV.push_back(1.0 / m_powV.back());
    m_invPowW.push_back(1.0 / m_powW.back());
  }
  const auto n = static_cast<std::size_t>(config.numFeatures);
  m_features.resize(n);
  m_isLive.assign(n, 0);
  m_live.reserve(n);
}

inline ActorCritic::Weights ActorCritic::current(const Feature& f) const {
  return {f.v0 + f.kV * m_sumV, f.wMu0 + f.kMu * m_sumW, f.wSigma0 + f.kSigma * m_sumW};
}

bool ActorCritic::weightsFinite(const int* x, int n) const {
  // Every weight is w0 + k·P with |w0| and |k| within the bounds kept by update() and
  // endEpoch(): if the bound on |w0| + |k|·|P| is far below the largest double, every weight
  // is finite, whichever features x holds (a NaN anywhere makes the bound NaN, and fails it).
  // The bounds are sums of the changes' sizes, rounded to nearest; their relative error after
  // even 10^8 steps is below 10^-7, well inside the margin of 10^8 to the largest double.
  const WeightBounds b = weightBounds();
  if (b.v + b.wMu + b.wSigma < 1e300) return true;
  // Otherwise each weight, as current() computes it
  for (int i = 0; i < n; ++i) {
    const Weights w = current(m_features[static_cast<std::size_t>(x[i])]);
    if (!std::isfinite(w.v) || !std::isfinite(w.wMu) || !std::isfinite(w.wSigma)) return false;
  }
  return true;
}

ActorCritic::WeightBounds ActorCritic::weightBounds() const {
  return {m_bounds.v0 + m_bounds.kV * std::abs(m_sumV),
          m_bounds.wMu0 + m_bounds.kMu * std::abs(m_sumW),
          m_bounds.wSigma0 + m_bounds.kSigma * std::abs(m_sumW)};
}

Policy ActorCritic::policy(const int* x, int n) const {
  // sum w = sum w0 + P·sum k, for each of the three weight vectors
  double v0 = 0.0, kV = 0.0, wMu0 = 0.0, kMu = 0.0, wSigma0 = 0.0, kSigma = 0.0;
  for (int i = 0; i < n; ++i) {
    const Feature& f = m_features[static_cast<std::size_t>(x[i])];
    v0 += f.v0;
    kV += f.kV;
    wMu0 += f.wMu0;
    kMu += f.kMu;
    wSigma0 += f.wSigma0;
    kSigma += f.kSigma;
  }
  const double mu = wMu0 + kMu * m_sumW;
  const double wSigma = wSigma0 + kSigma * m_sumW;
  return {mu, std::clamp(std::exp(wSigma), m_config.agent.sigmaFloor, m_config.agent.sigmaCeiling),
          v0 + kV * m_sumV};
}

double ActorCritic::value(const int* x, int n) const {
  double v0 = 0.0, kV = 0.0;
  for (int i = 0; i < n; ++i) {
    const Feature& f = m_features[static_cast<std::size_t>(x[i])];
    v0 += f.v0;
    kV += f.kV;
  }
  return v0 + kV * m_sumV;
}

double ActorCritic::update(const int* x, int n, double a, const Policy& pi, double r,
                           const int* xNext, int nNext) {
  const double delta = r + m_config.agent.gamma * value(xNext, nNext) - pi.value;

  // P(now + 1): this step's change, for every feature with traces, the ones of s included
  const int next = m_now + 1;
  const double nowV = m_sumV, nowW = m_sumW;
  m_sumV = nowV + delta * m_powV[static_cast<std::size_t>(next)];
  m_sumW = nowW + delta * m_powW[static_cast<std::size_t>(next)];

  // the features of s get their new traces, scaled by rho^(-(now + 1)):
  //   critic  e_v = 1, so k_v = alphaV·rho^(-(now+1)) whatever it was;
  //   actor   e += (a - mu)·x(s) and ((a - mu)^2 - sigma^2)·x(s) (after the decay that the
  //           scaling already carries), so k_mu and k_sigma grow by the same amount for each.
  // w0 -= (k_new - k_old)·P(now) keeps every weight as it was before this step's delta.
  const double gradMu = a - pi.mu;  // the actor traces use the sampled action a
  const double gradSigma = gradMu * gradMu - pi.sigma * pi.sigma;
  const double kV = m_alphaV * m_invPowV[static_cast<std::size_t>(next)];
  const double dkMu = m_alphaMu * gradMu * m_invPowW[static_cast<std::size_t>(next)];
  const double dkSigma = m_alphaSigma * gradSigma * m_invPowW[static_cast<std::size_t>(next)];
  const double dMu0 = dkMu * nowW, dSigma0 = dkSigma * nowW;
  // the bounds on |w0| and |k| of every feature (weightsFinite()): the features of s change by
  // these amounts, |f.kV - kV| being at most the bound on |f.kV| plus |kV|
  m_bounds.kV += std::abs(kV);
  m_bounds.v0 += m_bounds.kV * std::abs(nowV);
  m_bounds.wMu0 += std::abs(dMu0);
  m_bounds.kMu += std::abs(dkMu);
  m_bounds.wSigma0 += std::abs(dSigma0);
  m_bounds.kSigma += std::abs(dkSigma);
  Feature* const features = m_features.data();
  unsigned char* const isLive = m_isLive.data();
  for (int i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(x[i]);
    if (!isLive[j]) {
      isLive[j] = 1;
      m_live.push_back(x[i]);
    }
    Feature& f = features[j];
    f.v0 += (f.kV - kV) * nowV;
    f.kV = kV;
    f.wMu0 -= dMu0;
    f.kMu += dkMu;
    f.wSigma0 -= dSigma0;
    f.kSigma += dkSigma;
  }

  m_now = next;
  if (m_now == m_epochLength) endEpoch();
  return delta;
}

void ActorCritic::endEpoch() {
  // bring every live feature up to date, P back to 0, and rescale its traces to the new epoch;
  // a trace is dropped once all three |e| = |k| / alpha are at or below the threshold
  // (a step size of 0 leaves k at 0, which never holds a feature back)
  const double decayV = m_powV[static_cast<std::size_t>(m_now)];
  const double decayW = m_powW[static_cast<std::size_t>(m_now)];
  const double threshold = m_config.agent.traceThreshold;
  const double dropV = m_alphaV * threshold;
  const double dropMu = m_alphaMu * threshold;
  const double dropSigma = m_alphaSigma * threshold;
  // the kept entries are compacted in place, in order, without a branch on the drop (which
  // falls on about one entry in four, unpredictably)
  int* const live = m_live.data();
  unsigned char* const isLive = m_isLive.data();
  Feature* const features = m_features.data();
  const std::size_t count = m_live.size();
  std::size_t kept = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const int index = live[k];
    Feature& f = features[static_cast<std::size_t>(index)];
    const Weights w = current(f);
    const double kV = f.kV * decayV, kMu = f.kMu * decayW, kSigma = f.kSigma * decayW;
    const bool keep =
        std::abs(kV) > dropV || std::abs(kMu) > dropMu || std::abs(kSigma) > dropSigma;
    f = {w.v, keep ? kV : 0.0, w.wMu, keep ? kMu : 0.0, w.wSigma, keep ? kSigma : 0.0};
    live[kept] = index;
    isLive[index] = keep ? 1 : 0;
    kept += keep ? 1 : 0;
  }
  m_live.resize(kept);
  // w0 takes up k·P, and k is scaled by the decay (at most 1) or dropped
  m_bounds.v0 += m_bounds.kV * std::abs(m_sumV);
  m_bounds.wMu0 += m_bounds.kMu * std::abs(m_sumW);
  m_bounds.wSigma0 += m_bounds.kSigma * std::abs(m_sumW);
  m_bounds.kV *= decayV;
  m_bounds.kMu *= decayW;
  m_bounds.kSigma *= decayW;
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
