#pragma once

#include <string>

#include "core/study/parameters.h"

namespace acrl {

/// The arm of sessions people watch when their parameters do not choose one: the
/// Simbody-simulated Nao that the design describes (docs/design.md section 5, The arm). A step
/// costs about 66 µs against the 30 ms control period. Batch runs and sweeps keep Parameters'
/// kinematic ideal servo, the fast alternative.
inline constexpr const char* kLiveArm = "simbody";

/// The parameters of sessions people watch (the studio's live sessions, the studies it runs and
/// the participant's window): Parameters' defaults, with arm = kLiveArm.
Parameters liveDefaults();

/// Reads a parameters file's text for sessions people watch, through the one reader of
/// parameters files (parseParametersText(): key=value lines or a JSON object) onto
/// liveDefaults(): every key the text does not set keeps them, so the arm is Simbody unless the
/// text sets `arm`; an empty text gives liveDefaults(). Throws ParameterError (malformed JSON
/// included) naming `sourceName`, the line and the column.
Parameters liveParameters(const std::string& text, const std::string& sourceName = "parameters");

/// Whether a parameters file's text (as liveParameters() reads it) sets `key`. Lines starting
/// with '#' are comments and set nothing. Throws JsonError for malformed JSON.
bool setsParameter(const std::string& text, const std::string& key);

}  // namespace acrl
