#include "core/human/population.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/human/builtin_populations.h"
#include "core/human/parameter_table.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/random/rng.h"

namespace acrl::human {

Distribution Distribution::fixed(double value) {
  Distribution d;
  d.value = value;
  return d;
}

Distribution Distribution::normal(double mean, double sd, double min, double max) {
  Distribution d;
  d.kind = Kind::kNormal;
  d.mean = mean;
  d.sd = sd;
  d.min = min;
  d.max = max;
  return d;
}

Distribution Distribution::spread(double from, double span, int offset) {
  Distribution d;
  d.kind = Kind::kSpread;
  d.from = from;
  d.span = span;
  d.offset = offset;
  return d;
}

bool Distribution::operator==(const Distribution& o) const {
  if (kind != o.kind) return false;
  switch (kind) {
    case Kind::kNormal:
      return mean == o.mean && sd == o.sd && min == o.min && max == o.max;
    case Kind::kSpread:
      return from == o.from && span == o.span && offset == o.offset;
    case Kind::kFixed:
      break;
  }
  return value == o.value;
}

bool FeedbackStyleShare::operator==(const FeedbackStyleShare& o) const {
  return name == o.name && weight == o.weight && feedback == o.feedback;
}

bool Population::operator==(const Population& o) const {
  return name == o.name && description == o.description && control == o.control &&
         dualTask == o.dualTask && feedbackStyles == o.feedbackStyles;
}

namespace {

Distributions& groupOf(Population& p, FeedbackStyleShare& style, ParameterGroup group) {
  switch (group) {
    case ParameterGroup::kDualTask:
      return p.dualTask;
    case ParameterGroup::kFeedback:
      return style.feedback;
    case ParameterGroup::kControl:
      break;
  }
  return p.control;
}

const Distributions& groupOf(const Population& p, const FeedbackStyleShare& style,
                             ParameterGroup group) {
  return groupOf(const_cast<Population&>(p), const_cast<FeedbackStyleShare&>(style), group);
}

// ---- writing ----------------------------------------------------------------------------

JsonValue distributionJson(const Distribution& d) {
  JsonValue out = JsonValue::object();
  switch (d.kind) {
    case Distribution::Kind::kNormal:
      out["mean"] = d.mean;
      out["sd"] = d.sd;
      out["min"] = d.min;
      out["max"] = d.max;
      return out;
    case Distribution::Kind::kSpread:
      out["from"] = d.from;
      out["span"] = d.span;
      out["offset"] = d.offset;
      return out;
    case Distribution::Kind::kFixed:
      break;
  }
  return JsonValue(d.value);
}

JsonValue distributionsJson(const Distributions& group) {
  JsonValue out = JsonValue::object();
  for (const auto& [key, d] : group) out[key] = distributionJson(d);
  return out;
}

// ---- reading ----------------------------------------------------------------------------

// Throws "<source> line L, column C: <key>: <reason>".
[[noreturn]] void refuse(const std::string& source, const JsonValue& at, const std::string& key,
                         const std::string& reason) {
  std::string where = source;
  if (at.line() > 0)
    where += " line " + std::to_string(at.line()) + ", column " + std::to_string(at.column());
  throw PopulationError(where + ": " + key + ": " + reason);
}

std::string numberText(double v) { return JsonValue(v).dump(0); }

void allowedOnly(const std::string& source, const JsonValue& object, const std::string& path,
                 const std::vector<std::string>& allowed) {
  if (!object.isObject()) refuse(source, object, path, "must be an object");
  for (const auto& [key, value] : object.asObject())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      refuse(source, value, path.empty() ? key : path + "." + key, "unknown key");
}

double numberAt(const std::string& source, const JsonValue& v, const std::string& key) {
  if (!v.isNumber()) refuse(source, v, key, "must be a number");
  return v.asNumber();
}

void checkInRange(const std::string& source, const JsonValue& at, const std::string& key, double v,
                  const HumanParameter& p) {
  if (v < p.min || v > p.max)
    refuse(
        source, at, key,
        numberText(v) + " is out of range [" + numberText(p.min) + ", " + numberText(p.max) + "]");
}

Distribution readDistribution(const std::string& source, const JsonValue& v, const std::string& key,
                              const HumanParameter& p) {
  if (v.isNumber()) {
    checkInRange(source, v, key, v.asNumber(), p);
    return Distribution::fixed(v.asNumber());
  }
  if (!v.isObject())
    refuse(source, v, key, "must be a number or an object {mean, sd, min, max} or {from, span}");
  if (v.contains("mean") || v.contains("sd")) {
    allowedOnly(source, v, key, {"mean", "sd", "min", "max"});
    if (!v.contains("mean") || !v.contains("sd")) refuse(source, v, key, "needs mean and sd");
    const double mean = numberAt(source, v.at("mean"), key + ".mean");
    const double sd = numberAt(source, v.at("sd"), key + ".sd");
    const double lo = v.contains("min") ? numberAt(source, v.at("min"), key + ".min") : p.min;
    const double hi = v.contains("max") ? numberAt(source, v.at("max"), key + ".max") : p.max;
    if (sd < 0) refuse(source, v.at("sd"), key + ".sd", "must be >= 0");
    checkInRange(source, v.contains("min") ? v.at("min") : v, key + ".min", lo, p);
    checkInRange(source, v.contains("max") ? v.at("max") : v, key + ".max", hi, p);
    if (lo > hi) refuse(source, v, key, "min is above max");
    if (mean < lo || mean > hi)
      refuse(source, v.at("mean"), key + ".mean", "is outside [min, max]");
    return Distribution::normal(mean, sd, lo, hi);
  }
  if (v.contains("from") || v.contains("span")) {
    allowedOnly(source, v, key, {"from", "span", "offset"});
    if (!v.contains("from") || !v.contains("span")) refuse(source, v, key, "needs from and span");
    const double from = numberAt(source, v.at("from"), key + ".from");
    const double span = numberAt(source, v.at("span"), key + ".span");
    double offset = 0;
    if (v.contains("offset")) {
      offset = numberAt(source, v.at("offset"), key + ".offset");
      if (offset < 0 || offset > 1e6 || offset != std::floor(offset))
        refuse(source, v.at("offset"), key + ".offset", "must be a whole number >= 0");
    }
    checkInRange(source, v.at("from"), key + ".from", from, p);
    checkInRange(source, v.at("span"), key + ".span", from + span, p);
    return Distribution::spread(from, span, static_cast<int>(offset));
  }
  refuse(source, v, key, "needs mean and sd, or from and span");
}

// Every parameter of `group`: from `object` where it names it, else HumanParams' value.
Distributions readGroup(const std::string& source, const JsonValue* object, const std::string& path,
                        ParameterGroup group) {
  std::vector<std::string> keys;
  for (const HumanParameter& p : humanParameters())
    if (p.group == group) keys.push_back(p.key);
  if (object) allowedOnly(source, *object, path, keys);
  Distributions out;
  const HumanParams defaults;
  for (const HumanParameter& p : humanParameters()) {
    if (p.group != group) continue;
    if (object && object->contains(p.key))
      out[p.key] = readDistribution(source, object->at(p.key), path + "." + p.key, p);
    else
      out[p.key] = Distribution::fixed(p.get(defaults));
  }
  return out;
}

const JsonValue* member(const JsonValue& object, const std::string& key) {
  return object.contains(key) ? &object.at(key) : nullptr;
}

std::string stringAt(const std::string& source, const JsonValue& v, const std::string& key) {
  if (!v.isString() || v.asString().empty()) refuse(source, v, key, "must be a non-empty string");
  return v.asString();
}

FeedbackStyleShare readStyle(const std::string& source, const JsonValue& v,
                             const std::string& path) {
  allowedOnly(source, v, path, {"name", "weight", "feedback"});
  FeedbackStyleShare style;
  if (!v.contains("name")) refuse(source, v, path + ".name", "is missing");
  style.name = stringAt(source, v.at("name"), path + ".name");
  if (v.contains("weight")) {
    style.weight = numberAt(source, v.at("weight"), path + ".weight");
    if (!(style.weight > 0) || !std::isfinite(style.weight))
      refuse(source, v.at("weight"), path + ".weight", "must be > 0");
  }
  style.feedback =
      readGroup(source, member(v, "feedback"), path + ".feedback", ParameterGroup::kFeedback);
  return style;
}

double drawValue(const Distribution& d, const HumanParameter& p, int index, int count, Rng& rng) {
  double v = d.value;
  if (d.kind == Distribution::Kind::kNormal) {
    v = std::clamp(d.mean + d.sd * rng.normal(), d.min, d.max);
  } else if (d.kind == Distribution::Kind::kSpread) {
    const double position =
        count > 1 ? static_cast<double>((index + d.offset) % count) / (count - 1) : 0.5;
    v = d.from + d.span * position;
  }
  v = std::clamp(v, p.min, p.max);
  return p.integer ? std::floor(v + 0.5) : v;
}

}  // namespace

Population populationOf(const HumanParams& participant, const std::string& name) {
  Population out;
  out.name = name;
  out.description = "one participant: every draw gives the same parameters";
  FeedbackStyleShare style;
  style.name = "own";
  for (const HumanParameter& p : humanParameters())
    groupOf(out, style, p.group)[p.key] = Distribution::fixed(p.get(participant));
  out.feedbackStyles.push_back(style);
  return out;
}

std::string populationJson(const Population& population) {
  JsonValue root = JsonValue::object();
  root["name"] = population.name;
  if (!population.description.empty()) root["description"] = population.description;
  root["control"] = distributionsJson(population.control);
  root["dualTask"] = distributionsJson(population.dualTask);
  JsonValue styles = JsonValue::array();
  for (const FeedbackStyleShare& s : population.feedbackStyles) {
    JsonValue style = JsonValue::object();
    style["name"] = s.name;
    style["weight"] = s.weight;
    style["feedback"] = distributionsJson(s.feedback);
    styles.push(style);
  }
  root["feedbackStyles"] = styles;
  return root.dump(2) + "\n";
}

Population parsePopulation(std::string_view text, const std::string& sourceName) {
  JsonValue root;
  try {
    root = parseJson(text, sourceName);
  } catch (const JsonError& e) {
    throw PopulationError(e.what());
  }
  if (!root.isObject()) refuse(sourceName, root, "population", "must be a JSON object");
  allowedOnly(sourceName, root, "",
              {"name", "description", "control", "dualTask", "feedbackStyles"});
  Population out;
  if (!root.contains("name")) refuse(sourceName, root, "name", "is missing");
  out.name = stringAt(sourceName, root.at("name"), "name");
  if (root.contains("description")) {
    if (!root.at("description").isString())
      refuse(sourceName, root.at("description"), "description", "must be a string");
    out.description = root.at("description").asString();
  }
  out.control = readGroup(sourceName, member(root, "control"), "control", ParameterGroup::kControl);
  out.dualTask =
      readGroup(sourceName, member(root, "dualTask"), "dualTask", ParameterGroup::kDualTask);
  if (!root.contains("feedbackStyles")) refuse(sourceName, root, "feedbackStyles", "is missing");
  const JsonValue& styles = root.at("feedbackStyles");
  if (!styles.isArray() || styles.asArray().empty())
    refuse(sourceName, styles, "feedbackStyles", "must be a non-empty array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < styles.asArray().size(); ++i) {
    const std::string path = "feedbackStyles[" + std::to_string(i) + "]";
    out.feedbackStyles.push_back(readStyle(sourceName, styles.asArray()[i], path));
    if (!names.insert(out.feedbackStyles.back().name).second)
      refuse(sourceName, styles.asArray()[i].at("name"), path + ".name",
             "style \"" + out.feedbackStyles.back().name + "\" is named twice");
  }
  return out;
}

std::vector<std::string> builtinPopulationNames() { return {"even", "paper2017"}; }

Population loadPopulation(const std::string& nameOrFile) {
  if (nameOrFile == "even") return evenPopulation();
  if (nameOrFile == "paper2017") return paper2017Population();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(nameOrFile, ec))
    throw PopulationError("no built-in population (even, paper2017) and no file named " +
                          quotedForMessage(nameOrFile, 200));
  try {
    return parsePopulation(readTextFile(nameOrFile), nameOrFile);
  } catch (const FileError& e) {
    throw PopulationError(e.what());
  }
}

std::vector<HumanParams> drawParticipants(const Population& population, int count,
                                          std::uint64_t seed) {
  if (population.feedbackStyles.empty())
    throw PopulationError(population.name + ": a population needs at least one feedback style");
  double totalWeight = 0;
  for (const FeedbackStyleShare& s : population.feedbackStyles) totalWeight += s.weight;
  Rng rng(seed, RngStream::kPopulation);
  std::vector<HumanParams> out;
  for (int i = 0; i < count; ++i) {
    // the style first (one draw per participant, whatever the mixture), then each parameter
    double pick = rng.uniform() * totalWeight;
    const FeedbackStyleShare* style = &population.feedbackStyles.back();
    for (const FeedbackStyleShare& s : population.feedbackStyles) {
      if (pick < s.weight) {
        style = &s;
        break;
      }
      pick -= s.weight;
    }
    HumanParams h;
    for (const HumanParameter& p : humanParameters()) {
      const Distributions& group = groupOf(population, *style, p.group);
      const auto it = group.find(p.key);
      if (it == group.end()) continue;  // a population built in code may leave one out
      p.set(h, drawValue(it->second, p, i, count, rng));
    }
    out.push_back(h);
  }
  return out;
}

}  // namespace acrl::human
