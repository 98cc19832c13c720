#include "core/batch/batch_summary.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "core/io/output_folder.h"

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/study/conditions.h"

namespace acrl {
namespace {

const std::vector<std::string> kRunColumns = {
    "condition",         "run",       "seed",           "mae_rad",
    "mae_first1000_rad", "emg_error", "feedback_count", "convergence_step",
    "seconds",           "file"};
// added with the runs' status; a runs.csv without them holds complete runs only
const std::vector<std::string> kStatusColumns = {"status", "diverged_step", "diverged_value"};
// added with the feedback budget; a runs.csv without them counted no press apart
const std::vector<std::string> kPressColumns = {"reward_count", "punish_count", "refused_count"};

std::optional<std::size_t> optionalColumn(const CsvTable& table, const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  if (it == table.header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - table.header.begin());
}

JsonValue summaryObject(const Summary& s) {
  JsonValue o = JsonValue::object();
  o["median"] = s.median;
  o["q1"] = s.q1;
  o["q3"] = s.q3;
  o["min"] = s.min;
  o["max"] = s.max;
  o["mean"] = s.mean;
  return o;
}

}  // namespace

std::vector<ConditionSummary> summarizeRuns(const std::vector<RunRow>& rows) {
  std::vector<std::string> order;
  for (const RunRow& r : rows)
    if (std::find(order.begin(), order.end(), r.condition) == order.end())
      order.push_back(r.condition);
  std::vector<ConditionSummary> out;
  for (const std::string& code : order) {
    std::vector<double> mae, feedback, refused;
    int diverged = 0;
    for (const RunRow& r : rows) {
      if (r.condition != code) continue;
      if (r.diverged()) {
        ++diverged;
        continue;
      }
      mae.push_back(r.mae);
      feedback.push_back(r.feedbackCount);
      refused.push_back(r.refusedCount);
    }
    ConditionSummary s;
    s.condition = code;
    s.runs = static_cast<int>(mae.size());
    s.diverged = diverged;
    s.mae = summarize(mae);
    s.feedbackCount = summarize(feedback);
    s.refusedCount = summarize(refused);
    out.push_back(s);
  }
  return out;
}

std::string runsCsv(const std::vector<RunRow>& rows) {
  CsvWriter csv;
  std::vector<std::string> header = kRunColumns;
  header.insert(header.end(), kStatusColumns.begin(), kStatusColumns.end());
  header.insert(header.end(), kPressColumns.begin(), kPressColumns.end());
  csv.row(header);
  for (const RunRow& r : rows) {
    csv.field(r.condition).field(r.run).field(std::to_string(r.seed)).field(r.mae);
    csv.field(r.maeFirst1000).field(r.emgError).field(r.feedbackCount);
    csv.field(static_cast<long long>(r.convergenceStep)).field(r.seconds).field(r.file);
    csv.field(r.status);
    if (r.diverged())
      csv.field(static_cast<long long>(r.divergedStep));
    else
      csv.field("");
    csv.field(r.divergedValue).field(r.rewardCount).field(r.punishCount).field(r.refusedCount);
    csv.endRow();
  }
  return csv.take();
}

std::vector<RunRow> parseRunsCsv(const std::string& text, const std::string& sourceName) {
  try {
    const CsvTable table = parseCsv(text, sourceName);
    std::vector<std::size_t> col;
    for (const std::string& name : kRunColumns) col.push_back(table.column(name, sourceName));
    const std::optional<std::size_t> statusCol = optionalColumn(table, "status");
    const std::optional<std::size_t> stepCol = optionalColumn(table, "diverged_step");
    const std::optional<std::size_t> valueCol = optionalColumn(table, "diverged_value");
    std::vector<std::optional<std::size_t>> pressCols;
    for (const std::string& name : kPressColumns) pressCols.push_back(optionalColumn(table, name));
    std::vector<RunRow> rows;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& f = table.rows[i];
      const auto bad = [&](const std::string& what) {
        return BatchError(sourceName + " line " + std::to_string(table.lines[i]) + ": bad " + what);
      };
      RunRow r;
      r.condition = f[col[0]];
      if (!findCondition(r.condition)) throw bad("condition \"" + r.condition + "\"");
      const auto run = parseInt(f[col[1]]);
      const auto seed = parseInt(f[col[2]]);
      const auto mae = parseDouble(f[col[3]]);
      const auto mae1000 = parseDouble(f[col[4]]);
      const auto emg = parseDouble(f[col[5]]);
      const auto feedback = parseInt(f[col[6]]);
      const auto convergence = parseInt(f[col[7]]);
      const auto seconds = parseDouble(f[col[8]]);
      if (!run || *run < 0) throw bad("run");
      if (!seed || *seed < 0) throw bad("seed");
      if (!mae || !mae1000 || !emg) throw bad("metric");
      if (!feedback || *feedback < 0) throw bad("feedback_count");
      if (!convergence || !seconds) throw bad("convergence_step or seconds");
      r.run = static_cast<int>(*run);
      r.seed = static_cast<std::uint64_t>(*seed);
      r.mae = *mae;
      r.maeFirst1000 = *mae1000;
      r.emgError = *emg;
      r.feedbackCount = static_cast<int>(*feedback);
      r.convergenceStep = *convergence;
      r.seconds = *seconds;
      r.file = f[col[9]];
      if (statusCol) r.status = f[*statusCol];
      if (r.status != "complete" && r.status != "diverged")
        throw bad("status \"" + r.status + "\"");
      if (r.diverged()) {
        const auto step = stepCol ? parseInt(f[*stepCol]) : std::nullopt;
        if (!step || *step < 0) throw bad("diverged_step");
        r.divergedStep = *step;
        r.divergedValue = valueCol ? f[*valueCol] : std::string();
      }
      int* const counts[] = {&r.rewardCount, &r.punishCount, &r.refusedCount};
      for (std::size_t c = 0; c < pressCols.size(); ++c) {
        if (!pressCols[c]) continue;
        const auto count = parseInt(f[*pressCols[c]]);
        if (!count || *count < 0 || *count > std::numeric_limits<int>::max())
          throw bad(kPressColumns[c]);
        *counts[c] = static_cast<int>(*count);
      }
      rows.push_back(r);
    }
    return rows;
  } catch (const CsvError& e) {
    throw BatchError(e.what());
  }
}

