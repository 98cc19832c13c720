#include "core/emg/emg_calibrator.h"

#include <algorithm>
#include <cmath>

#include "core/io/number_format.h"
#include "core/stats/descriptive.h"

namespace acrl {
namespace {

constexpr std::size_t kChannels = myo::kEmgChannels;

std::vector<double> channel(const std::vector<EmgChannels>& features, std::size_t c) {
  std::vector<double> out(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) out[i] = features[i][c];
  return out;
}

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

// median absolute deviation, scaled to estimate a normal sd
double robustSd(const std::vector<double>& v) {
  const double m = median(v);
  std::vector<double> dev(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) dev[i] = std::abs(v[i] - m);
  return 1.4826 * median(std::move(dev));
}

std::optional<EmgChannels> normalised(EmgChannels w) {
  double sum = 0.0;
  for (const double v : w) sum += std::abs(v);
  if (!(sum > 1e-12) || !std::isfinite(sum)) return std::nullopt;
  for (double& v : w) v /= sum;
  return w;
}

// per channel: max(0, median flex - median rest) / spread, spread the pooled robust sd
std::optional<EmgChannels> contrastWeights(const std::vector<EmgChannels>& rest,
                                           const std::vector<EmgChannels>& flex) {
  EmgChannels w{};
  for (std::size_t c = 0; c < kChannels; ++c) {
    const std::vector<double> r = channel(rest, c), f = channel(flex, c);
    const double contrast = median(f) - median(r);
    const double spread = 0.5 * (robustSd(r) + robustSd(f));
    // an almost constant channel must not win on a tiny spread: floor it at 1 count
    w[c] = std::max(0.0, contrast) / std::max(spread, 1.0);
  }
  return normalised(w);
}

// first principal component of all features (power iteration), oriented so flexion reads higher
std::optional<EmgChannels> principalWeights(const std::vector<EmgChannels>& rest,
                                            const std::vector<EmgChannels>& flex) {
  std::vector<EmgChannels> all(rest);
  all.insert(all.end(), flex.begin(), flex.end());
  EmgChannels mean{};
  for (const EmgChannels& x : all)
    for (std::size_t c = 0; c < kChannels; ++c) mean[c] += x[c] / static_cast<double>(all.size());
  double cov[kChannels][kChannels] = {};
  for (const EmgChannels& x : all)
    for (std::size_t i = 0; i < kChannels; ++i)
      for (std::size_t j = 0; j < kChannels; ++j) cov[i][j] += (x[i] - mean[i]) * (x[j] - mean[j]);
  EmgChannels v;
  v.fill(1.0);
  for (int iteration = 0; iteration < 200; ++iteration) {
    EmgChannels next{};
    for (std::size_t i = 0; i < kChannels; ++i)
      for (std::size_t j = 0; j < kChannels; ++j) next[i] += cov[i][j] * v[j];
    const auto n = normalised(next);
    if (!n) return std::nullopt;
    v = *n;
  }
  double contrast = 0.0;
  for (std::size_t c = 0; c < kChannels; ++c)
    contrast += v[c] * (median(channel(flex, c)) - median(channel(rest, c)));
  if (contrast < 0.0)
    for (double& x : v) x = -x;
  return v;
}

std::vector<double> reduced(const EmgCalibration& c, const std::vector<EmgChannels>& features) {
  std::vector<double> out(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) out[i] = c.reduce(features[i]);
  return out;
}

// The least pooled SD (counts) the separation divides by: a quarter of one count, the Myo's
// resolution, so a noiseless synthetic envelope gets a large, finite d instead of a division by 0.
constexpr double kMinPooledSd = 0.25;

// (median flexion - median rest) / pooled robust SD of the reduced activation. Medians and
// MADs, as for the levels: a cue followed late contaminates a phase with the other's samples,
// which would widen a plain SD far more than it moves the levels. Each side needs two samples.
double separation(const std::vector<double>& rest, const std::vector<double>& flex) {
  if (rest.size() < 2 || flex.size() < 2) return 0.0;
  const double r = robustSd(rest), f = robustSd(flex);
  const double pooled = std::sqrt(0.5 * (r * r + f * f));
  return (median(flex) - median(rest)) / std::max(pooled, kMinPooledSd);
}

}  // namespace

EmgCalibrator::EmgCalibrator(const EmgPipelineConfig& config)
    : m_config(config),
      m_frontEnd(config),
      m_skipSamples(static_cast<std::int64_t>(std::ceil(
          std::max(config.onsetSkipS, config.windowMs / 1000.0) * config.sampleRateHz - 1e-9))) {}

void EmgCalibrator::restart() {
  m_frontEnd.reset();
  m_lastKind = -2;
}

void EmgCalibrator::add(const myo::EmgSample& sample, bool flex) {
  addSample(sample, flex ? 1 : 0);
}

void EmgCalibrator::addUnlabelled(const myo::EmgSample& sample) { addSample(sample, -1); }

void EmgCalibrator::addSample(const myo::EmgSample& sample, int kind) {
  m_frontEnd.push(sample);
  if (m_lastKind == -2) {
    m_sinceChange = 0;  // a new stream: the window fills, and a cue has just been given
  } else if (kind != m_lastKind && kind != -1) {
    m_sinceChange = 0;
  }
  m_lastKind = kind;
  // an unlabelled stream only waits for its window to fill
  const std::int64_t skip = kind == -1 ? m_config.windowSamples() : m_skipSamples;
  if (m_sinceChange++ < skip) return;
  m_all.push_back(m_frontEnd.features());
  if (kind == 0) m_rest.push_back(m_frontEnd.features());
  if (kind == 1) m_flex.push_back(m_frontEnd.features());
}

std::optional<EmgChannels> EmgCalibrator::weightsFor(EmgReduction reduction,
                                                     const std::vector<EmgChannels>& rest,
                                                     const std::vector<EmgChannels>& flex) {
  if (rest.empty() || flex.empty()) return std::nullopt;
  switch (reduction) {
    case EmgReduction::kContrast:
      return contrastWeights(rest, flex);
    case EmgReduction::kPrincipal:
      return principalWeights(rest, flex);
    case EmgReduction::kMean:
      return EmgCalibration{}.weights;
  }
  return std::nullopt;
}

EmgCalibration EmgCalibrator::finish(
    const std::vector<EmgChannels>& rest, const std::vector<EmgChannels>& flex,
    const std::optional<std::pair<double, double>>& streamQuantiles,
    const std::string& derivedFrom) const {
  EmgCalibration c;
  c.deadZone = m_config.deadZone;
  c.derivedFrom = derivedFrom;
  c.restSamples = static_cast<int>(rest.size());
  c.flexSamples = static_cast<int>(flex.size());
  const std::string name = emgReductionName(m_config.reduction);
  // the levels: of rest and flexion apart (labels), or of the whole stream (percentiles)
  const auto levels = [&](EmgCalibration& cal) {
    if (streamQuantiles) {
      const std::vector<double> all = reduced(cal, m_all);
      cal.rest = quantile(all, streamQuantiles->first);
      cal.flex = quantile(all, streamQuantiles->second);
    } else {
      const std::vector<double> r = reduced(cal, rest), f = reduced(cal, flex);
      cal.rest = median(r);
      cal.flex = median(f);
      cal.separation = separation(r, f);
    }
    return cal.flex - cal.rest > 1e-9 * std::max(1.0, std::abs(cal.rest));
  };
  if (const auto w = weightsFor(m_config.reduction, rest, flex)) {
    c.weights = *w;
    c.method = name;
    if (levels(c)) return c;
  }
  c.weights = EmgCalibration{}.weights;
  c.method = m_config.reduction == EmgReduction::kMean ? name : "mean (fallback from " + name + ")";
  if (levels(c)) return c;
  throw EmgCalibrationError(
      "EMG calibration: flexion is no stronger than rest on any channel (rest " +
      formatDouble(c.rest) + ", flexion " + formatDouble(c.flex) +
      " counts); check the armband and flex harder");
}

EmgCalibration EmgCalibrator::fromLabels() const {
  if (m_rest.empty() || m_flex.empty())
    throw EmgCalibrationError(
        "EMG calibration: no " + std::string(m_rest.empty() ? "rest" : "flexion") +
        " samples (each cue's first " + formatDouble(m_config.onsetSkipS) + " s are dropped)");
  const EmgCalibration c = finish(m_rest, m_flex, std::nullopt, "labels");
  if (c.separation < m_config.minSeparation) throw EmgSeparationError(c, m_config.minSeparation);
  return c;
}

EmgCalibration EmgCalibrator::fromPercentiles() const {
  constexpr std::size_t kMinSamples = 20;
  if (m_all.size() < kMinSamples)
    throw EmgCalibrationError("EMG calibration: " + std::to_string(m_all.size()) +
                              " usable samples; percentiles need at least " +
                              std::to_string(kMinSamples));
  const double lo = m_config.restPercentile / 100.0, hi = m_config.flexPercentile / 100.0;
  const EmgCalibration mean;
  const std::vector<double> level = reduced(mean, m_all);
  const double restCut = quantile(level, lo), flexCut = quantile(level, hi);
  std::vector<EmgChannels> rest, flex;
  for (std::size_t i = 0; i < m_all.size(); ++i) {
    if (level[i] <= restCut) rest.push_back(m_all[i]);
    if (level[i] >= flexCut) flex.push_back(m_all[i]);
  }
  return finish(rest, flex, std::make_pair(lo, hi),
                "percentiles " + formatDouble(m_config.restPercentile) + ".." +
                    formatDouble(m_config.flexPercentile));
}

}  // namespace acrl

namespace acrl {

EmgCalibration calibrateFromRecording(const EmgRecording& recording,
                                      const EmgPipelineConfig& config, double seconds) {
  const double rate = recording.sampleRateHz();
  const auto end = static_cast<std::int64_t>(std::llround(seconds * rate));
  if (!(seconds > 0.0) || end > recording.spanSamples())
    throw EmgCalibrationError(recording.source + ": calibration needs " + formatDouble(seconds) +
                              " s; the recording holds " +
                              formatDouble(static_cast<double>(recording.spanSamples()) / rate) +
                              " s");
  EmgPipelineConfig c = config;
  c.sampleRateHz = rate;
  EmgCalibrator calibrator(c);
  const bool labelled = !recording.labels.empty();
  for (std::size_t i = 0; i < recording.samples.size() && recording.sampleIndices[i] < end; ++i) {
    if (labelled)
      calibrator.add(recording.samples[i], recording.labels[i] != 0);
    else
      calibrator.addUnlabelled(recording.samples[i]);
  }
  try {
    return labelled ? calibrator.fromLabels() : calibrator.fromPercentiles();
  } catch (const EmgCalibrationError& e) {
    throw EmgCalibrationError(recording.source + ": " + e.what());
  }
}

}  // namespace acrl
