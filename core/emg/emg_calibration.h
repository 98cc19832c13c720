#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "core/emg/high_pass_filter.h"
#include "core/io/json.h"

namespace acrl {

/// How the eight channels are reduced to one activation (stage 4).
enum class EmgReduction {
  kContrast,   ///< weights ∝ max(0, flex − rest) / spread per channel, from calibration
  kPrincipal,  ///< the first principal component of the calibration features
  kMean,       ///< the mean of the channels (also the fallback)
};

/// "contrast", "principal", "mean"; parseEmgReduction returns nullopt for other names.
std::string emgReductionName(EmgReduction reduction);
std::optional<EmgReduction> parseEmgReduction(const std::string& name);

/// A calibration that cannot be made or read: no rest or no flexion data, flexion no stronger
/// than rest, flexion that does not separate from rest (EmgSeparationError), or a malformed
/// stored calibration.
class EmgCalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What calibration learned, applied by stages 4 and 5: the channel weights, the activation
/// at rest and at flexion, and the dead zone. Stored with a run (toJson), so the run can be
/// reproduced. The default is the uncalibrated pipeline: the channel mean, 0 at rest and
/// kDefaultFlex counts at flexion.
struct EmgCalibration {
  /// Flexion level of the uncalibrated pipeline (counts of the window statistic): a moderate
  /// contraction on the Myo's int8 scale.
  static constexpr double kDefaultFlex = 32.0;

  EmgChannels weights = {0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125};
  double rest = 0.0;                    ///< activation at rest (counts)
  double flex = kDefaultFlex;           ///< activation at flexion (counts), > rest
  double deadZone = 0.0;                ///< normalised values below it read as 0, in [0, 1)
  std::string method = "uncalibrated";  ///< the reduction used, and any fallback taken
  std::string derivedFrom = "default";  ///< "labels", "percentiles P..Q", or "default"
  int restSamples = 0;                  ///< samples the rest level was taken from
  int flexSamples = 0;                  ///< samples the flexion level was taken from
  /// How far flexion stands out from rest: d = (mean flexion − mean rest) / pooled SD of the
  /// reduced activation over the calibration's rest and flexion samples (Cohen's d); 0 where
  /// it was not measured (percentiles, the default).
  double separation = 0.0;

  /// Stage 4: the weighted sum of the channels' window statistics (counts).
  double reduce(const EmgChannels& features) const {
    double e = 0.0;
    for (std::size_t c = 0; c < features.size(); ++c) e += weights[c] * features[c];
    return e;
  }
  /// Stage 5: u = (e - rest) / (flex - rest) clipped to [0, 1]; then u <= deadZone gives 0,
  /// and above it (u - deadZone) / (1 - deadZone), so the output stays continuous and reaches 1.
  double normalise(double activation) const {
    double u = (activation - rest) / (flex - rest);
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    return u <= deadZone ? 0.0 : (u - deadZone) / (1.0 - deadZone);
  }

  JsonValue toJson() const;
  /// Reads toJson()'s form. Throws EmgCalibrationError for a missing or invalid field.
  static EmgCalibration fromJson(const JsonValue& json);
};

/// A calibration refused because its flexion does not separate from rest: its separation is
/// below EmgPipelineConfig::minSeparation. refused() holds what was measured (weights, levels,
/// separation), for a message that says what to do.
class EmgSeparationError : public EmgCalibrationError {
 public:
  EmgSeparationError(const EmgCalibration& refused, double minSeparation);
  const EmgCalibration& refused() const { return m_refused; }
  double minSeparation() const { return m_minSeparation; }

 private:
  EmgCalibration m_refused;
  double m_minSeparation;
};

}  // namespace acrl
