#include "core/sweep/sweep_plan.h"

#include <algorithm>
#include <sstream>
#include <system_error>

#include "core/io/text_file.h"

namespace acrl {
namespace fs = std::filesystem;

int SweepPlan::pointCount() const {
  int n = 1;
  for (const GridAxis& axis : grid) n *= static_cast<int>(axis.values.size());
  return n;
}

Parameters SweepPlan::parametersOf(const SweepTask& task) const {
  Parameters p = base;
  for (const GridAxis& axis : grid) {
    const auto it = task.values.find(axis.key);
    if (it == task.values.end())
      throw SweepError("task " + std::to_string(task.number) + " has no value of " + axis.key);
    applyGridValue(p, axis.key, it->second);
  }
  return p;
}

std::map<std::string, std::vector<SimulatedParticipant>> sweepParticipants(const SweepPlan& plan) {
  std::map<std::string, std::vector<SimulatedParticipant>> out;
  for (const auto& [value, population] : plan.populations)
    out[value] = simulatedParticipants(population, plan.runs, plan.seed);
  return out;
}

std::vector<std::string> parseSweepConditions(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string code;
  while (std::getline(in, code, ',')) {
    if (!findCondition(code))
      throw SweepError("unknown condition " + quotedForMessage(code) + "; use " +
                       conditionCodeList());
    for (const std::string& seen : out)
      if (seen == code) throw SweepError("condition " + code + " listed twice");
    out.push_back(code);
  }
  if (out.empty() || list.back() == ',')
    throw SweepError("--conditions needs a comma-separated list: " + conditionCodeList());
  return out;
}

SweepPlan makeSweepPlan(Parameters base, std::vector<GridAxis> grid,
                        std::vector<std::string> conditions, int runs, std::uint64_t seed,
                        bool keepSteps) {
  if (runs < 1) throw SweepError("runs must be at least 1");
  if (conditions.empty()) throw SweepError("no conditions to run");
  const auto populationAxis = std::find_if(
      grid.begin(), grid.end(), [](const GridAxis& a) { return a.key == kPopulationKey; });
  for (const std::string& c : conditions) {
    const Condition* condition = findCondition(c);
    if (!condition) throw SweepError("unknown condition " + quotedForMessage(c));
    if (condition->needsParticipant() && populationAxis == grid.end())
      throw SweepError("condition " + c + " needs a participant; give --population NAME|FILE " +
                       "(or --grid population=...) to simulate them, or use simC or simCF");
  }
  for (std::size_t i = 0; i < grid.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (grid[i].key == grid[j].key) throw SweepError("--grid " + grid[i].key + " given twice");
  const std::vector<std::string> populationValues =
      populationAxis == grid.end() ? std::vector<std::string>() : populationAxis->values;
  SweepPlan plan;
  plan.base = std::move(base);
  plan.grid = std::move(grid);
  plan.conditions = std::move(conditions);
  plan.runs = runs;
  plan.seed = seed;
  plan.keepSteps = keepSteps;
  for (const std::string& v : populationValues) {
    try {
      plan.populations[v] = human::loadPopulation(v);
    } catch (const human::PopulationError& e) {
      throw SweepError("population " + quotedForMessage(v) + ": " + e.what());
    }
  }
  const long long total = static_cast<long long>(plan.pointCount()) *
                          static_cast<long long>(plan.conditions.size()) * runs;
  if (total > 10000000)
    throw SweepError("the plan has " + std::to_string(total) + " tasks, " + "more than 10,000,000");
  std::vector<std::size_t> index(plan.grid.size(), 0);  // odometer, last key fastest
  for (int point = 1; point <= plan.pointCount(); ++point) {
    SweepTask t;
    t.point = point;
    for (std::size_t k = 0; k < plan.grid.size(); ++k)
      t.values[plan.grid[k].key] = plan.grid[k].values[index[k]];
    const std::vector<std::string> problems = plan.parametersOf(t).validate();
    if (!problems.empty())
      throw SweepError("grid point " + std::to_string(point) + ": invalid parameter " +
                       problems.front());
    for (const std::string& c : plan.conditions)
      for (int r = 0; r < runs; ++r) {
        t.number = static_cast<int>(plan.tasks.size()) + 1;
        t.condition = c;
        t.run = r;
        t.seed = seed + static_cast<std::uint64_t>(r);
        plan.tasks.push_back(t);
      }
    for (std::size_t k = plan.grid.size(); k-- > 0;) {
      if (++index[k] < plan.grid[k].values.size()) break;
      index[k] = 0;
    }
  }
  return plan;
}

JsonValue sweepPlanJson(const SweepPlan& plan) {
  JsonValue json = JsonValue::object();
  json["format"] = "acrl-sweep-plan";
  json["version"] = 1;
  json["kind"] = plan.kind == SweepKind::kPower ? "power" : "runs";
  if (plan.kind == SweepKind::kPower) json["power_design"] = plan.powerDesign;
  json["parameters"] = plan.base.toJson();
  JsonValue grid = JsonValue::array();
  for (const GridAxis& axis : plan.grid) {
    JsonValue a = JsonValue::object();
    a["key"] = axis.key;
    JsonValue values = JsonValue::array();
    for (const std::string& v : axis.values) values.push(v);
    a["values"] = values;
    grid.push(a);
  }
  json["grid"] = grid;
  if (!plan.populations.empty()) {
    JsonValue populations = JsonValue::object();
    for (const auto& [value, population] : plan.populations)
      populations[value] = parseJson(human::populationJson(population));
    json["populations"] = populations;
  }
  JsonValue conditions = JsonValue::array();
  for (const std::string& c : plan.conditions) conditions.push(c);
  json["conditions"] = conditions;
  json["runs"] = plan.runs;
  json["seed"] = static_cast<double>(plan.seed);
  json["keep_steps"] = plan.keepSteps;
  json["points"] = plan.pointCount();
  json["task_count"] = static_cast<int>(plan.tasks.size());
  JsonValue tasks = JsonValue::array();
  for (const SweepTask& t : plan.tasks) {
    JsonValue task = JsonValue::object();
    task["task"] = t.number;
    task["point"] = t.point;
    task["condition"] = t.condition;
    task["run"] = t.run;
    task["seed"] = static_cast<double>(t.seed);
    JsonValue values = JsonValue::object();
    for (const auto& [key, value] : t.values) values[key] = value;
    task["values"] = values;
    tasks.push(task);
  }
  json["tasks"] = tasks;
  return json;
}

SweepPlan sweepPlanFromJson(const JsonValue& json, const std::string& sourceName) {
  SweepPlan plan;
  try {
    if (!json.isObject() || !json.contains("format") ||
        json.at("format").asString() != "acrl-sweep-plan")
      throw SweepError(sourceName + " is not a sweep plan (acrl-cli sweep plan writes one)");
    if (json.at("version").asNumber() != 1)
      throw SweepError(sourceName + ": plan version " + json.at("version").dump(0) +
                       " is not supported");
    const std::string kind = json.contains("kind") ? json.at("kind").asString() : "runs";
    if (kind != "runs" && kind != "power")
      throw SweepError(sourceName + ": unknown plan kind " + quotedForMessage(kind));
    if (kind == "power") {
      plan.kind = SweepKind::kPower;
      plan.powerDesign = json.at("power_design");
    }
    try {
      plan.base = Parameters::fromJson(json.at("parameters"));
    } catch (const ParameterError& e) {
      throw SweepError(sourceName + ": " + e.what());
    }
    for (const JsonValue& a : json.at("grid").asArray()) {
      GridAxis axis;
      axis.key = a.at("key").asString();
      for (const JsonValue& v : a.at("values").asArray()) axis.values.push_back(v.asString());
      plan.grid.push_back(axis);
    }
    if (json.contains("populations"))
      for (const auto& [value, population] : json.at("populations").asObject()) {
        try {
          plan.populations[value] =
              human::parsePopulation(population.dump(), sourceName + " population " + value);
        } catch (const human::PopulationError& e) {
          throw SweepError(e.what());
        }
      }
    for (const GridAxis& axis : plan.grid)
      if (axis.key == kPopulationKey)
        for (const std::string& v : axis.values)
          if (!plan.populations.count(v))
            throw SweepError(sourceName + ": population " + quotedForMessage(v) +
                             " is swept but not given in \"populations\"");
    for (const JsonValue& c : json.at("conditions").asArray())
      plan.conditions.push_back(c.asString());
    plan.runs = static_cast<int>(json.at("runs").asNumber());
    plan.seed = static_cast<std::uint64_t>(json.at("seed").asNumber());
    plan.keepSteps = json.at("keep_steps").asBool();
    for (const JsonValue& e : json.at("tasks").asArray()) {
      SweepTask t;
      t.number = static_cast<int>(e.at("task").asNumber());
      t.point = static_cast<int>(e.at("point").asNumber());
      t.condition = e.at("condition").asString();
      t.run = static_cast<int>(e.at("run").asNumber());
      t.seed = static_cast<std::uint64_t>(e.at("seed").asNumber());
      for (const auto& [key, value] : e.at("values").asObject()) t.values[key] = value.asString();
      const std::string where = sourceName + " line " + std::to_string(e.line()) + ": task ";
      if (t.number != static_cast<int>(plan.tasks.size()) + 1)
        throw SweepError(where + std::to_string(t.number) + " is out of order (expected " +
                         std::to_string(plan.tasks.size() + 1) + ")");
      if (t.values.size() != plan.grid.size())
        throw SweepError(where + std::to_string(t.number) + " does not give every grid key");
      for (const GridAxis& axis : plan.grid)
        if (!t.values.count(axis.key))
          throw SweepError(where + std::to_string(t.number) + " has no value of " + axis.key);
      bool planned = plan.kind == SweepKind::kPower && t.condition.empty();
      for (const std::string& c : plan.conditions) planned = planned || c == t.condition;
      if (!planned)
        throw SweepError(where + std::to_string(t.number) + " names condition " +
                         quotedForMessage(t.condition) + ", which the plan does not run");
      plan.tasks.push_back(std::move(t));
    }
  } catch (const JsonError& e) {
    throw SweepError(sourceName + ": " + e.what());
  }
  return plan;
}

void writeSweepPlan(const SweepPlan& plan, const fs::path& dir, bool force) {
  const fs::path file = dir / "plan.json";
  std::error_code ec;
  if (fs::exists(file, ec)) {
    if (!force) throw SweepError(file.string() + " exists; pass --force to replace the plan");
    fs::remove_all(dir / "tasks", ec);  // the old plan's results
    if (ec) throw FileError("cannot remove " + (dir / "tasks").string() + ": " + ec.message());
  }
  fs::create_directories(dir, ec);
  if (ec) throw FileError("cannot create " + dir.string() + ": " + ec.message());
  writeTextFileAtomic(file, sweepPlanJson(plan).dump(1) + "\n");
}

SweepPlan readSweepPlan(const fs::path& dir) {
  const fs::path file = dir / "plan.json";
  std::string text;
  try {
    text = readTextFile(file);
  } catch (const FileError& e) {
    throw SweepError(std::string(e.what()) + " (is " + dir.string() + " a sweep folder?)");
  }
  try {
    return sweepPlanFromJson(parseJson(text, file.string()), file.string());
  } catch (const JsonError& e) {
    throw SweepError(e.what());
  }
}

}  // namespace acrl
