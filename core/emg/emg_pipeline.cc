#include "core/emg/emg_pipeline.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace acrl {
namespace {

const EmgPipelineConfig& validated(const EmgPipelineConfig& config) {
  config.validate();
  return config;
}

}  // namespace

int EmgPipelineConfig::windowSamples() const {
  return std::max(1, static_cast<int>(std::lround(windowMs * sampleRateHz / 1000.0)));
}

void EmgPipelineConfig::validate() const {
  const auto check = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("EMG pipeline: ") + what);
  };
  check(sampleRateHz > 0.0 && std::isfinite(sampleRateHz), "the sample rate must be positive");
  check(highPassHz >= 0.0 && highPassHz < sampleRateHz / 2.0,
        "the high-pass cut-off must be in [0, sample rate / 2) Hz");
  check(windowMs > 0.0 && windowMs <= 10000.0, "the window must be in (0, 10000] ms");
  check(deadZone >= 0.0 && deadZone < 1.0, "the dead zone must be in [0, 1)");
  check(stepMs > 0.0 && stepMs <= 10000.0, "the step must be in (0, 10000] ms");
  check(onsetSkipS >= 0.0 && std::isfinite(onsetSkipS), "the onset skip must be >= 0 s");
  check(restPercentile >= 0.0 && flexPercentile <= 100.0 && restPercentile < flexPercentile,
        "the percentiles must satisfy 0 <= rest < flex <= 100");
  check(minSeparation >= 0.0 && std::isfinite(minSeparation),
        "the least separation must be a number >= 0");
}

JsonValue EmgPipelineConfig::toJson() const {
  JsonValue json = JsonValue::object();
  json["sample_rate_hz"] = sampleRateHz;
  json["high_pass_hz"] = highPassHz;
  json["statistic"] = statistic == EmgWindowStatistic::kMav ? "mav" : "rms";
  json["window_ms"] = windowMs;
  json["reduction"] = emgReductionName(reduction);
  json["dead_zone"] = deadZone;
  json["step_ms"] = stepMs;
  json["onset_skip_s"] = onsetSkipS;
  json["rest_percentile"] = restPercentile;
  json["flex_percentile"] = flexPercentile;
  json["min_separation"] = minSeparation;
  return json;
}

EmgPipeline::EmgPipeline(const EmgPipelineConfig& config, const EmgCalibration& calibration)
    : m_config(validated(config)),
      m_calibration(calibration),
      m_highPass(config.highPassHz, config.sampleRateHz),
      m_window(config.statistic, config.windowSamples()) {}

double EmgPipeline::push(const myo::EmgSample& sample) {
  m_highPass.apply(sample, m_filtered);
  m_window.push(m_filtered, m_features);
  m_activation = m_calibration.reduce(m_features);
  m_value = m_calibration.normalise(m_activation);
  return m_value;
}

void EmgPipeline::reset() {
  m_highPass.reset();
  m_window.reset();
  m_features = {};
  m_activation = 0.0;
  m_value = 0.0;
}

}  // namespace acrl