std::string summaryCsv(const std::vector<ConditionSummary>& summaries) {
  CsvWriter csv;
  csv.row({"condition",       "label",          "runs",        "diverged",     "mae_median",
           "mae_q1",          "mae_q3",         "mae_min",     "mae_max",      "mae_mean",
           "feedback_median", "feedback_q1",    "feedback_q3", "feedback_min", "feedback_max",
           "feedback_mean",   "refused_median", "refused_q1",  "refused_q3",   "refused_min",
           "refused_max",     "refused_mean"});
  for (const ConditionSummary& s : summaries) {
    const Condition* c = findCondition(s.condition);
    csv.field(s.condition).field(c ? c->label : s.condition).field(s.runs).field(s.diverged);
    for (const Summary* x : {&s.mae, &s.feedbackCount, &s.refusedCount}) {
      if (s.runs == 0) {  // every run diverged: nothing to summarise
        for (int i = 0; i < 6; ++i) csv.field("");
        continue;
      }
      csv.field(x->median).field(x->q1).field(x->q3).field(x->min).field(x->max).field(x->mean);
    }
    csv.endRow();
  }
  return csv.take();
}

JsonValue summaryJson(const std::vector<ConditionSummary>& summaries, const Parameters& params,
                      double seconds, const JsonValue& extra, const std::vector<RunRow>& rows) {
  JsonValue root = extra.isObject() ? extra : JsonValue::object();
  JsonValue conditions = JsonValue::object();
  for (const ConditionSummary& s : summaries) {
    JsonValue c = JsonValue::object();
    const Condition* known = findCondition(s.condition);
    c["label"] = std::string(known ? known->label : s.condition);
    c["runs"] = s.runs;
    c["diverged"] = s.diverged;
    c["mae"] = s.runs ? summaryObject(s.mae) : JsonValue();
    c["feedback_count"] = s.runs ? summaryObject(s.feedbackCount) : JsonValue();
    c["refused_count"] = s.runs ? summaryObject(s.refusedCount) : JsonValue();
    conditions[s.condition] = c;
  }
  root["conditions"] = conditions;
  JsonValue diverged = JsonValue::array();
  for (const RunRow& r : rows) {
    if (!r.diverged()) continue;
    JsonValue d = JsonValue::object();
    d["condition"] = r.condition;
    d["run"] = r.run;
    d["seed"] = static_cast<double>(r.seed);
    d["step"] = static_cast<double>(r.divergedStep);
    d["value"] = r.divergedValue;
    diverged.push(d);
  }
  root["diverged_runs"] = diverged;
  root["parameters"] = params.toJson();
  root["seconds"] = seconds;
  return root;
}

std::vector<std::string> divergedRunLines(const std::vector<RunRow>& rows) {
  std::vector<std::string> lines;
  for (const RunRow& r : rows) {
    if (!r.diverged()) continue;
    const Condition* c = findCondition(r.condition);
    lines.push_back(std::string(c ? c->label : r.condition) + " run " + std::to_string(r.run) +
                    " (seed " + std::to_string(r.seed) + ") diverged at step " +
                    std::to_string(r.divergedStep) + " (" + r.divergedValue + " is not finite)");
  }
  return lines;
}

void writeBatchFiles(const OutputFolder& out, const std::vector<RunRow>& rows,
                     const Parameters& params, double seconds, const JsonValue& extra) {
  const std::vector<ConditionSummary> summaries = summarizeRuns(rows);
  out.writeFile("runs.csv", runsCsv(rows));
  out.writeFile("summary.csv", summaryCsv(summaries));
  out.writeFile("summary.json",
                summaryJson(summaries, params, seconds, extra, rows).dump(2) + "\n");
  out.writeFile("parameters.txt", params.toKeyValue());
}

}  // namespace acrl
