#include "core/study/parameters.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {
namespace {

// One parameter: its key and typed access into a Parameters. Both serialisers and set/get go
// through this one table, so a new parameter is added in one place.
struct Field {
  const char* key;
  std::function<std::string(const Parameters&)> get;
  std::function<bool(Parameters&, const std::string&)> set;  // false: value does not parse
  std::function<JsonValue(const Parameters&)> json;
  bool isReal = false;  // a double: must be finite
};

template <typename T>
bool parseInto(T& target, const std::string& text) {
  if constexpr (std::is_same_v<T, double>) {
    const auto v = parseDouble(text);
    if (!v) return false;
    target = *v;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1")
      target = true;
    else if (text == "false" || text == "0")
      target = false;
    else
      return false;
  } else if constexpr (std::is_same_v<T, std::string>) {
    // A name (the arm model, a condition): no control characters, which a key=value line could not
    // hold and give back unchanged (a trailing carriage return is the line's own).
    for (const char c : text)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
    target = text;
  } else if constexpr (std::is_same_v<T, Punishment>) {
    return parsePunishment(text, target);
  } else if constexpr (std::is_same_v<T, TrajectoryKind>) {
    return parseTrajectoryKind(text, target);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
      const auto v = parseDouble(item);
      if (!v) return false;
      values.push_back(*v + 0.0);  // -0 is 0, as a JSON record gives it back
    }
    target = values;
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    std::vector<int> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
      const auto v = parseInt(item);
      if (!v || *v < INT32_MIN || *v > INT32_MAX) return false;
      values.push_back(static_cast<int>(*v));
    }
    target = values;
  } else {
    // Within the type, and within 2^53, so that the JSON record (a double) gives it back exactly.
    constexpr std::int64_t kExactInJson = std::int64_t{1} << 53;
    const auto v = parseInt(text);
    if (!v || *v < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
        *v > static_cast<std::int64_t>(std::numeric_limits<T>::max()) || *v > kExactInJson ||
        *v < -kExactInJson)
      return false;
    target = static_cast<T>(*v);
  }
  return true;
}

template <typename T>
std::string toText(const T& value) {
  if constexpr (std::is_same_v<T, double>) {
    return formatDouble(value);
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, Punishment>) {
    return punishmentName(value);
  } else if constexpr (std::is_same_v<T, TrajectoryKind>) {
    return trajectoryKindName(value);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? "," : "") + formatDouble(value[i]);
    return out;
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? "," : "") + std::to_string(value[i]);
    return out;
  } else {
    return std::to_string(value);
  }
}

template <typename T>
JsonValue toJsonValue(const T& value) {
  if constexpr (std::is_same_v<T, std::vector<int>> || std::is_same_v<T, std::vector<double>>) {
    JsonValue list = JsonValue::array();
    for (auto v : value) list.push(v);
    return list;
  } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool>) {
    return JsonValue(value);
  } else if constexpr (std::is_same_v<T, Punishment>) {
    return JsonValue(std::string(punishmentName(value)));
  } else if constexpr (std::is_same_v<T, TrajectoryKind>) {
    return JsonValue(std::string(trajectoryKindName(value)));
  } else {
    return JsonValue(static_cast<double>(value));
  }
}

// A field reached from a Parameters through `access`, which returns a reference to it.
template <typename Access>
Field makeField(const char* key, Access access) {
  using T = std::remove_reference_t<decltype(access(std::declval<Parameters&>()))>;
  return {key, [access](const Parameters& p) { return toText(access(const_cast<Parameters&>(p))); },
          [access](Parameters& p, const std::string& v) { return parseInto(access(p), v); },
          [access](const Parameters& p) { return toJsonValue(access(const_cast<Parameters&>(p))); },
          std::is_same_v<T, double>};
}

template <typename T>
Field field(const char* key, T Parameters::*member) {
  return makeField(key, [member](Parameters& p) -> T& { return p.*member; });
}

template <typename S, typename T>
Field field(const char* key, S Parameters::*outer, T S::*member) {
  return makeField(key, [outer, member](Parameters& p) -> T& { return p.*outer.*member; });
}

