#include "core/study/live_parameters.h"

#include <sstream>

#include "core/io/json.h"
#include "core/io/text_file.h"

namespace acrl {

Parameters liveDefaults() {
  Parameters p;
  p.arm = kLiveArm;
  return p;
}

bool setsParameter(const std::string& text, const std::string& key) {
  if (detectParametersFormat(text) == ParametersFormat::kJson) {
    const JsonValue json = parseJson(text);
    return json.isObject() && json.contains(key);
  }
  // parseParametersText's reading of a line: "key=value", the key taken as it stands
  std::istringstream in(std::string(withoutByteOrderMark(text)));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#' && line.compare(0, key.size() + 1, key + "=") == 0)
      return true;
  return false;
}

Parameters liveParameters(const std::string& text, const std::string& sourceName) {
  // every key the text leaves alone keeps liveDefaults(), the arm included
  return parseParametersText(text, sourceName, liveDefaults());
}

}  // namespace acrl
