#include "core/power/power_task.h"

#include <stdexcept>

#include "core/human/population.h"

namespace acrl::power {
namespace {

// `read` applied to json[key], its JsonError turned into one naming the source and the key
template <class Read>
auto member(const JsonValue& json, const std::string& key, const std::string& source, Read read) {
  try {
    return read(json.at(key));
  } catch (const JsonError& e) {
    throw std::invalid_argument(source + ": \"" + key + "\": " + e.what());
  }
}

}  // namespace

JsonValue powerDesignJson(const PowerDesign& design) {
  JsonValue out = JsonValue::object();
  out["population"] = parseJson(human::populationJson(design.population));
  out["parameters"] = design.params.toJson();
  out["measure"] = powerMeasureKey(design.measure);
  out["test"] = powerTestKey(design.test);
  JsonValue pair = JsonValue::array();
  pair.push(design.pair[0]);
  pair.push(design.pair[1]);
  out["pair"] = pair;
  out["alpha"] = design.alpha;
  out["null"] = design.null;
  return out;
}

PowerDesign powerDesignFromJson(const JsonValue& json, const std::string& sourceName) {
  const auto text = [](const JsonValue& v) { return v.asString(); };
  PowerDesign d;
  d.population = human::parsePopulation(
      member(json, "population", sourceName, [](const JsonValue& v) { return v.dump(); }),
      sourceName);
  d.params = Parameters::fromJson(
      member(json, "parameters", sourceName, [](const JsonValue& v) { return v; }));
  d.measure = powerMeasureFromKey(member(json, "measure", sourceName, text));
  d.test = powerTestFromKey(member(json, "test", sourceName, text));
  const JsonValue::Array pair =
      member(json, "pair", sourceName, [](const JsonValue& v) { return v.asArray(); });
  if (pair.size() != 2 || !pair[0].isString() || !pair[1].isString())
    throw std::invalid_argument(sourceName + ": \"pair\" must be two condition codes");
  d.pair = {{pair[0].asString(), pair[1].asString()}};
  d.alpha = member(json, "alpha", sourceName, [](const JsonValue& v) { return v.asNumber(); });
  d.null = member(json, "null", sourceName, [](const JsonValue& v) { return v.asBool(); });
  checkDesign(d);
  return d;
}

JsonValue replicationResultJson(const ReplicationResult& r) {
  JsonValue out = JsonValue::object();
  out["participants"] = r.participants;
  out["replication"] = r.index;
  out["seed"] = std::to_string(r.seed);
  out["n"] = r.test.n;
  out["tested"] = r.test.tested;
  out["statistic"] = r.test.statistic;
  out["p"] = r.test.p;
  out["rejected"] = r.test.rejected;
  return out;
}

ReplicationResult replicationResultFromJson(const JsonValue& json, const std::string& sourceName) {
  const auto number = [](const JsonValue& v) { return v.asNumber(); };
  const auto flag = [](const JsonValue& v) { return v.asBool(); };
  ReplicationResult r;
  r.participants = static_cast<int>(member(json, "participants", sourceName, number));
  r.index = static_cast<int>(member(json, "replication", sourceName, number));
  const std::string seed =
      member(json, "seed", sourceName, [](const JsonValue& v) { return v.asString(); });
  try {
    std::size_t used = 0;
    r.seed = std::stoull(seed, &used);
    if (used != seed.size()) throw std::invalid_argument(seed);
  } catch (const std::exception&) {
    throw std::invalid_argument(sourceName + ": \"seed\" is not a whole number: " + seed);
  }
  r.test.n = static_cast<int>(member(json, "n", sourceName, number));
  r.test.tested = member(json, "tested", sourceName, flag);
  r.test.statistic = member(json, "statistic", sourceName, number);
  r.test.p = member(json, "p", sourceName, number);
  r.test.rejected = member(json, "rejected", sourceName, flag);
  return r;
}

}  // namespace acrl::power
