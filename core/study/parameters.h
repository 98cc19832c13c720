#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/json.h"
#include "core/learning/agent_params.h"
#include "core/learning/tile_coder.h"
#include "core/signals/feedback_trace.h"
#include "core/signals/simulated_emg.h"
#include "core/signals/simulated_trainer.h"
#include "core/study/display_config.h"
#include "core/task/mirror_task.h"

namespace acrl {

/// Every setting of a run, with the defaults of docs/design.md, "Parameters". Recorded with each
/// run, and readable back from that record: a run is a deterministic function of these, its seed
/// and its input streams.
struct Parameters {
  std::int64_t steps = 10400;     ///< 13 windows of 800
  double stepMs = 30.0;           ///< control period (about 33 Hz)
  int maeTailSteps = 5000;        ///< MAE is taken over the last this many steps
  std::string arm = "kinematic";  ///< "kinematic" (ideal servo) or "simbody" (physics)
  std::string armModel;           ///< robot model file for the simbody arm; empty: built-in Nao

  MirrorTaskConfig task;
  TileCoderConfig tiles;
  AgentParams agent;  ///< the learner's settings, with the paper's defaults
  SimulatedEmgConfig emg;
  FeedbackConfig feedback;
  TrainerConfig trainer;
  DisplayConfig display;  ///< what the participant's window shows

  /// Sets one parameter from text, by its key (see keys()). Throws ParameterError for an unknown
  /// key or a value that does not parse; range checks are validate()'s job.
  void set(const std::string& key, const std::string& value);
  /// The value of one parameter as text. Throws ParameterError for an unknown key.
  std::string get(const std::string& key) const;
  /// Every key, in a fixed order.
  static std::vector<std::string> keys();

  /// "key=value" lines, one per parameter, in keys() order.
  std::string toKeyValue() const;
  /// Reads toKeyValue()'s format; blank lines and lines starting with '#' are skipped, and keys
  /// not given keep their defaults. Throws ParameterError naming the line and column (a key
  /// given twice: both lines). Files go through readParametersFile() instead.
  static Parameters fromKeyValue(const std::string& text);
  /// A JSON object with one member per key; numbers as numbers.
  JsonValue toJson() const;
  /// Reads toJson()'s format. Throws ParameterError (naming the line where the value was
  /// parsed from text).
  static Parameters fromJson(const JsonValue& json);

  /// Every range problem, as "key: reason" lines; empty when the parameters are usable.
  std::vector<std::string> validate() const;

  bool operator==(const Parameters& other) const { return toKeyValue() == other.toKeyValue(); }
  bool operator!=(const Parameters& other) const { return !(*this == other); }
};

/// An unknown parameter key or an unreadable value.
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The two formats of a parameters file: key=value lines (the parameters.txt that batch
/// writes) and a JSON object (what a study database records for each run).
enum class ParametersFormat { kKeyValue, kJson };
/// kJson when the first character other than white space (after a UTF-8 byte-order mark) is
/// '{', else kKeyValue.
ParametersFormat detectParametersFormat(std::string_view text);

/// THE reader of a parameters file, in either format: acrl-cli batch --params, acrl-studio
/// --params (through liveParameters()) and every other command that takes one use it. Each key
/// the text sets replaces that of `defaults`; the others keep it. A UTF-8 byte-order mark is
/// skipped. Throws ParameterError "<sourceName> line L, column C: ..." for malformed JSON, a
/// JSON value that is not an object, an unknown key, a value that does not parse, and a key
/// given twice (naming both lines). Range checks are Parameters::validate()'s.
Parameters parseParametersText(std::string_view text, const std::string& sourceName,
                               const Parameters& defaults = Parameters());
/// Reads the file at `path` and parses it as parseParametersText() does, with the path as the
/// source name. Throws FileError if it cannot be read, ParameterError.
Parameters readParametersFile(const std::string& path, const Parameters& defaults = Parameters());

}  // namespace acrl