// a member of a member of the task's settings
template <typename S, typename T>
Field field(const char* key, MirrorTaskConfig Parameters::*task, S MirrorTaskConfig::*inner,
            T S::*member) {
  return makeField(key,
                   [task, inner, member](Parameters& p) -> T& { return p.*task.*inner.*member; });
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      field("steps", &Parameters::steps),
      field("stepMs", &Parameters::stepMs),
      field("maeTailSteps", &Parameters::maeTailSteps),
      field("arm", &Parameters::arm),
      field("armModel", &Parameters::armModel),
      field("windowSteps", &Parameters::task, &MirrorTaskConfig::trajectory,
            &TrajectoryConfig::windowSteps),
      field("lowRad", &Parameters::task, &MirrorTaskConfig::trajectory, &TrajectoryConfig::lowRad),
      field("highRad", &Parameters::task, &MirrorTaskConfig::trajectory,
            &TrajectoryConfig::highRad),
      field("rampSteps", &Parameters::task, &MirrorTaskConfig::trajectory,
            &TrajectoryConfig::rampSteps),
      field("trajectory", &Parameters::task, &MirrorTaskConfig::trajectory,
            &TrajectoryConfig::kind),
      field("setPoints", &Parameters::task, &MirrorTaskConfig::trajectory,
            &TrajectoryConfig::setPoints),
      field("jointMinRad", &Parameters::task, &MirrorTaskConfig::joint, &JointRange::minRad),
      field("jointMaxRad", &Parameters::task, &MirrorTaskConfig::joint, &JointRange::maxRad),
      field("thresholdRad", &Parameters::task, &MirrorTaskConfig::reward,
            &RewardConfig::thresholdRad),
      field("punishment", &Parameters::task, &MirrorTaskConfig::reward, &RewardConfig::punishment),
      field("constantPunishment", &Parameters::task, &MirrorTaskConfig::reward,
            &RewardConfig::constantPunishment),
      field("maxDisplacementRad", &Parameters::task, &MirrorTaskConfig::maxDisplacementRad),
      field("initialAngleRad", &Parameters::task, &MirrorTaskConfig::initialAngleRad),
      field("numTilings", &Parameters::tiles, &TileCoderConfig::numTilings),
      field("resolutions", &Parameters::tiles, &TileCoderConfig::resolutions),
      field("bias", &Parameters::tiles, &TileCoderConfig::bias),
      field("alphaV", &Parameters::agent, &AgentParams::alphaV),
      field("alphaMu", &Parameters::agent, &AgentParams::alphaMu),
      field("alphaSigma", &Parameters::agent, &AgentParams::alphaSigma),
      field("gamma", &Parameters::agent, &AgentParams::gamma),
      field("lambdaV", &Parameters::agent, &AgentParams::lambdaV),
      field("lambdaW", &Parameters::agent, &AgentParams::lambdaW),
      field("sigmaFloor", &Parameters::agent, &AgentParams::sigmaFloor),
      field("sigmaCeiling", &Parameters::agent, &AgentParams::sigmaCeiling),
      field("traceThreshold", &Parameters::agent, &AgentParams::traceThreshold),
      field("emgNoiseSd", &Parameters::emg, &SimulatedEmgConfig::noiseSd),
      field("emgDelaySteps", &Parameters::emg, &SimulatedEmgConfig::delaySteps),
      field("rewardValue", &Parameters::feedback, &FeedbackConfig::rewardValue),
      field("punishValue", &Parameters::feedback, &FeedbackConfig::punishValue),
      field("smear", &Parameters::feedback, &FeedbackConfig::smear),
      field("feedbackBudget", &Parameters::feedback, &FeedbackConfig::budget),
      field("trainerPGive", &Parameters::trainer, &TrainerConfig::pGive),
      field("trainerPCorrect", &Parameters::trainer, &TrainerConfig::pCorrect),
      field("showTarget", &Parameters::display, &DisplayConfig::showTarget),
      field("showBand", &Parameters::display, &DisplayConfig::showBand),
      field("showIntent", &Parameters::display, &DisplayConfig::showIntent),
      field("showPlots", &Parameters::display, &DisplayConfig::showPlots),
  };
  return table;
}

const Field& findField(const std::string& key) {
  for (const Field& f : fields())
    if (key == f.key) return f;
  throw ParameterError("unknown parameter " + quotedForMessage(key));
}

}  // namespace

void Parameters::set(const std::string& key, const std::string& value) {
  if (!findField(key).set(*this, value))
    throw ParameterError("parameter " + key + ": cannot read " + quotedForMessage(value));
}

std::string Parameters::get(const std::string& key) const { return findField(key).get(*this); }

std::vector<std::string> Parameters::keys() {
  std::vector<std::string> out;
  for (const Field& f : fields()) out.emplace_back(f.key);
  return out;
}

std::string Parameters::toKeyValue() const {
  std::string out;
  for (const Field& f : fields()) out += std::string(f.key) + "=" + f.get(*this) + "\n";
  return out;
}

