#include "core/study/live_parameters.h"

#include <sstream>

#include "core/io/json.h"

namespace acrl {
namespace {

bool isJson(const std::string& text) { return text.find('{') != std::string::npos; }

}  // namespace

Parameters liveDefaults() {
  Parameters p;
  p.arm = kLiveArm;
  return p;
}

bool setsParameter(const std::string& text, const std::string& key) {
  if (isJson(text)) {
    const JsonValue json = parseJson(text);
    return json.isObject() && json.contains(key);
  }
  // Parameters::fromKeyValue's reading of a line: "key=value", the key taken as it stands
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#' && line.compare(0, key.size() + 1, key + "=") == 0)
      return true;
  return false;
}

Parameters liveParameters(const std::string& text) {
  Parameters p =
      isJson(text) ? Parameters::fromJson(parseJson(text)) : Parameters::fromKeyValue(text);
  if (!setsParameter(text, "arm")) p.arm = kLiveArm;
  return p;
}

}  // namespace acrl
