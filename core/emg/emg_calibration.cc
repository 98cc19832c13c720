#include "core/emg/emg_calibration.h"

#include <cmath>
#include <cstdio>

namespace acrl {
namespace {

std::string twoDecimals(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

struct ReductionName {
  EmgReduction reduction;
  const char* name;
};

// the names in JSON records and on the command line, read and written from one table
constexpr ReductionName kReductionNames[] = {{EmgReduction::kContrast, "contrast"},
                                             {EmgReduction::kPrincipal, "principal"},
                                             {EmgReduction::kMean, "mean"}};

}  // namespace

std::string emgReductionName(EmgReduction reduction) {
  for (const ReductionName& r : kReductionNames)
    if (r.reduction == reduction) return r.name;
  return "mean";
}

std::optional<EmgReduction> parseEmgReduction(const std::string& name) {
  for (const ReductionName& r : kReductionNames)
    if (r.name == name) return r.reduction;
  return std::nullopt;
}

JsonValue EmgCalibration::toJson() const {
  JsonValue json = JsonValue::object();
  JsonValue w = JsonValue::array();
  for (const double v : weights) w.push(v);
  json["weights"] = w;
  json["rest"] = rest;
  json["flex"] = flex;
  json["dead_zone"] = deadZone;
  json["method"] = method;
  json["derived_from"] = derivedFrom;
  json["rest_samples"] = restSamples;
  json["flex_samples"] = flexSamples;
  json["separation"] = separation;
  return json;
}

EmgCalibration EmgCalibration::fromJson(const JsonValue& json) {
  EmgCalibration c;
  try {
    const JsonValue::Array& w = json.at("weights").asArray();
    if (w.size() != c.weights.size())
      throw EmgCalibrationError("EMG calibration: \"weights\" must hold 8 numbers");
    for (std::size_t i = 0; i < w.size(); ++i) c.weights[i] = w[i].asNumber();
    c.rest = json.at("rest").asNumber();
    c.flex = json.at("flex").asNumber();
    c.deadZone = json.at("dead_zone").asNumber();
    c.method = json.at("method").asString();
    c.derivedFrom = json.at("derived_from").asString();
    c.restSamples = static_cast<int>(json.at("rest_samples").asNumber());
    c.flexSamples = static_cast<int>(json.at("flex_samples").asNumber());
    // calibrations stored before the separation was measured have none
    if (json.contains("separation")) c.separation = json.at("separation").asNumber();
  } catch (const JsonError& e) {
    throw EmgCalibrationError(std::string("EMG calibration: ") + e.what());
  }
  if (!std::isfinite(c.rest) || !std::isfinite(c.flex) || !(c.flex > c.rest))
    throw EmgCalibrationError("EMG calibration: flex must be a number above rest");
  if (!(c.deadZone >= 0.0 && c.deadZone < 1.0))
    throw EmgCalibrationError("EMG calibration: dead_zone must be in [0, 1)");
  return c;
}

EmgSeparationError::EmgSeparationError(const EmgCalibration& refused, double minSeparation)
    : EmgCalibrationError("EMG calibration: flexion does not separate from rest (separation d = " +
                          twoDecimals(refused.separation) + ", at least " +
                          twoDecimals(minSeparation) + " needed; rest " +
                          twoDecimals(refused.rest) + ", flexion " + twoDecimals(refused.flex) +
                          " counts); relax fully, then flex the wrist firmly, and calibrate again"),
      m_refused(refused),
      m_minSeparation(minSeparation) {}

}  // namespace acrl