namespace {

// key=value lines onto `p`; errors start with textLocation(sourceName, line, column).
void applyKeyValue(Parameters& p, std::string_view text, const std::string& sourceName) {
  text = withoutByteOrderMark(text);
  std::map<std::string, int> seen;  // key -> the line that set it
  int lineNumber = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos)
      throw ParameterError(textLocation(sourceName, lineNumber, 1) + "expected key=value, found " +
                           quotedForMessage(line));
    const std::string key(line.substr(0, eq));
    if (const auto it = seen.find(key); it != seen.end())
      throw ParameterError(textLocation(sourceName, lineNumber, 1) + "parameter " +
                           quotedForMessage(key) + " is set twice (first on line " +
                           std::to_string(it->second) + ")");
    seen.emplace(key, lineNumber);
    try {
      findField(key);
    } catch (const ParameterError& e) {
      throw ParameterError(textLocation(sourceName, lineNumber, 1) + e.what());
    }
    try {
      p.set(key, std::string(line.substr(eq + 1)));
    } catch (const ParameterError& e) {
      throw ParameterError(textLocation(sourceName, lineNumber, static_cast<int>(eq) + 2) +
                           e.what());
    }
  }
}

// A JSON object's members onto `p` (a repeated member is parseJson()'s to refuse).
void applyJson(Parameters& p, const JsonValue& json, const std::string& sourceName) {
  if (!json.isObject())
    throw ParameterError(textLocation(sourceName, json.line(), json.column()) +
                         "parameters: expected a JSON object");
  const auto number = [](double v) {  // integers as integers, so that "steps" reads back
    return std::abs(v) < 9e15 && v == std::floor(v) ? std::to_string(static_cast<long long>(v))
                                                    : formatDouble(v);
  };
  for (const auto& [key, value] : json.asObject()) {
    const std::string where = textLocation(sourceName, value.line(), value.column());
    std::string text;
    switch (value.type()) {
      case JsonValue::Type::kString:
        text = value.asString();
        break;
      case JsonValue::Type::kBool:
        text = value.asBool() ? "true" : "false";
        break;
      case JsonValue::Type::kNumber:
        text = number(value.asNumber());
        break;
      case JsonValue::Type::kArray:
        for (const JsonValue& item : value.asArray()) {
          if (!item.isNumber())
            throw ParameterError(where + "parameter " + quotedForMessage(key) +
                                 ": expected numbers");
          text += (text.empty() ? "" : ",") + number(item.asNumber());
        }
        break;
      default:
        throw ParameterError(where + "parameter " + quotedForMessage(key) +
                             ": unexpected JSON type");
    }
    try {
      p.set(key, text);
    } catch (const ParameterError& e) {
      throw ParameterError(where + e.what());
    }
  }
}

}  // namespace

Parameters Parameters::fromKeyValue(const std::string& text) {
  Parameters p;
  applyKeyValue(p, text, "");
  return p;
}

JsonValue Parameters::toJson() const {
  JsonValue out = JsonValue::object();
  for (const Field& f : fields()) out[f.key] = f.json(*this);
  return out;
}

Parameters Parameters::fromJson(const JsonValue& json) {
  Parameters p;
  applyJson(p, json, "");
  return p;
}

ParametersFormat detectParametersFormat(std::string_view text) {
  text = withoutByteOrderMark(text);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '{' ? ParametersFormat::kJson
                                                               : ParametersFormat::kKeyValue;
}

Parameters parseParametersText(std::string_view text, const std::string& sourceName,
                               const Parameters& defaults) {
  Parameters p = defaults;
  if (detectParametersFormat(text) == ParametersFormat::kKeyValue) {
    applyKeyValue(p, text, sourceName);
    return p;
  }
  JsonValue json;
  try {
    json = parseJson(text, sourceName.empty() ? std::string("parameters") : sourceName);
  } catch (const JsonError& e) {
    throw ParameterError(e.what());
  }
  applyJson(p, json, sourceName);
  return p;
}

Parameters readParametersFile(const std::string& path, const Parameters& defaults) {
  return parseParametersText(readTextFile(path), path, defaults);
}

