#include "core/sweep/sweep_task_result.h"

#include <cmath>

#include "core/io/text_file.h"

namespace acrl {

SweepTaskResult SweepTaskResult::of(const SweepTask& t) {
  SweepTaskResult r;
  r.task = t.number;
  r.point = t.point;
  r.condition = t.condition;
  r.seed = t.seed;
  r.values = t.values;
  return r;
}

bool SweepTaskResult::matches(const SweepTask& t) const {
  return task == t.number && point == t.point && condition == t.condition && seed == t.seed &&
         values == t.values;
}

JsonValue sweepTaskResultJson(const SweepTaskResult& r) {
  JsonValue json = JsonValue::object();
  json["task"] = r.task;
  json["point"] = r.point;
  json["condition"] = r.condition;
  json["seed"] = static_cast<double>(r.seed);
  JsonValue values = JsonValue::object();
  for (const auto& [key, value] : r.values) values[key] = value;
  json["values"] = values;
  json["status"] = r.status;
  json["seconds"] = r.seconds;
  if (r.status == "failed") {
    json["message"] = r.message;
    return json;
  }
  if (r.test) {  // a power replication
    json["n"] = r.test->n;
    json["tested"] = r.test->tested;
    json["statistic"] = r.test->statistic;
    json["p"] = r.test->p;
    json["rejected"] = r.test->rejected;
    return json;
  }
  json["mae_rad"] = r.maeRad;
  json["mae_first1000"] = r.maeFirst1000;
  json["emg_error"] = r.emgError;
  json["feedback_count"] = r.feedbackCount;
  json["rewards"] = r.rewards;
  json["punishments"] = r.punishments;
  json["refused"] = r.refused;
  json["convergence_step"] = static_cast<double>(r.convergenceStep);
  if (r.status == "diverged") {
    json["diverged_step"] = static_cast<double>(r.divergedStep);
    json["message"] = r.message;
  }
  return json;
}

SweepTaskResult sweepTaskResultFromJson(const JsonValue& json, const std::string& sourceName) {
  SweepTaskResult r;
  try {
    r.task = static_cast<int>(json.at("task").asNumber());
    r.point = static_cast<int>(json.at("point").asNumber());
    r.condition = json.at("condition").asString();
    r.seed = static_cast<std::uint64_t>(json.at("seed").asNumber());
    for (const auto& [key, value] : json.at("values").asObject()) r.values[key] = value.asString();
    r.status = json.at("status").asString();
    r.seconds = json.at("seconds").asNumber();
    if (r.status == "failed") {
      r.message = json.at("message").asString();
      return r;
    }
    if (r.status != "complete" && r.status != "diverged")
      throw SweepError(sourceName + ": unknown status " + quotedForMessage(r.status));
    if (json.contains("rejected")) {  // a power replication
      power::ReplicationTest t;
      t.n = static_cast<int>(json.at("n").asNumber());
      t.tested = json.at("tested").asBool();
      t.statistic = json.at("statistic").asNumber();
      t.p = json.at("p").asNumber();
      t.rejected = json.at("rejected").asBool();
      r.test = t;
      return r;
    }
    const auto number = [&json](const char* key) {
      return json.at(key).isNull() ? std::nan("") : json.at(key).asNumber();
    };
    r.maeRad = number("mae_rad");
    r.maeFirst1000 = number("mae_first1000");
    r.emgError = number("emg_error");
    r.feedbackCount = static_cast<int>(json.at("feedback_count").asNumber());
    r.rewards = static_cast<int>(json.at("rewards").asNumber());
    r.punishments = static_cast<int>(json.at("punishments").asNumber());
    r.refused = static_cast<int>(json.at("refused").asNumber());
    r.convergenceStep = static_cast<std::int64_t>(json.at("convergence_step").asNumber());
    if (r.status == "diverged") {
      r.divergedStep = static_cast<std::int64_t>(json.at("diverged_step").asNumber());
      r.message = json.at("message").asString();
    }
  } catch (const JsonError& e) {
    throw SweepError(sourceName + ": " + e.what());
  }
  return r;
}

}  // namespace acrl
