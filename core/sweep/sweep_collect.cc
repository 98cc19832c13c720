#include "core/sweep/sweep_collect.h"

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/text_file.h"
#include "core/sweep/sweep_runner.h"

namespace acrl {
namespace fs = std::filesystem;

namespace {

std::string taskList(const std::vector<int>& tasks) {
  std::string text;
  for (std::size_t i = 0; i < tasks.size() && i < 5; ++i)
    text += (i ? ", " : "") + std::to_string(tasks[i]);
  if (tasks.size() > 5) text += ", ...";
  return text;
}

bool complete(const SweepTaskResult& r) { return r.status == "complete"; }

Summary summaryOf(const std::vector<const SweepTaskResult*>& runs,
                  double (*measure)(const SweepTaskResult&)) {
  std::vector<double> values;
  for (const SweepTaskResult* r : runs) values.push_back(measure(*r));
  return summarize(values);
}

void summaryFields(CsvWriter& csv, const Summary& s) {
  if (s.n == 0) {
    csv.field("").field("").field("");
    return;
  }
  csv.field(s.median).field(s.q1).field(s.q3);
}

double medianOrNan(std::vector<double> values) {
  return values.empty() ? std::nan("") : quantile(std::move(values), 0.5);
}

}  // namespace

SweepResults collectSweep(const fs::path& dir) {
  SweepResults out;
  out.plan = readSweepPlan(dir);
  std::set<std::tuple<int, std::string, std::uint64_t>> seen;
  for (const SweepTask& t : out.plan.tasks)
    if (!seen.insert({t.point, t.condition, t.seed}).second)
      throw SweepError("the plan runs point " + std::to_string(t.point) + ", " + t.condition +
                       ", seed " + std::to_string(t.seed) + " twice (task " +
                       std::to_string(t.number) + ")");
  std::vector<int> missing, failed;
  for (const SweepTask& t : out.plan.tasks) {
    const fs::path file = sweepTaskFile(dir, t.number);
    std::error_code ec;
    if (!taskDone(dir, t.number)) {
      (fs::exists(sweepFailedFile(dir, t.number), ec) ? failed : missing).push_back(t.number);
      continue;
    }
    try {
      SweepTaskResult r =
          sweepTaskResultFromJson(parseJson(readTextFile(file), file.string()), file.string());
      if (!r.matches(t))
        throw SweepError(file.string() + " is the result of another task or plan than task " +
                         std::to_string(t.number) + " of " + (dir / "plan.json").string() +
                         "; remove it and run the sweep again");
      out.results.push_back(std::move(r));
    } catch (const JsonError& e) {
      throw SweepError(e.what());
    } catch (const FileError& e) {
      throw SweepError(e.what());
    }
  }
  if (!missing.empty() || !failed.empty()) {
    std::string message = "the sweep is not finished:";
    if (!missing.empty())
      message +=
          " " + std::to_string(missing.size()) + " task(s) missing (" + taskList(missing) + ")";
    if (!failed.empty())
      message += std::string(missing.empty() ? "" : ";") + " " + std::to_string(failed.size()) +
                 " failed (" + taskList(failed) + ")";
    throw SweepError(message + "; run acrl-cli sweep run " + dir.string() + " first");
  }
  return out;
}

std::vector<SweepPointSummary> summarizeSweepPoints(const SweepResults& r) {
  std::map<std::pair<int, std::string>, std::vector<const SweepTaskResult*>> groups;
  std::map<std::pair<int, std::string>, int> diverged;
  for (const SweepTaskResult& res : r.results) {
    if (complete(res))
      groups[{res.point, res.condition}].push_back(&res);
    else
      ++diverged[{res.point, res.condition}];
  }
  std::vector<SweepPointSummary> out;
  std::set<std::pair<int, std::string>> listed;
  for (const SweepTask& t : r.plan.tasks) {
    if (!listed.insert({t.point, t.condition}).second) continue;
    SweepPointSummary s;
    s.point = t.point;
    for (const GridAxis& axis : r.plan.grid) s.values.push_back(t.values.at(axis.key));
    s.condition = t.condition;
    s.diverged = diverged[{t.point, t.condition}];
    const std::vector<const SweepTaskResult*>& runs = groups[{t.point, t.condition}];
    s.mae = summaryOf(runs, [](const SweepTaskResult& x) { return x.maeRad; });
    s.emgError = summaryOf(runs, [](const SweepTaskResult& x) { return x.emgError; });
    s.feedbackCount = summaryOf(
        runs, [](const SweepTaskResult& x) { return static_cast<double>(x.feedbackCount); });
    s.rewards =
        summaryOf(runs, [](const SweepTaskResult& x) { return static_cast<double>(x.rewards); });
    s.punishments = summaryOf(
        runs, [](const SweepTaskResult& x) { return static_cast<double>(x.punishments); });
    s.refused =
        summaryOf(runs, [](const SweepTaskResult& x) { return static_cast<double>(x.refused); });
    std::vector<double> settled;
    for (const SweepTaskResult* x : runs)
      if (x->convergenceStep >= 0) settled.push_back(static_cast<double>(x->convergenceStep));
    s.converged = static_cast<int>(settled.size());
    s.convergenceStep = summarize(settled);
    out.push_back(std::move(s));
  }
  return out;
}

std::string sweepRunsCsv(const SweepResults& r) {
  CsvWriter csv;
  std::vector<std::string> header = {"task", "point"};
  for (const GridAxis& axis : r.plan.grid) header.push_back(axis.key);
  for (const char* c : {"condition", "run", "seed", "status", "mae_rad", "mae_first1000_rad",
                        "emg_error", "feedback_count", "reward_count", "punish_count",
                        "refused_count", "convergence_step", "diverged_step", "seconds"})
    header.emplace_back(c);
  csv.row(header);
  for (std::size_t i = 0; i < r.results.size(); ++i) {
    const SweepTaskResult& x = r.results[i];
    const SweepTask& t = r.plan.tasks[i];
    csv.field(x.task).field(x.point);
    for (const GridAxis& axis : r.plan.grid) csv.field(x.values.at(axis.key));
    csv.field(x.condition).field(t.run).field(std::to_string(x.seed)).field(x.status);
    csv.field(x.maeRad).field(x.maeFirst1000).field(x.emgError).field(x.feedbackCount);
    csv.field(x.rewards).field(x.punishments).field(x.refused);
    csv.field(static_cast<long long>(x.convergenceStep));
    if (x.status == "diverged")
      csv.field(static_cast<long long>(x.divergedStep));
    else
      csv.field("");
    csv.field(x.seconds).endRow();
  }
  return csv.take();
}

std::string sweepPointsCsv(const SweepResults& r, const std::vector<SweepPointSummary>& points) {
  CsvWriter csv;
  std::vector<std::string> header = {"point"};
  for (const GridAxis& axis : r.plan.grid) header.push_back(axis.key);
  header.insert(header.end(), {"condition", "n", "diverged"});
  for (const char* m :
       {"mae_rad", "emg_error", "feedback_count", "reward_count", "punish_count", "refused_count"})
    for (const char* q : {"_median", "_q1", "_q3"}) header.push_back(std::string(m) + q);
  header.insert(header.end(), {"converged", "convergence_step_median", "convergence_step_q1",
                               "convergence_step_q3"});
  csv.row(header);
  for (const SweepPointSummary& s : points) {
    csv.field(s.point);
    for (const std::string& v : s.values) csv.field(v);
    csv.field(s.condition).field(s.mae.n).field(s.diverged);
    for (const Summary* m :
         {&s.mae, &s.emgError, &s.feedbackCount, &s.rewards, &s.punishments, &s.refused})
      summaryFields(csv, *m);
    csv.field(s.converged);
    summaryFields(csv, s.convergenceStep);
    csv.endRow();
  }
  return csv.take();
}

std::vector<SweepCurve> sweepCurves(const SweepResults& r) {
  std::vector<SweepCurve> out;
  for (const GridAxis& axis : r.plan.grid) {
    if (axis.values.size() < 2) continue;
    for (const std::string& condition : r.plan.conditions) {
      SweepCurve c;
      c.key = axis.key;
      c.condition = condition;
      c.values = axis.values;
      for (const std::string& v : axis.values) {
        std::vector<double> mae;
        for (const SweepTaskResult& x : r.results)
          if (complete(x) && x.condition == condition && x.values.at(axis.key) == v)
            mae.push_back(x.maeRad);
        c.n.push_back(static_cast<int>(mae.size()));
        c.median.push_back(mae.empty() ? std::nan("") : quantile(mae, 0.5));
        c.q1.push_back(mae.empty() ? std::nan("") : quantile(mae, 0.25));
        c.q3.push_back(mae.empty() ? std::nan("") : quantile(mae, 0.75));
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<SweepHeatMap> sweepHeatMaps(const SweepResults& r) {
  std::vector<SweepHeatMap> out;
  const std::vector<GridAxis>& grid = r.plan.grid;
  for (std::size_t a = 0; a < grid.size(); ++a)
    for (std::size_t b = a + 1; b < grid.size(); ++b) {
      if (grid[a].values.size() < 2 || grid[b].values.size() < 2) continue;
      for (const std::string& condition : r.plan.conditions) {
        SweepHeatMap h;
        h.keyX = grid[a].key;
        h.keyY = grid[b].key;
        h.condition = condition;
        h.xValues = grid[a].values;
        h.yValues = grid[b].values;
        for (const std::string& x : h.xValues) {
          std::vector<double> column;
          for (const std::string& y : h.yValues) {
            std::vector<double> mae;
            for (const SweepTaskResult& res : r.results)
              if (complete(res) && res.condition == condition && res.values.at(h.keyX) == x &&
                  res.values.at(h.keyY) == y)
                mae.push_back(res.maeRad);
            column.push_back(medianOrNan(mae));
          }
          h.median.push_back(std::move(column));
        }
        out.push_back(std::move(h));
      }
    }
  return out;
}

}  // namespace acrl