std::vector<std::string> Parameters::validate() const {
  std::vector<std::string> errors;
  const auto check = [&errors](bool ok, const char* key, const char* why) {
    if (!ok) errors.push_back(std::string(key) + ": " + why);
  };
  const TrajectoryConfig& tr = task.trajectory;
  const JointRange& j = task.joint;
  for (const Field& f : fields()) {
    if (!f.isReal) continue;
    const auto v = parseDouble(f.get(*this));
    if (!v || !std::isfinite(*v))
      errors.push_back(std::string(f.key) + ": must be a finite number");
  }
  if (!errors.empty()) return errors;  // the range checks below assume finite values
  check(steps > 0 && steps <= 100000000, "steps", "must be in [1, 1e8]");
  check(stepMs > 0, "stepMs", "must be > 0");
  check(maeTailSteps > 0, "maeTailSteps", "must be > 0");
  check(arm == "kinematic" || arm == "simbody", "arm", "must be \"kinematic\" or \"simbody\"");
  // a window's worth of values is held (live metrics, the figures): bounded, so that no number
  // in a parameters file decides how much memory is taken
  check(tr.windowSteps >= 2 && tr.windowSteps <= 1000000 && tr.windowSteps % 2 == 0, "windowSteps",
        "must be even, in [2, 1e6]");
  check(tr.rampSteps >= 0 && tr.rampSteps <= tr.windowSteps / 2, "rampSteps",
        "must be in [0, windowSteps/2]");
  check(j.minRad < j.maxRad, "jointMinRad", "must be below jointMaxRad");
  bool setPointsOk = !tr.setPoints.empty() && tr.setPoints.size() <= 1000;
  for (double v : tr.setPoints)
    setPointsOk = setPointsOk && std::isfinite(v) && v >= j.minRad && v <= j.maxRad;
  check(setPointsOk, "setPoints", "must be 1 to 1000 finite angles in the joint range");
  check(tr.kind != TrajectoryKind::kMulti || tr.setPoints.size() >= 2, "setPoints",
        "must name at least 2 set points for trajectory=multi, or the target never moves");
  check(tr.lowRad >= j.minRad && tr.lowRad <= j.maxRad, "lowRad", "must lie in the joint range");
  check(tr.highRad >= j.minRad && tr.highRad <= j.maxRad, "highRad", "must lie in the joint range");
  check(task.reward.thresholdRad > 0, "thresholdRad", "must be > 0");
  check(task.reward.constantPunishment > 0, "constantPunishment", "must be > 0");
  check(task.maxDisplacementRad > 0, "maxDisplacementRad", "must be > 0");
  check(tiles.numTilings > 0 && tiles.numTilings <= 1000, "numTilings", "must be in [1, 1000]");
  bool resolutionsOk = !tiles.resolutions.empty() && tiles.resolutions.size() <= 64;
  std::int64_t features = 1;
  for (int r : tiles.resolutions) {
    resolutionsOk = resolutionsOk && r > 0 && r <= 1000;
    features += static_cast<std::int64_t>(std::max(tiles.numTilings, 0)) * (r + 1) * (r + 1);
  }
  check(resolutionsOk, "resolutions", "must be a list of at most 64 values in [1, 1000]");
  check(!resolutionsOk || features <= (1 << 24), "resolutions",
        "give more than 2^24 features with numTilings; use fewer or coarser tilings");
  check(task.initialAngleRad >= j.minRad && task.initialAngleRad <= j.maxRad, "initialAngleRad",
        "must lie in the joint range");
  check(agent.alphaV >= 0, "alphaV", "must be >= 0");
  check(agent.alphaMu >= 0, "alphaMu", "must be >= 0");
  check(agent.alphaSigma >= 0, "alphaSigma", "must be >= 0");
  check(agent.gamma >= 0 && agent.gamma <= 1, "gamma", "must be in [0, 1]");
  check(agent.lambdaV >= 0 && agent.lambdaV <= 1, "lambdaV", "must be in [0, 1]");
  check(agent.lambdaW >= 0 && agent.lambdaW <= 1, "lambdaW", "must be in [0, 1]");
  check(agent.sigmaFloor > 0, "sigmaFloor", "must be > 0");
  check(agent.sigmaCeiling > agent.sigmaFloor, "sigmaCeiling", "must be above sigmaFloor");
  check(agent.traceThreshold >= 0 && agent.traceThreshold <= 1e-6, "traceThreshold",
        "must be in [0, 1e-6]");
  check(emg.noiseSd >= 0, "emgNoiseSd", "must be >= 0");
  check(emg.delaySteps >= 0, "emgDelaySteps", "must be >= 0");
  check(feedback.smear >= 0 && feedback.smear <= 1, "smear", "must be in [0, 1]");
  check(feedback.budget >= 0, "feedbackBudget", "must be >= 0 (0: unlimited)");
  check(feedback.rewardValue != feedback.punishValue, "punishValue",
        "must differ from rewardValue, so that a press tells which button it was");
  check(trainer.pGive >= 0 && trainer.pGive <= 1, "trainerPGive", "must be in [0, 1]");
  check(trainer.pCorrect >= 0 && trainer.pCorrect <= 1, "trainerPCorrect", "must be in [0, 1]");
  return errors;
}

}  // namespace acrl
